# The layering test (docs/ARCHITECTURE.md, "Allowed dependencies") and its self-test, which shows
# that a forbidden include is caught.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME test_layering
  COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py" --root "${PROJECT_SOURCE_DIR}")
add_test(NAME test_layering_catches_a_forbidden_include
  COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py" --self-test --root "${PROJECT_SOURCE_DIR}")
set_tests_properties(test_layering test_layering_catches_a_forbidden_include PROPERTIES TIMEOUT 120)
