# The `placegrasp` Python module (pybind11), built beside the libraries: `make python`, then
# PYTHONPATH=build/python /usr/bin/python3 -c "import placegrasp".
find_package(pybind11 2.6 CONFIG REQUIRED)
# NO_EXTRAS: no LTO (serial on this machine, and nothing to gain across one file).
pybind11_add_module(placegrasp_python NO_EXTRAS placegrasp_module.cc)
set_target_properties(placegrasp_python PROPERTIES OUTPUT_NAME placegrasp)
target_link_libraries(placegrasp_python PRIVATE placegrasp_experiments placegrasp_output placegrasp_solvers
  placegrasp_core)
