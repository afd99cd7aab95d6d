# Small helpers shared by every module.

# baseplan_warnings(<target>): the project's warning set.
function(baseplan_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-unused-parameter)
endfunction()

# baseplan_add_module(<module> [HEADER_ONLY] [INCLUDE_DIR <dir>] SOURCES <files…>
#                     [PUBLIC <targets…>] [PRIVATE <targets…>])
# One module = one library target baseplan_<module> (alias baseplan::<module>, exported as
# baseplan::<module>): its public headers are include/baseplan/<module>/ under INCLUDE_DIR (default
# core/include), its sources the given files. PUBLIC lists what its public headers include (other
# modules, Eigen, OpenCV…), PRIVATE what only its sources use. The allowed arrows between modules
# are checked by test/architecture (see docs/ARCHITECTURE.md).
function(baseplan_add_module module)
  cmake_parse_arguments(ARG "HEADER_ONLY" "INCLUDE_DIR" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  if(NOT ARG_INCLUDE_DIR)
    set(ARG_INCLUDE_DIR "${PROJECT_SOURCE_DIR}/core/include")
  endif()
  if(NOT EXISTS "${ARG_INCLUDE_DIR}/baseplan/${module}")
    message(FATAL_ERROR "baseplan_add_module(${module}): no headers at ${ARG_INCLUDE_DIR}/baseplan/${module}")
  endif()
  set(target baseplan_${module})
  if(ARG_HEADER_ONLY)
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE
      $<BUILD_INTERFACE:${ARG_INCLUDE_DIR}> $<INSTALL_INTERFACE:include>)
    target_link_libraries(${target} INTERFACE ${ARG_PUBLIC})
  else()
    if(NOT ARG_SOURCES)
      message(FATAL_ERROR "baseplan_add_module(${module}): no SOURCES")
    endif()
    add_library(${target} STATIC ${ARG_SOURCES})
    target_include_directories(${target} PUBLIC
      $<BUILD_INTERFACE:${ARG_INCLUDE_DIR}> $<INSTALL_INTERFACE:include>)
    target_link_libraries(${target} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
    baseplan_warnings(${target})
    if(BASEPLAN_UNITY_BUILD)  # see CMakeLists.txt
      set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
      # A .cpp included in a batch looks like a header to GCC, which then warns that a class of
      # ours has a member whose type is in that file's anonymous namespace (it is the same file).
      target_compile_options(${target} PRIVATE -Wno-subobject-linkage)
    endif()
  endif()
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${module})
  add_library(baseplan::${module} ALIAS ${target})
  set_property(GLOBAL APPEND PROPERTY BASEPLAN_MODULE_TARGETS ${target})
endfunction()

# baseplan_add_subdirectories(<dir> <names…>): add_subdirectory for each name; a name without a
# CMakeLists.txt is an error (a mistyped module is never skipped silently).
function(baseplan_add_subdirectories dir)
  foreach(name ${ARGN})
    if(NOT EXISTS "${dir}/${name}/CMakeLists.txt")
      message(FATAL_ERROR "${dir}/${name}/CMakeLists.txt does not exist")
    endif()
    add_subdirectory("${dir}/${name}")
  endforeach()
endfunction()

# baseplan_sanitizer_environment(<test>…): under BASEPLAN_SANITIZE, LeakSanitizer reads the
# suppressions of test/sanitizer/lsan.supp (leaks inside system libraries only) in these tests and
# in the tools they run.
function(baseplan_sanitizer_environment)
  if(BASEPLAN_SANITIZE)
    set_tests_properties(${ARGN} PROPERTIES ENVIRONMENT
      "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/test/sanitizer/lsan.supp:print_suppressions=0")
  endif()
endfunction()

# baseplan_test_optimization(<target>): the code of a test executable is compiled at -O1 (the
# libraries it tests keep the build type's -O2/-O3). Tests are compiled once and run once, mostly
# inside the libraries: -O1 compiles a test 25 % (Release) to 40 % (ASan) faster (test_regions.cpp:
# 9.7 -> 7.3 s, and 29 -> 17.5 s under ASan, GCC 12). Debug builds keep -O0.
function(baseplan_test_optimization target)
  target_compile_options(${target} PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O1>)
endfunction()

# baseplan_sanitizer_test_optimization(<target>): the same for the tools in a BASEPLAN_SANITIZE
# build, a build made only to be tested (the tools hold no algorithm: apps/ parses options and calls
# the libraries). Release tools keep the build type's optimisation.
function(baseplan_sanitizer_test_optimization target)
  if(BASEPLAN_SANITIZE)
    baseplan_test_optimization(${target})
  endif()
endfunction()

# baseplan_add_test(<name> SOURCES <files…> [LIBS <targets…>] [LABELS <labels…>] [TIMEOUT <s>]
#                   [NO_PCH])
# One gtest executable registered with ctest. Tests get two compile definitions:
#   BASEPLAN_SOURCE_DIR       the repository root (for data/…)
#   BASEPLAN_SHARED_DATA_DIR  ../shared/data (real data; tests skip with a message when absent)
# and are compiled at -O1 with the precompiled header of baseplan_test_pch (test/test_utils);
# NO_PCH for a test that GCC could not use it in (PCL's targets add -fPIC to their users).
function(baseplan_add_test name)
  cmake_parse_arguments(ARG "NO_PCH" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} baseplan_test_utils GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    BASEPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BASEPLAN_SHARED_DATA_DIR="${BASEPLAN_SHARED_DATA_DIR}")
  baseplan_warnings(${name})
  baseplan_test_optimization(${name})
  if(TARGET baseplan_test_pch AND NOT ARG_NO_PCH)  # test/test_utils: system headers, precompiled
    target_precompile_headers(${name} REUSE_FROM baseplan_test_pch)
  endif()
  add_test(NAME ${name} COMMAND ${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT}
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  baseplan_sanitizer_environment(${name})
  if(ARG_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}")
  endif()
endfunction()
