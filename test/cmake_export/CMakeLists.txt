# The find_package(baseplan) test: installs this build into a fresh prefix, then configures, builds
# and runs a tiny outside project (consumer/) that uses the installed package only.
add_test(NAME test_cmake_export
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DC_COMPILER=${CMAKE_C_COMPILER}
    -DSANITIZE=${BASEPLAN_SANITIZE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_export_test.cmake)
set_tests_properties(test_cmake_export PROPERTIES TIMEOUT 600)
baseplan_sanitizer_environment(test_cmake_export)
