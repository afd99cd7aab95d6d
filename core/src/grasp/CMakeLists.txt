baseplan_add_module(grasp
  SOURCES cuboid_grasps.cpp gripper.cpp
  PUBLIC baseplan::common)
