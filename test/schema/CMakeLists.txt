# What the tools write, end to end on the bundled data: every plan.json / regions.json against the
# versioned schemas in docs/schema (skipped, exit 77, without the Python package jsonschema), and
# report.html in a real browser (skipped only without chromium).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
if(BASEPLAN_BUILD_APPS)
  # The tools run once, into the build folder (test_written_outputs, a ctest fixture), and both
  # checks read those outputs: running the same five tool runs again for each check doubled
  # their time. `ctest -R test_report_in_browser` runs the fixture first by itself.
  set(written_outputs "${CMAKE_CURRENT_BINARY_DIR}/written_outputs")
  add_test(NAME test_written_outputs
    COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/check_written_outputs.py"
            --apps "$<TARGET_FILE_DIR:plan_session>" --outputs "${written_outputs}" write)
  set_tests_properties(test_written_outputs PROPERTIES FIXTURES_SETUP written_outputs)
  add_test(NAME test_output_schemas
    COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/check_written_outputs.py"
            --apps "$<TARGET_FILE_DIR:plan_session>" --outputs "${written_outputs}" schema)
  add_test(NAME test_report_in_browser
    COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/check_written_outputs.py"
            --apps "$<TARGET_FILE_DIR:plan_session>" --outputs "${written_outputs}" browser)
  set_tests_properties(test_output_schemas test_report_in_browser PROPERTIES
    FIXTURES_REQUIRED written_outputs)
  # plan_session on a session built from the real PhoXi captures in <repository>/../shared/data/
  # depth (skipped only when that folder is absent).
  add_test(NAME test_real_capture_session
    COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/check_real_capture_session.py"
            --apps "$<TARGET_FILE_DIR:plan_session>")
  set_tests_properties(test_written_outputs test_output_schemas test_report_in_browser
    test_real_capture_session PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)
  # The tools they run draw with Cairo: fontconfig's process-lifetime cache (test/sanitizer).
  baseplan_sanitizer_environment(test_written_outputs test_output_schemas
                                 test_report_in_browser test_real_capture_session)
endif()
# ctest starts the longest tests first when it has no timings of its own (a clean clone): COST is
# their relative time under ASan (seconds, measured at stop 20), so that -j 2 does not end with one
# long test running alone.
if(TEST test_output_schemas)
  set_tests_properties(test_written_outputs PROPERTIES COST 180)
  set_tests_properties(test_output_schemas test_report_in_browser PROPERTIES COST 100)
endif()
