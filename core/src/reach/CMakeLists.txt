target_sources(baseplan_core PRIVATE
  joint_grid.cpp
  voxel_grid.cpp
  reachability_db.cpp
  reachability_db_build.cpp
  db_ik_query.cpp
  database_cache.cpp
)
