# Helpers shared by the test suites: paths to project and shared data, synthetic generators.
add_library(baseplan_test_utils STATIC
  test_paths.cpp
)
target_include_directories(baseplan_test_utils PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(baseplan_test_utils PRIVATE
  BASEPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BASEPLAN_SHARED_DATA_DIR="${BASEPLAN_SHARED_DATA_DIR}")
target_link_libraries(baseplan_test_utils PUBLIC baseplan::common GTest::gtest)
