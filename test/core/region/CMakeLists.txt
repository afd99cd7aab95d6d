baseplan_add_test(test_regions SOURCES test_regions.cpp LIBS baseplan::core)
baseplan_add_test(test_region_io SOURCES test_region_io.cpp LIBS baseplan::core)
baseplan_add_test(test_random_bin_targets SOURCES test_random_bin_targets.cpp LIBS baseplan::core)
baseplan_add_test(test_refined_ik SOURCES test_refined_ik.cpp LIBS baseplan::core)
