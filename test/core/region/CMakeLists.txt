baseplan_add_test(test_regions SOURCES test_regions.cpp LIBS baseplan::region baseplan::pipeline)
baseplan_add_test(test_region_io SOURCES test_region_io.cpp LIBS baseplan::region baseplan::pipeline)
