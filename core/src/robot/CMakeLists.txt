target_sources(baseplan_core PRIVATE
  robot_model.cpp
  kinematics.cpp
)
