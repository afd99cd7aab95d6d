# Fetch's robot description: the defaults of every scenario whose robot.urdf is fetch.urdf in this
# folder (core/include/baseplan/scene/robot_description.h). The arm is the paper's: the 7 joints
# from base_link to gripper_link, the torso held fixed (robot.torso_height sets it).
root_link: base_link
tip_link: gripper_link
# arm_joints default: shoulder_pan, shoulder_lift, upperarm_roll, elbow_flex, forearm_roll,
# wrist_flex, wrist_roll (the movable base_link -> gripper_link joints that are not held)
held_joints: {torso_lift_joint: 0.0}
torso_joint: torso_lift_joint
allowed_collisions: allowed_collisions.yaml
# base_height: default, Fetch's (wheel radius 0.0603 m minus the axle height 0.055325 m)
