baseplan_add_test(test_regions SOURCES test_regions.cpp LIBS baseplan::region baseplan::pipeline)
baseplan_add_test(test_region_io SOURCES test_region_io.cpp LIBS baseplan::region baseplan::pipeline)
# ctest starts the longest tests first when it has no timings of its own (a clean clone): COST is
# their relative time under ASan (seconds, measured at stop 20), so that -j 2 does not end with one
# long test running alone.
set_tests_properties(test_regions PROPERTIES COST 45)
baseplan_add_test(test_region_diagnosis SOURCES test_region_diagnosis.cpp
  LIBS baseplan::region baseplan::pipeline)
