# The `placegrasp` Python package, built beside the libraries: `make python`, then
# PYTHONPATH=build/python /usr/bin/python3 -c "import placegrasp". The package folder
# build/python/placegrasp holds the pybind11 extension `_placegrasp` and the Python files of
# python/placegrasp (the Dask driver), copied at configure time.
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
