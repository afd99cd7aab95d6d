# Google Benchmark programs: every test/bench/<name>.cpp becomes bench_<name>. Not run by ctest;
# run them by hand (or via scripts/bench) for the figures in the issues' notes.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench_${name} ${src})
  target_link_libraries(bench_${name} PRIVATE baseplan::session baseplan::core baseplan_test_utils
                        benchmark::benchmark)
  target_compile_definitions(bench_${name} PRIVATE BASEPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             BASEPLAN_SHARED_DATA_DIR="${BASEPLAN_SHARED_DATA_DIR}")
endforeach()
