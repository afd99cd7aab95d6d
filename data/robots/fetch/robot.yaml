# Fetch's robot description: the defaults of every scenario whose robot.urdf is fetch.urdf in this
# folder (core/include/baseplan/scene/robot_description.h). The arm is the paper's: the 7 joints
# from base_link to gripper_link, the torso held fixed (robot.torso_height sets it).
urdf: fetch.urdf   # the tools' --robot without --urdf; a scenario's robot.urdf overrides it
root_link: base_link
tip_link: gripper_link
# arm_joints default: shoulder_pan, shoulder_lift, upperarm_roll, elbow_flex, forearm_roll,
# wrist_flex, wrist_roll (the movable base_link -> gripper_link joints that are not held)
held_joints: {torso_lift_joint: 0.0}
torso_joint: torso_lift_joint
allowed_collisions: allowed_collisions.yaml
# base_height: default, Fetch's (wheel radius 0.0603 m minus the axle height 0.055325 m)
# The parallel gripper (grasp/gripper.h). Each finger pad's inner face lies on its finger link's
# origin, 0.015425 m from gripper_link's x-z plane with the finger joints at 0 (fetch.urdf), so the
# closed gap is 2 x 0.015425 m and each finger moves half of the opening beyond it (joint limits
# 0 to 0.05 m). max_opening 0.1 m: Fetch's largest finger gap. gripper_link's x points out of the
# palm, its y is the closing axis (baseplan's grasp convention, so the axes are the defaults).
gripper:
  finger_joints: [l_gripper_finger_joint, r_gripper_finger_joint]
  closed_gap: 0.03085
  min_opening: 0.0
  max_opening: 0.1
  approach_axis: x
  closing_axis: y
# The base on the floor, for routing between stops (scene/scene.h BaseFootprint; these are the
# defaults): floor obstacles grown by the 0.30 m base radius; the 0.36 m tall base fits under a
# table top above 0.38 m, where the torso column (0.10 m) is what meets it; obstacles below 1.10 m
# (the robot, torso down) block the floor.
footprint: {radius: 0.30, base_top: 0.38, upper_body_radius: 0.10, height: 1.10}
