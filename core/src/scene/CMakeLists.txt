target_sources(baseplan_core PRIVATE
  scene.cpp
  scenario_loader.cpp
  allowed_collisions.cpp
  robot_geometry.cpp
  collision_scene.cpp
)
