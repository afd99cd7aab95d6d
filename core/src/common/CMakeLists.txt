target_sources(baseplan_core PRIVATE
  pose.cpp
  yaml_reader.cpp
)
