target_sources(baseplan_perception PRIVATE
  octomap_builder.cpp
)
