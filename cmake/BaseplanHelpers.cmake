# Small helpers shared by every module.

# baseplan_warnings(<target>): the project's warning set.
function(baseplan_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-unused-parameter)
endfunction()

# baseplan_add_test(<name> SOURCES <files…> [LIBS <targets…>] [LABELS <labels…>] [TIMEOUT <s>])
# One gtest executable registered with ctest. Tests get two compile definitions:
#   BASEPLAN_SOURCE_DIR       the repository root (for data/…)
#   BASEPLAN_SHARED_DATA_DIR  ../shared/data (real data; tests skip with a message when absent)
function(baseplan_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} baseplan_test_utils GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    BASEPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BASEPLAN_SHARED_DATA_DIR="${BASEPLAN_SHARED_DATA_DIR}")
  baseplan_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT}
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  if(ARG_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}")
  endif()
endfunction()
