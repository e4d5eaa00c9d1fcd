# placegrasp_solvers: one PlacementSolver interface and its backends, each in its own file; a
# backend's library is linked PRIVATE to it (DESIGN §4). A backend whose library is missing is
# replaced by an UnavailableSolver that says what to install.
placegrasp_library(placegrasp_solvers USES placegrasp_core PRIVATE_LINK TBB::tbb SOURCES
  continuous_search.cc
  filter_request.cc
  hybrid_solver.cc
  placement_methods.cc
  placement_solver.cc
)

if(PLACEGRASP_WITH_IPOPT)
  target_sources(placegrasp_solvers PRIVATE ipopt_solver.cc)
  target_link_libraries(placegrasp_solvers PRIVATE PkgConfig::IPOPT)
endif()
if(PLACEGRASP_WITH_NLOPT)
  target_sources(placegrasp_solvers PRIVATE nlopt_solver.cc)
  target_link_libraries(placegrasp_solvers PRIVATE NLopt::nlopt_cxx)
endif()
if(PLACEGRASP_WITH_CERES)
  target_sources(placegrasp_solvers PRIVATE ceres_solver.cc)
  target_link_libraries(placegrasp_solvers PRIVATE Ceres::ceres)
endif()
target_compile_definitions(placegrasp_solvers PRIVATE
  PLACEGRASP_WITH_IPOPT=$<BOOL:${PLACEGRASP_WITH_IPOPT}>
  PLACEGRASP_WITH_NLOPT=$<BOOL:${PLACEGRASP_WITH_NLOPT}>
  PLACEGRASP_WITH_CERES=$<BOOL:${PLACEGRASP_WITH_CERES}>)
