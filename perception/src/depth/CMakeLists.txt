target_sources(baseplan_perception PRIVATE
  camera_intrinsics.cpp
)
