# placegrasp_output: presentation above core (DESIGN §4): the viewer page and coloured PLY files
# of results and grasps.
file(GLOB output_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
placegrasp_library(placegrasp_output USES placegrasp_core
  SOURCES ${output_sources} ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cc)

# The viewer page's parts (three.js from npm, installed by `make deps` from the committed lock
# file), embedded so that `placegrasp view` writes a page that opens from disk with no network.
set(viewer_dir ${CMAKE_CURRENT_SOURCE_DIR}/viewer)
set(three_dir ${viewer_dir}/node_modules/three)
set(viewer_files ${three_dir}/build/three.module.min.js
  ${three_dir}/examples/jsm/controls/OrbitControls.js ${three_dir}/LICENSE ${viewer_dir}/viewer.js
  ${viewer_dir}/replay.js ${viewer_dir}/view.html)
foreach(file IN LISTS viewer_files)
  if(NOT EXISTS ${file})
    message(FATAL_ERROR "${file} is missing: run `make deps`, which runs npm ci in output/viewer")
  endif()
endforeach()
set(viewer_assets "Three=${three_dir}/build/three.module.min.js"
  "OrbitControls=${three_dir}/examples/jsm/controls/OrbitControls.js"
  "ThreeLicense=${three_dir}/LICENSE" "ViewerScript=${viewer_dir}/viewer.js"
  "ReplayScript=${viewer_dir}/replay.js"
  "PageTemplate=${viewer_dir}/view.html")
string(REPLACE ";" "|" viewer_assets "${viewer_assets}")
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cc
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cc
    "-DASSETS=${viewer_assets}" -P ${viewer_dir}/embed_assets.cmake
  DEPENDS ${viewer_files} ${viewer_dir}/embed_assets.cmake
  COMMENT "Embedding the viewer page's scripts"
  VERBATIM)
