baseplan_add_test(test_pose SOURCES test_pose.cpp LIBS baseplan::common)
