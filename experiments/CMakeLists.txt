# placegrasp_experiments: the task fixtures (fixtures/: scenarios, default tasks, scene building,
# simulated sensing), the evaluation (evaluation/: the exact geometric oracle and the paper's
# metrics) and the runners of the published experiments (runners/), above solvers and core.
file(GLOB_RECURSE experiment_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
placegrasp_library(placegrasp_experiments USES placegrasp_solvers placegrasp_sim placegrasp_core
  SOURCES ${experiment_sources} PRIVATE_LINK yaml-cpp TBB::tbb)
