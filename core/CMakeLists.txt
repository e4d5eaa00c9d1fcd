# The model, one library per part, bottom-up (DESIGN §4). Each part links the parts it stands on
# and may include only their headers: placegrasp_library checks every include before compiling.
# No part includes a solver, physics or presentation header.
function(core_part part)
  cmake_parse_arguments(ARG "" "" "USES;CGAL;PUBLIC_LINK;PRIVATE_LINK" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/*.cc)
  set(cgal_sources)
  foreach(file IN LISTS ARG_CGAL)
    list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/${part}/${file})
    list(APPEND cgal_sources ${CMAKE_CURRENT_SOURCE_DIR}/${part}/${file})
  endforeach()
  placegrasp_library(placegrasp_${part} FOLDER ${part} USES ${ARG_USES} SOURCES ${sources}
    CGAL_SOURCES ${cgal_sources} PUBLIC_LINK ${ARG_PUBLIC_LINK} PRIVATE_LINK ${ARG_PRIVATE_LINK})
endfunction()

# util: progress bars, clocks, enum names, field errors, the host name, union-find, input
# file checks.
core_part(util)
# geometry: poses, triangle meshes, mesh files and reports, procedural meshes.
core_part(geometry USES placegrasp_util PUBLIC_LINK Eigen3::Eigen PRIVATE_LINK assimp::assimp)
# io: the YAML reader, JSON poses, .npy arrays, atomic output files.
core_part(io USES placegrasp_geometry PUBLIC_LINK yaml-cpp nlohmann_json::nlohmann_json)
# sdf: the field interface, every field, distance transforms, the environment as one field.
core_part(sdf USES placegrasp_io CGAL mesh_sdf.cc PRIVATE_LINK TBB::tbb)
# sensing: cameras, depth and cloud files, TSDF fusion, Poisson reconstruction, sensed bodies.
core_part(sensing USES placegrasp_sdf CGAL surface_reconstruction.cc
  PRIVATE_LINK TBB::tbb PNG::PNG assimp::assimp placegrasp_cholmod)
# grasps: grasps and their files, the gripper (boxes, or meshes from a URDF or a list),
# detectors, the antipodal test, part labels.
core_part(grasps USES placegrasp_sensing PRIVATE_LINK TBB::tbb ${urdfdom_LIBRARIES}
  ${console_bridge_LIBRARIES})
target_include_directories(placegrasp_grasps PRIVATE ${urdfdom_INCLUDE_DIRS}
  ${console_bridge_INCLUDE_DIRS})
# placement: placing sets, clearance (Eq. 1c/1d), the exact check, the placement problem, the
# PlacementSearch interface, the discrete search and the bounds over a cell of parameters.
core_part(placement USES placegrasp_grasps PRIVATE_LINK fcl TBB::tbb)
# scene: the scene aggregate, its reader and writer, building its sensed parts, its grasps.
core_part(scene USES placegrasp_placement PRIVATE_LINK TBB::tbb)
# filter: the one loop over grasps (Eq. 1a-1e) given a PlacementSearch, and the result file.
core_part(filter USES placegrasp_scene PRIVATE_LINK TBB::tbb)

# CGAL 5.5's Poisson_reconstruction_function::Cell_hint::get() binds *nullptr to a reference on
# its first call (in the header; the null cell then means "no hint"). UBSan's null check stops
# every sanitizer run there, so that one check is off in this file (make sanitize).
set_source_files_properties(sensing/surface_reconstruction.cc PROPERTIES COMPILE_OPTIONS
  -fno-sanitize=null)

# Everything in core, for the executables and tests that use all of it.
add_library(placegrasp_core INTERFACE)
target_link_libraries(placegrasp_core INTERFACE placegrasp_filter)
get_property(core_parts GLOBAL PROPERTY PLACEGRASP_ALLOWED_placegrasp_filter)
set_property(GLOBAL PROPERTY PLACEGRASP_ALLOWED_placegrasp_core "${core_parts}")
