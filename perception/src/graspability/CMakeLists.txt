target_sources(baseplan_perception PRIVATE
  autolab_calib.cpp
  bin_interior.cpp
  graspability.cpp
  graspability_overlay.cpp
  hand_model.cpp
)
