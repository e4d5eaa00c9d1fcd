# placegrasp_sim: physics execution of a grasp and its placement (DESIGN §9) on MuJoCo: the scene
# as a physics model, box pieces of concave meshes, the motion stages of a trial and the task
# predicates. Above core; knows no filter and no solver.
find_package(mujoco REQUIRED)
file(GLOB sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
placegrasp_library(placegrasp_sim USES placegrasp_core SOURCES ${sim_sources}
  PRIVATE_LINK mujoco::mujoco TBB::tbb)
