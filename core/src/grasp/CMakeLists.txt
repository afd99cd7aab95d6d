target_sources(baseplan_core PRIVATE
  cuboid_grasps.cpp
)
