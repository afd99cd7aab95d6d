target_sources(baseplan_perception PRIVATE
  plane_fit.cpp
  cuboid_fit.cpp
)
