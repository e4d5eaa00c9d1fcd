# placegrasp_library(<target> FOLDER <folder> [USES <targets>] [SOURCES <files>]
#                    [CGAL_SOURCES <files>] [PUBLIC_LINK <libs>] [PRIVATE_LINK <libs>])
#
# One library per part (DESIGN §4). USES names the placegrasp libraries the part stands on; they
# are linked PUBLIC, and the part's files may include headers of those parts (and of the parts
# they stand on) and of no other: a check runs before the part compiles and fails the build on
# an include against the direction. CGAL_SOURCES compile in an object library of their own so
# that CGAL's -frounding-math and compile cost stay out of the part's other files.
set(PLACEGRASP_INCLUDE_CHECK ${CMAKE_CURRENT_LIST_DIR}/check_includes.cmake)

function(placegrasp_library target)
  cmake_parse_arguments(ARG "" "FOLDER" "USES;SOURCES;CGAL_SOURCES;PUBLIC_LINK;PRIVATE_LINK"
    ${ARGN})
  add_library(${target} ${ARG_SOURCES})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PUBLIC ${ARG_USES} ${ARG_PUBLIC_LINK} PRIVATE ${ARG_PRIVATE_LINK})
  if(ARG_CGAL_SOURCES)
    add_library(${target}_cgal OBJECT ${ARG_CGAL_SOURCES})
    target_include_directories(${target}_cgal PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${target}_cgal PRIVATE CGAL::CGAL Eigen3::Eigen nlohmann_json::nlohmann_json
      placegrasp_cholmod)
    target_sources(${target} PRIVATE $<TARGET_OBJECTS:${target}_cgal>)
    target_link_libraries(${target} PRIVATE gmp mpfr)
  endif()

  # The folders this part may include: its own and those of every part it uses.
  file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/${ARG_FOLDER})
  string(REGEX REPLACE "/$" "" folder "${folder}")
  if(NOT folder MATCHES "^core/")
    string(REGEX REPLACE "/.*" "" folder "${folder}")
  endif()
  set(allowed ${folder})
  foreach(used IN LISTS ARG_USES)
    get_property(used_allowed GLOBAL PROPERTY PLACEGRASP_ALLOWED_${used})
    list(APPEND allowed ${used_allowed})
  endforeach()
  list(REMOVE_DUPLICATES allowed)
  set_property(GLOBAL PROPERTY PLACEGRASP_ALLOWED_${target} "${allowed}")

  file(GLOB_RECURSE headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${ARG_FOLDER}/*.h)
  set(files)
  foreach(source IN LISTS ARG_SOURCES ARG_CGAL_SOURCES)
    if(NOT IS_ABSOLUTE ${source})
      set(source ${CMAKE_CURRENT_SOURCE_DIR}/${source})
    endif()
    if(source MATCHES "^${PROJECT_SOURCE_DIR}/")
      list(APPEND files ${source})
    endif()
  endforeach()
  list(APPEND files ${headers})
  string(REPLACE ";" "|" allowed_arg "${allowed}")
  string(REPLACE ";" "|" files_arg "${files}")
  set(stamp ${CMAKE_CURRENT_BINARY_DIR}/${target}.includes_checked)
  add_custom_command(OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} -DNAME=${target} "-DALLOWED=${allowed_arg}" "-DFILES=${files_arg}"
      -DSTAMP=${stamp} -P ${PLACEGRASP_INCLUDE_CHECK}
    DEPENDS ${files} ${PLACEGRASP_INCLUDE_CHECK}
    COMMENT "Checking the includes of ${target} against the dependency direction"
    VERBATIM)
  add_custom_target(${target}_includes DEPENDS ${stamp})
  add_dependencies(${target} ${target}_includes)
  if(TARGET ${target}_cgal)
    add_dependencies(${target}_cgal ${target}_includes)
  endif()
endfunction()
