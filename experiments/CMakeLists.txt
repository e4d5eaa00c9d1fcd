# placegrasp_experiments: task scene generators and the published experiments' runners.
add_library(placegrasp_experiments default_tasks.cc solver_experiment.cc)
target_link_libraries(placegrasp_experiments PUBLIC placegrasp_solvers placegrasp_core
  PRIVATE yaml-cpp)
