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
  depth_image_io.cc
  discrete_filter.cc
  distance_transform.cc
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
  occupancy_sdf.cc
  part_labels.cc
  placement_problem.cc
  placing_set.cc
  point_cloud.cc
  pose.cc
  primitive_sdf.cc
  procedural_meshes.cc
  progress_bar.cc
  result_output.cc
  sample_tree.cc
  scene_loader.cc
  sensed_geometry.cc
  signed_distance_field.cc
  simulated_camera.cc
  task_filter.cc
  triangle_mesh.cc
  tsdf_volume.cc
  yaml_file.cc
)
target_include_directories(placegrasp_core PUBLIC ${PROJECT_SOURCE_DIR})

# CGAL stays in these two translation units: it is slow to compile and its -frounding-math
# should not reach the hot loops of the other files.
add_library(placegrasp_cgal OBJECT mesh_sdf.cc surface_reconstruction.cc)
target_include_directories(placegrasp_cgal PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(placegrasp_cgal PRIVATE CGAL::CGAL Eigen3::Eigen placegrasp_cholmod)
set_target_properties(placegrasp_cgal PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_sources(placegrasp_core PRIVATE $<TARGET_OBJECTS:placegrasp_cgal>)
target_link_libraries(placegrasp_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE fcl assimp::assimp yaml-cpp TBB::tbb PNG::PNG placegrasp_cholmod gmp mpfr)
