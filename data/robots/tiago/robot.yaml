# TIAGo (PAL Robotics) as a second robot, to show that nothing in baseplan is Fetch-only. Its URDF and
# meshes are NOT in this repository (their licence is their own): they come from the PyPI package
# example-robot-data (pip install example-robot-data; tested with 6.0.0), installed at test time. The
# URDF is named through the package search path: set
#   BASEPLAN_PACKAGE_PATH=<site-packages>/cmeel.prefix/share
# (python -c "import cmeel, os; print(os.path.join(cmeel.__path__[0], '..', 'cmeel.prefix', 'share'))"
# or look for tiago.urdf under the wheel's cmeel.prefix/share/example-robot-data). The URDF's own
# mesh URIs (package://example-robot-data/...) are then found in the URDF's ancestor folders.
#
# Own choices (scene/robot_description.h keys):
# - root_link base_footprint: the floor frame of the mobile base (base_link is 0.0985 m above it), so
#   base_height is 0.
# - the arm: arm_1_joint .. arm_7_joint, found as the movable base_footprint -> hand_grasping_frame
#   joints that are not held; torso_lift_joint (prismatic, 0 to 0.35 m) is held, 0.3 m by default
#   (a bench at 0.55 m is below the shoulder then). Head and hand joints are held at 0.
# - tip_link hand_grasping_frame: the hey5 hand's grasp frame, 0.13 m ahead of the palm along the
#   palm's x, which is the direction the hand approaches along, as baseplan's grasp frames need
#   (grasp/grasp_set.h: x approach). The hand has no prismatic fingers, so a grasp's opening width
#   does not move it. The hand is held in one pre-grasp shape instead (joint_values below): every
#   finger joint (flex and the underactuation model's "virtual" joints) bent 0.5 rad, so that the
#   fingers and the thumb curl round the grasping frame. Straight (all at 0) the fingertips reach
#   0.07 m past the grasping frame, through a tray's floor for any top-down grasp of a 5 cm part;
#   bent 0.5 rad they end about 0.02 m below it, beside the part. Own choice, measured on the URDF.
# - ignored_collision_links: hand_safety_box is a 0.2 x 0.115 x 0.18 m box drawn around the whole
#   hand (for conservative motion planning); it reaches 0.07 m past the grasping frame and is wider
#   than the part spacing, so with it no grasp in a tray would pass. The hand's own meshes (palm,
#   fingers, thumb) are checked instead.
# - allowed_collisions.yaml: made by our generate_allowed_collisions from the installed URDF and
#   this file (link names only); test_tiago checks that a fresh generation gives the same list.
urdf: package://example-robot-data/robots/tiago_description/robots/tiago.urdf
root_link: base_footprint
tip_link: hand_grasping_frame
held_joints: {torso_lift_joint: 0.3}
torso_joint: torso_lift_joint
base_height: 0.0
ignored_collision_links: [hand_safety_box]
joint_values: {
  hand_index_virtual_1_joint: 0.5, hand_index_flex_1_joint: 0.5, hand_index_virtual_2_joint: 0.5, hand_index_flex_2_joint: 0.5, hand_index_virtual_3_joint: 0.5, hand_index_flex_3_joint: 0.5,
  hand_middle_virtual_1_joint: 0.5, hand_middle_flex_1_joint: 0.5, hand_middle_virtual_2_joint: 0.5, hand_middle_flex_2_joint: 0.5, hand_middle_virtual_3_joint: 0.5, hand_middle_flex_3_joint: 0.5,
  hand_ring_virtual_1_joint: 0.5, hand_ring_flex_1_joint: 0.5, hand_ring_virtual_2_joint: 0.5, hand_ring_flex_2_joint: 0.5, hand_ring_virtual_3_joint: 0.5, hand_ring_flex_3_joint: 0.5,
  hand_little_virtual_1_joint: 0.5, hand_little_flex_1_joint: 0.5, hand_little_virtual_2_joint: 0.5, hand_little_flex_2_joint: 0.5, hand_little_virtual_3_joint: 0.5, hand_little_flex_3_joint: 0.5,
  hand_thumb_virtual_1_joint: 0.5, hand_thumb_flex_1_joint: 0.5, hand_thumb_virtual_2_joint: 0.5, hand_thumb_flex_2_joint: 0.5}
allowed_collisions: allowed_collisions.yaml
# The gripper (grasp/gripper.h): the hey5 is held in one shape (above), so no finger joint moves
# with a grasp's opening width (finger_joints: []). Its opening range is kept at the 0.1 m bound
# tiago_exp1's grasps had used before this block existed (own choice, not measured on the hand).
# hand_grasping_frame's x is the approach axis; its y, across the palm, is taken as the closing axis.
gripper:
  finger_joints: []
  closed_gap: 0.0
  min_opening: 0.0
  max_opening: 0.1
  approach_axis: x
  closing_axis: y
