cmake_minimum_required(VERSION 3.20)
# C must be enabled: PCL's VTK config fails otherwise (MPI::MPI_C).
project(baseplan VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BASEPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BASEPLAN_BUILD_TESTS "Build the gtest suites" ON)
option(BASEPLAN_BUILD_BENCH "Build the Google Benchmark programs in test/bench" ON)
option(BASEPLAN_BUILD_APPS "Build the command-line tools in apps/" ON)
option(BASEPLAN_BUILD_PYTHON "Build the pybind11 extension in bindings/python" OFF)
option(BASEPLAN_FUZZ "Build the libFuzzer harnesses of test/fuzz (clang; ASan + UBSan)" OFF)
# Each module's sources compiled as one or a few translation units (CMake's unity build, 8 files
# each): the headers they share (Eigen, FCL, PCL) are parsed once. A full build of the libraries
# took 177 s of CPU against 267 s (Release, GCC 12, 2 cores); a one-file change recompiles its batch.
# scripts/test turns it on (a clean clone builds everything once); off for everyday builds.
option(BASEPLAN_UNITY_BUILD "Compile each module library as a unity build (full builds ~1/3 faster)" OFF)
set(BASEPLAN_SHARED_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Real data used by some tests (tests skip when it is absent)")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(BaseplanHelpers)

if(BASEPLAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "BASEPLAN_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang)")
  endif()
  # Every library instrumented for coverage and checked by ASan/UBSan; the harnesses link libFuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)  # see BASEPLAN_SANITIZE below
endif()

if(BASEPLAN_SANITIZE)
  # -fno-sanitize-address-use-after-scope: the use-after-scope check poisons and unpoisons every
  # stack temporary as its scope opens and closes. Eigen's fixed-size expressions are made of such
  # temporaries, and with the check on, a 4x4 transform product ran 14x slower than with ASan's
  # other checks alone (0.90 s vs 0.066 s for 2 M products, GCC 12 -O2). Heap overflows,
  # use-after-free, stack and global buffer overflows and leaks are still detected.
  #
  # -fno-sanitize=alignment,null,pointer-overflow: with any one of these three UBSan checks on, GCC
  # keeps Eigen's small products out of line, and the same 2 M products took 0.45 s against 0.14 s
  # with all three off (one alone off gains nothing). Regions are such products; the tests spent most
  # of their time there. The fuzz build (BASEPLAN_FUZZ above: clang, every UBSan check) keeps all
  # three on every file reader, where a misaligned or null pointer could come from the input. ASan
  # still reports a null dereference (SEGV) and any access outside an object.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-address-use-after-scope
                      -fno-sanitize=alignment,null,pointer-overflow
                      -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # --as-needed: Debian's GCC links with --as-needed except under -fsanitize, and then every tool
  # loads all the libraries its link line names (283 for compute_regions instead of 168). Their
  # symbol look-ups made each tool's start 0.54 s instead of 0.17 s, and the tests start tools
  # about 320 times.
  add_link_options(-fsanitize=address,undefined -Wl,--as-needed)
  # Under ASan Eigen switches to its own aligned malloc (header-only, so per translation unit), while
  # the uninstrumented shared libraries built with Eigen (KDL, Ceres) use plain malloc; Eigen template
  # code interposed across the two then frees with the wrong scheme (heap-buffer-overflow in
  # KDL::ChainIkSolverPos_LMA). glibc malloc is 16-byte aligned on x86-64: keep Eigen on plain malloc.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

add_subdirectory(core)
add_subdirectory(perception)
include(BaseplanInstall)
if(BASEPLAN_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(BASEPLAN_FUZZ)
  add_subdirectory(test/fuzz)  # the libFuzzer programs only
elseif(BASEPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(BASEPLAN_BUILD_PYTHON)
  add_subdirectory(bindings/python)
endif()
