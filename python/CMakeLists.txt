# The `placegrasp` Python package. The build tree's build/python/placegrasp holds the pybind11
# extension `_placegrasp` and the Python files of python/placegrasp (the Dask driver), copied at
# configure time; the tests import it from there. `make python` also installs it (component
# python) into PLACEGRASP_PYTHON_SITE, by default the user site-packages of Python3_EXECUTABLE,
# where `python3 -c "import placegrasp"` finds it without PYTHONPATH.
find_package(pybind11 2.6 CONFIG REQUIRED)
# NO_EXTRAS: no LTO (serial on this machine, and nothing to gain across one file).
pybind11_add_module(placegrasp_python NO_EXTRAS placegrasp_module.cc)
set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/placegrasp)
set_target_properties(placegrasp_python PROPERTIES OUTPUT_NAME _placegrasp
  LIBRARY_OUTPUT_DIRECTORY ${package_dir})
file(GLOB package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/placegrasp/*.py)
foreach(source ${package_sources})
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${package_dir}/${name} COPYONLY)
endforeach()
target_link_libraries(placegrasp_python PRIVATE placegrasp_experiments placegrasp_output placegrasp_solvers
  placegrasp_core)

execute_process(COMMAND ${Python3_EXECUTABLE} -m site --user-site
  OUTPUT_VARIABLE user_site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(PLACEGRASP_PYTHON_SITE "${user_site}" CACHE PATH
  "The site-packages folder `make python` installs the placegrasp package into")
install(TARGETS placegrasp_python LIBRARY DESTINATION ${PLACEGRASP_PYTHON_SITE}/placegrasp
  COMPONENT python)
install(FILES ${package_sources} DESTINATION ${PLACEGRASP_PYTHON_SITE}/placegrasp COMPONENT python)
