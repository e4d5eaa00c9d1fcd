# placegrasp_experiments: task scene generators, the ground-truth oracle and the published
# experiments' runners.
add_library(placegrasp_experiments
  config_reading.cc
  default_tasks.cc
  experiment_runner.cc
  ground_truth_oracle.cc
  paper_experiment.cc
  paper_metrics.cc
  scene_building.cc
  scene_sensing.cc
  sensing_experiment.cc
  solver_experiment.cc
  task_scenarios.cc
)
target_link_libraries(placegrasp_experiments PUBLIC placegrasp_solvers placegrasp_core
  PRIVATE yaml-cpp TBB::tbb)
