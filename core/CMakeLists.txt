# placegrasp_core: geometry, meshes, SDFs, gripper, placing sets, scene files, grasps,
# clearance constraints and the discrete filter. No solver headers here (DESIGN §4).
add_library(placegrasp_core
  antipodal_check.cc
  antipodal_sampler.cc
  atomic_file.cc
  clearance.cc
  composite_sdf.cc
  cubic_grid_sdf.cc
  depth_camera.cc
  discrete_filter.cc
  environment.cc
  exact_clearance.cc
  grasp_importers.cc
  grasp_proposals.cc
  grasp_io.cc
  grid_sdf.cc
  gripper.cc
  json_pose.cc
  mesh_io.cc
  mesh_report.cc
  multiview_detector.cc
  npy_array.cc
  part_labels.cc
  placement_problem.cc
  placing_set.cc
  pose.cc
  primitive_sdf.cc
  procedural_meshes.cc
  progress_bar.cc
  result_output.cc
  sample_tree.cc
  scene_loader.cc
  signed_distance_field.cc
  task_filter.cc
  triangle_mesh.cc
  yaml_file.cc
)
target_include_directories(placegrasp_core PUBLIC ${PROJECT_SOURCE_DIR})

# CGAL stays in this one translation unit: it is slow to compile and its -frounding-math
# should not reach the hot loops of the other files.
add_library(placegrasp_cgal OBJECT mesh_sdf.cc)
target_include_directories(placegrasp_cgal PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(placegrasp_cgal PRIVATE CGAL::CGAL Eigen3::Eigen)
set_target_properties(placegrasp_cgal PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_sources(placegrasp_core PRIVATE $<TARGET_OBJECTS:placegrasp_cgal>)
target_link_libraries(placegrasp_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE fcl assimp::assimp yaml-cpp TBB::tbb)
