# One small main() per executable: parsing, calling the libraries and printing only. Every
# apps/<name>.cpp becomes the tool <name>; apps/cli is what they share (exit codes, options).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

add_library(baseplan_cli STATIC cli/cli.cpp)
target_include_directories(baseplan_cli PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(baseplan_cli PUBLIC baseplan::pipeline CLI11::CLI11)
baseplan_warnings(baseplan_cli)

file(GLOB app_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(src ${app_sources})
  get_filename_component(app ${src} NAME_WE)
  add_executable(${app} ${src})
  target_link_libraries(${app} PRIVATE baseplan_cli baseplan::session baseplan::report
                        nlohmann_json::nlohmann_json)
  baseplan_warnings(${app})
  baseplan_sanitizer_test_optimization(${app})
endforeach()
baseplan_sanitizer_test_optimization(baseplan_cli)
# query_reachability's default robot: the bundled Fetch (absolute, so that any working folder works).
target_compile_definitions(query_reachability PRIVATE
  BASEPLAN_BUNDLED_FETCH_URDF="${PROJECT_SOURCE_DIR}/data/robots/fetch/fetch.urdf")
