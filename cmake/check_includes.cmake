# Fails the build when a file includes a project header from a part its library may not use
# (DESIGN §4: cli, python, bench -> experiments -> sim, solvers, output -> core; inside core each
# part uses only the parts below it). Run by placegrasp_library() before a library compiles.
#   -DNAME=<part>  -DALLOWED=<dir;dir;...>  -DFILES=<file;file;...>  -DSTAMP=<file>
string(REPLACE "|" ";" allowed "${ALLOWED}")
string(REPLACE "|" ";" files "${FILES}")
set(errors "")
foreach(file IN LISTS files)
  file(STRINGS "${file}" includes REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
  foreach(line IN LISTS includes)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([^\"]*)\".*" "\\1" header "${line}")
    # Only the project's own folders are checked; a header beside its file is always allowed.
    if(NOT header MATCHES "^(core|solvers|sim|experiments|output|cli|python|bench)/")
      continue()
    endif()
    get_filename_component(folder "${header}" DIRECTORY)
    if(header MATCHES "^core/")
      # core/<part>/file.h: the part is the folder.
      set(part "${folder}")
    else()
      string(REGEX REPLACE "/.*" "" part "${header}")
    endif()
    list(FIND allowed "${part}" found)
    if(found EQUAL -1)
      string(APPEND errors "  ${file} includes \"${header}\": ${NAME} may include only ${ALLOWED}\n")
    endif()
  endforeach()
endforeach()
if(errors)
  string(REPLACE "|" ", " allowed_text "${ALLOWED}")
  message(FATAL_ERROR "An include points against the dependency direction (DESIGN §4):\n${errors}"
    "Move the code to the part that may use it, or the header to a lower part.")
endif()
file(WRITE "${STAMP}" "")
