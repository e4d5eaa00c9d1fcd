include(GoogleTest)

set(PLACEGRASP_DEFAULT_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data")

function(placegrasp_test_suite name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    PLACEGRASP_DEFAULT_DATA_DIR="${PLACEGRASP_DEFAULT_DATA_DIR}"
    PLACEGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PLACEGRASP_CLI="$<TARGET_FILE:placegrasp>")
  target_link_libraries(${name} PRIVATE placegrasp_experiments placegrasp_core GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB core_tests CONFIGURE_DEPENDS core/*_test.cc)
placegrasp_test_suite(core_tests ${core_tests})
target_link_libraries(core_tests PRIVATE fcl)

file(GLOB experiments_tests CONFIGURE_DEPENDS experiments/*_test.cc)
placegrasp_test_suite(experiments_tests ${experiments_tests})

file(GLOB cli_tests CONFIGURE_DEPENDS cli/*_test.cc)
placegrasp_test_suite(cli_tests ${cli_tests})
add_dependencies(cli_tests placegrasp)

file(GLOB solvers_tests CONFIGURE_DEPENDS solvers/*_test.cc)
placegrasp_test_suite(solvers_tests ${solvers_tests})
target_link_libraries(solvers_tests PRIVATE placegrasp_solvers)
