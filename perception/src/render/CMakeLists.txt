target_sources(baseplan_perception PRIVATE
  render_scene.cpp
  depth_renderer.cpp
)
