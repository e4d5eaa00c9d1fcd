include(GoogleTest)

set(PLACEGRASP_DEFAULT_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data")

function(placegrasp_test_suite name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    PLACEGRASP_DEFAULT_DATA_DIR="${PLACEGRASP_DEFAULT_DATA_DIR}"
    PLACEGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PLACEGRASP_CLI="$<TARGET_FILE:placegrasp>")
  target_link_libraries(${name} PRIVATE placegrasp_experiments placegrasp_output placegrasp_core GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB_RECURSE core_tests CONFIGURE_DEPENDS core/*_test.cc)
placegrasp_test_suite(core_tests ${core_tests})
target_link_libraries(core_tests PRIVATE fcl)

file(GLOB_RECURSE experiments_tests CONFIGURE_DEPENDS experiments/*_test.cc)
placegrasp_test_suite(experiments_tests ${experiments_tests})

file(GLOB_RECURSE sim_tests CONFIGURE_DEPENDS sim/*_test.cc)
placegrasp_test_suite(sim_tests ${sim_tests})
find_package(mujoco REQUIRED)
target_link_libraries(sim_tests PRIVATE placegrasp_sim mujoco::mujoco)

file(GLOB_RECURSE cli_tests CONFIGURE_DEPENDS cli/*_test.cc)
placegrasp_test_suite(cli_tests ${cli_tests})
add_dependencies(cli_tests placegrasp)

file(GLOB_RECURSE solvers_tests CONFIGURE_DEPENDS solvers/*_test.cc)
placegrasp_test_suite(solvers_tests ${solvers_tests})
target_link_libraries(solvers_tests PRIVATE placegrasp_solvers)

# The Python bindings, the viewer page in headless Chromium and the notebook's script (pytest and
# Python from Debian: python3-pytest, chromium, python3-pil, python3-matplotlib).
set(python_environment "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
  "PLACEGRASP_CLI=$<TARGET_FILE:placegrasp>" "PYTHONDONTWRITEBYTECODE=1")
add_test(NAME python.bindings COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
  ${PROJECT_SOURCE_DIR}/python/tests)
# `make python`'s install into the user site-packages, tried under a temporary DESTDIR.
add_test(NAME python.install COMMAND ${Python3_EXECUTABLE}
  ${PROJECT_SOURCE_DIR}/python/tests/install_check.py ${PROJECT_BINARY_DIR} ${PLACEGRASP_PYTHON_SITE})
add_test(NAME viewer.browser COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
  ${PROJECT_SOURCE_DIR}/tests/viewer)
# The malformed-input matrix and the interrupts: the CLI only, so the sanitizer build runs them
# too.
add_test(NAME cli.malformed_inputs COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
  ${PROJECT_SOURCE_DIR}/tests/cli/test_malformed_inputs.py)
add_test(NAME cli.interrupts COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
  ${PROJECT_SOURCE_DIR}/tests/cli/test_interrupts.py)
# Experiments as shards: serial, --jobs 2 and a Dask LocalCluster (python3-distributed).
add_test(NAME experiments.shards COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
  ${PROJECT_SOURCE_DIR}/tests/experiments/test_shards.py)
set_tests_properties(cli.malformed_inputs cli.interrupts experiments.shards PROPERTIES ENVIRONMENT
  "${python_environment}")
# paper/: the script on hand-made tables, and the committed tables against the committed results.
add_test(NAME paper.make_paper COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
  ${PROJECT_SOURCE_DIR}/tests/experiments/test_make_paper.py)
add_test(NAME paper.tables_match_results COMMAND ${Python3_EXECUTABLE}
  ${PROJECT_SOURCE_DIR}/paper/make_paper.py --check)
# The pairing of two method rows' trials (experiments/evaluation/paired_trials.py).
add_test(NAME experiments.paired_trials COMMAND ${Python3_EXECUTABLE} -m pytest -q
  -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/experiments/test_paired_trials.py)
set_tests_properties(paper.make_paper paper.tables_match_results experiments.paired_trials
  PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
add_test(NAME notebooks.demo_analysis COMMAND ${Python3_EXECUTABLE}
  ${PROJECT_SOURCE_DIR}/notebooks_data/demo_analysis.py)
add_test(NAME notebooks.notebook_matches_script COMMAND ${Python3_EXECUTABLE}
  ${PROJECT_SOURCE_DIR}/notebooks_data/make_notebook.py --check)
set_tests_properties(python.bindings notebooks.demo_analysis PROPERTIES ENVIRONMENT
  "${python_environment};PLACEGRASP_FIGURES=${CMAKE_CURRENT_BINARY_DIR}/figures")
# The screenshot the README shows is this test's (build/tests/viewer.png).
set_tests_properties(viewer.browser PROPERTIES ENVIRONMENT
  "${python_environment};PLACEGRASP_SCREENSHOT=${CMAKE_CURRENT_BINARY_DIR}/viewer.png;PLACEGRASP_REPLAY_SCREENSHOT=${CMAKE_CURRENT_BINARY_DIR}/replay.png")
# Decisions against the baseline committed before the redesign (tests/regression/baseline/):
# the same feasibility, reasons, witnesses and clearances for the demo, an all-placements
# nominal run, a hybrid run, a comparison and the real-mesh config (when ../shared/data is there).
add_test(NAME regression.decisions COMMAND ${Python3_EXECUTABLE}
  ${PROJECT_SOURCE_DIR}/tests/regression/decisions.py check)
set_tests_properties(regression.decisions PROPERTIES ENVIRONMENT "${python_environment}")
