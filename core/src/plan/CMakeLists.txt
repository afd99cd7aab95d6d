target_sources(baseplan_core PRIVATE
  distance.cpp
  execution_check.cpp
  floor_map.cpp
  inscribed_circle.cpp
  intersections.cpp
  plan.cpp
  plan_writer.cpp
  route.cpp
  scenario_planning.cpp
  spacing_sweep.cpp
  stop_selection.cpp
  update_schemes.cpp
)
