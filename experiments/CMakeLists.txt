# placegrasp_experiments: task scene generators (more experiments land here in later issues).
add_library(placegrasp_experiments default_tasks.cc)
target_link_libraries(placegrasp_experiments PUBLIC placegrasp_core)
