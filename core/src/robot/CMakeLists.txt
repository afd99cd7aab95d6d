baseplan_add_module(robot
  SOURCES robot_model.cpp arm_chain.cpp kinematics.cpp collision_mesh.cpp
  PUBLIC baseplan::common
  PRIVATE urdfdom::urdfdom_model console_bridge::console_bridge assimp::assimp)
