# End-to-end tests of the command-line tools: they run the built executables.
find_package(nlohmann_json REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
baseplan_add_test(test_reachability_apps SOURCES test_reachability_apps.cpp app_runner.cpp
                  LIBS baseplan::core nlohmann_json::nlohmann_json)
target_compile_definitions(test_reachability_apps PRIVATE
  BUILD_DB_APP="$<TARGET_FILE:build_reachability_db>"
  QUERY_APP="$<TARGET_FILE:query_reachability>")
baseplan_add_test(test_plan_apps SOURCES test_plan_apps.cpp app_runner.cpp
                  LIBS baseplan::core nlohmann_json::nlohmann_json)
target_compile_definitions(test_plan_apps PRIVATE
  PLAN_APP="$<TARGET_FILE:plan_scenario>"
  TRAY_DESIGN_APP="$<TARGET_FILE:tray_design>"
  RANDOM_SCHEMES_APP="$<TARGET_FILE:random_schemes>"
  PLAN_SESSION_APP="$<TARGET_FILE:plan_session>")
add_dependencies(test_plan_apps plan_scenario tray_design random_schemes plan_session)
baseplan_add_test(test_plan_session SOURCES test_plan_session.cpp app_runner.cpp
                  LIBS baseplan::core nlohmann_json::nlohmann_json ${OpenCV_LIBS} TIMEOUT 600)
target_compile_definitions(test_plan_session PRIVATE
  PLAN_SESSION_APP="$<TARGET_FILE:plan_session>"
  BUILD_DB_APP="$<TARGET_FILE:build_reachability_db>")
add_dependencies(test_plan_session plan_session build_reachability_db)
baseplan_add_test(test_exit_codes SOURCES test_exit_codes.cpp app_runner.cpp LIBS baseplan::reach
                  TIMEOUT 900)
target_compile_definitions(test_exit_codes PRIVATE APP_DIR="$<TARGET_FILE_DIR:plan_scenario>")
add_dependencies(test_exit_codes build_reachability_db query_reachability compute_regions
  plan_scenario plan_session record_session tray_design random_schemes fit_cuboids
  graspability_overlay generate_allowed_collisions)
baseplan_add_test(test_fetch_regression SOURCES test_fetch_regression.cpp app_runner.cpp
                  LIBS baseplan::core nlohmann_json::nlohmann_json TIMEOUT 300)
target_compile_definitions(test_fetch_regression PRIVATE
  PLAN_APP="$<TARGET_FILE:plan_scenario>"
  PLAN_SESSION_APP="$<TARGET_FILE:plan_session>"
  BUILD_DB_APP="$<TARGET_FILE:build_reachability_db>")
add_dependencies(test_fetch_regression plan_scenario plan_session build_reachability_db)
# Every tool's conventions (issue 15, item 4): --help example and exit codes, exit 2 for a bad
# option, exit 3 naming a missing or bad input file, --quiet, JSON (or nothing) on stdout, the
# database line. Prints the tool x check table.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME test_tool_conventions
  COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/check_tool_conventions.py"
          --apps "$<TARGET_FILE_DIR:plan_session>" --source "${PROJECT_SOURCE_DIR}")
set_tests_properties(test_tool_conventions PROPERTIES TIMEOUT 900)
baseplan_sanitizer_environment(test_tool_conventions)
# TIAGo end to end (test_tiago.py): needs the Python bindings, and example-robot-data and pin from
# PyPI in that Python (installed by the test when missing; exit 77 = skipped when they cannot be).
if(BASEPLAN_BUILD_PYTHON AND Python_EXECUTABLE)
  add_test(NAME test_tiago
    COMMAND ${Python_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/test_tiago.py"
            --apps "$<TARGET_FILE_DIR:plan_scenario>")
  set_tests_properties(test_tiago PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/bindings/python")
  baseplan_sanitizer_environment(test_tiago)
endif()
# ctest starts the longest tests first when it has no timings of its own (a clean clone): COST is
# their relative time under ASan (seconds, measured at stop 20), so that -j 2 does not end with one
# long test running alone.
set_tests_properties(test_tool_conventions PROPERTIES COST 460)
set_tests_properties(test_exit_codes PROPERTIES COST 160)
set_tests_properties(test_fetch_regression test_plan_apps PROPERTIES COST 65)
set_tests_properties(test_plan_session PROPERTIES COST 45)
