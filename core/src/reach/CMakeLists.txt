baseplan_add_module(reach
  SOURCES joint_grid.cpp voxel_grid.cpp reachability_db.cpp reachability_db_build.cpp
  PUBLIC baseplan::robot
  PRIVATE Threads::Threads)
