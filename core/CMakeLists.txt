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
  result_viewer.cc
  sample_tree.cc
  scene_loader.cc
  sensed_geometry.cc
  signed_distance_field.cc
  simulated_camera.cc
  task_filter.cc
  triangle_mesh.cc
  tsdf_volume.cc
  yaml_file.cc
  ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cc
)
target_include_directories(placegrasp_core PUBLIC ${PROJECT_SOURCE_DIR})

# CGAL stays in these two translation units: it is slow to compile and its -frounding-math
# should not reach the hot loops of the other files.
add_library(placegrasp_cgal OBJECT mesh_sdf.cc surface_reconstruction.cc)
target_include_directories(placegrasp_cgal PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(placegrasp_cgal PRIVATE CGAL::CGAL Eigen3::Eigen placegrasp_cholmod)
set_target_properties(placegrasp_cgal PROPERTIES POSITION_INDEPENDENT_CODE ON)
# CGAL 5.5's Poisson_reconstruction_function::Cell_hint::get() binds *nullptr to a reference on
# its first call (in the header; the null cell then means "no hint"). UBSan's null check stops
# every sanitizer run there, so that one check is off in this file (make sanitize).
set_source_files_properties(surface_reconstruction.cc PROPERTIES COMPILE_OPTIONS -fno-sanitize=null)
target_sources(placegrasp_core PRIVATE $<TARGET_OBJECTS:placegrasp_cgal>)
target_link_libraries(placegrasp_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE fcl assimp::assimp yaml-cpp TBB::tbb PNG::PNG placegrasp_cholmod gmp mpfr)

# The viewer page's parts (three.js from npm, installed by `make deps` from the committed lock
# file), embedded so that `placegrasp view` writes a page that opens from disk with no network.
set(viewer_dir ${CMAKE_CURRENT_SOURCE_DIR}/viewer)
set(three_dir ${viewer_dir}/node_modules/three)
set(viewer_files ${three_dir}/build/three.module.min.js
  ${three_dir}/examples/jsm/controls/OrbitControls.js ${three_dir}/LICENSE ${viewer_dir}/viewer.js
  ${viewer_dir}/view.html)
foreach(file IN LISTS viewer_files)
  if(NOT EXISTS ${file})
    message(FATAL_ERROR "${file} is missing: run `make deps`, which runs npm ci in core/viewer")
  endif()
endforeach()
set(viewer_assets "Three=${three_dir}/build/three.module.min.js"
  "OrbitControls=${three_dir}/examples/jsm/controls/OrbitControls.js"
  "ThreeLicense=${three_dir}/LICENSE" "ViewerScript=${viewer_dir}/viewer.js"
  "PageTemplate=${viewer_dir}/view.html")
string(REPLACE ";" "|" viewer_assets "${viewer_assets}")
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cc
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cc
    "-DASSETS=${viewer_assets}" -P ${viewer_dir}/embed_assets.cmake
  DEPENDS ${viewer_files} ${viewer_dir}/embed_assets.cmake
  COMMENT "Embedding the viewer page's scripts"
  VERBATIM)
