# The benchmark suite: `make bench` runs placegrasp_bench, which prints a table and writes
# notebooks_data/bench/latest.json. Speed is measured here, never in tests.
add_executable(placegrasp_bench filter_bench.cc)
target_link_libraries(placegrasp_bench PRIVATE placegrasp_experiments placegrasp_output placegrasp_solvers placegrasp_core TBB::tbb
                      CLI11::CLI11)
add_executable(placegrasp_trial_bench trial_bench.cc)
target_link_libraries(placegrasp_trial_bench PRIVATE placegrasp_experiments placegrasp_sim
                      placegrasp_solvers placegrasp_core CLI11::CLI11)
