baseplan_add_module(grasp
  SOURCES cuboid_grasps.cpp
  PUBLIC baseplan::common)
