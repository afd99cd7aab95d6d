baseplan_add_test(test_depth_renderer SOURCES test_depth_renderer.cpp LIBS baseplan::perception)
