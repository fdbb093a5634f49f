# GoogleTest suites of the core, one executable per part; data paths come in as definitions.
# Both point inside the repository (a user's clone has nothing beside it): data/ for the shipped
# maps and domains, tests/fixtures/ for test-only copies shared with the Python suite.
include(GoogleTest)

set(ACTMAP_TEST_DEFINITIONS
  ACTMAP_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  ACTMAP_FIXTURES_DIR="${PROJECT_SOURCE_DIR}/tests/fixtures")

function(actmap_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE actmap::core GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ${ACTMAP_TEST_DEFINITIONS})
  actmap_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

actmap_add_test(test_core version_test.cpp worker_threads_test.cpp)
add_subdirectory(grid)
add_subdirectory(actuation)
add_subdirectory(planning)
add_subdirectory(coverage)
add_subdirectory(execution)
