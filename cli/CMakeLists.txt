add_executable(placegrasp main.cc)
target_link_libraries(placegrasp PRIVATE placegrasp_experiments placegrasp_output placegrasp_solvers placegrasp_core CLI11::CLI11 TBB::tbb)
