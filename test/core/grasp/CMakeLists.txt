baseplan_add_test(test_cuboid_grasps SOURCES test_cuboid_grasps.cpp LIBS baseplan::grasp)
