# Helpers shared by the test suites: paths to project and shared data, synthetic generators.
add_library(baseplan_test_utils STATIC
  test_paths.cpp
)
target_include_directories(baseplan_test_utils PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(baseplan_test_utils PRIVATE
  BASEPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BASEPLAN_SHARED_DATA_DIR="${BASEPLAN_SHARED_DATA_DIR}")
target_link_libraries(baseplan_test_utils PUBLIC baseplan::common GTest::gtest)

# The precompiled header that every test executable reuses (baseplan_add_test): the system headers
# nearly every test parses, about 2.5 s of a test's 7 to 9 s of compilation (GCC 12). Its donor is
# an object library compiled like a test executable: GCC ignores a precompiled header made with
# another -fpie setting (libraries get -fPIC), other warning options that change predefined macros
# (-Wpedantic) or other debug info.
add_library(baseplan_test_pch OBJECT test_pch.cpp)
set_target_properties(baseplan_test_pch PROPERTIES POSITION_INDEPENDENT_CODE OFF)
target_compile_options(baseplan_test_pch PRIVATE -fPIE)
target_link_libraries(baseplan_test_pch PRIVATE baseplan::common GTest::gtest GTest::gmock)
baseplan_test_optimization(baseplan_test_pch)
baseplan_warnings(baseplan_test_pch)  # -Wpedantic changes predefined macros (__cpp_runtime_arrays)
target_precompile_headers(baseplan_test_pch PRIVATE
  <gtest/gtest.h> <gmock/gmock.h> <Eigen/Dense> <Eigen/Geometry>
  <algorithm> <chrono> <cmath> <cstdio> <cstdlib> <filesystem> <fstream> <functional> <iostream>
  <map> <memory> <optional> <random> <set> <sstream> <string> <tuple> <vector>)
