#pragma once
// The gripper as configuration: which joints are its fingers, how a grasp's opening width sets
// them, the widths it can hold, and how its tool frame is oriented relative to baseplan's grasp
// frame convention (grasp_set.h: x = approach, y = closing axis).
//
// Frames: Tip = the robot's tool frame (robot.tip_link); Grasp = the convention frame of every
// grasp::Grasp (x out of the palm towards the object, y the axis the fingers close along,
// z = x × y). A tool frame whose approach is its z (e.g. a MoveIt tool0/TCP frame) states
// approach_axis z; the region computation then asks the IK for X_ObjectGrasp * X_GraspTip, which is
// the same physical hand pose. Units m.
//
// In YAML (robot.yaml or a scenario's robot: section, key `gripper:`; scene/robot_description.h):
//   gripper:
//     finger_joints: [l_gripper_finger_joint, r_gripper_finger_joint]  # [] = a fixed-shape hand
//     closed_gap: 0.03085     # gap between the finger pads with every finger joint at 0 [m]
//     min_opening: 0.0        # narrowest object the fingers can hold [m]
//     max_opening: 0.1        # widest gap the fingers open to [m]
//     approach_axis: x        # of the tool frame: x, y, z, -x, -y, -z or [ax, ay, az]
//     closing_axis: y
// Each finger joint (prismatic, below the arm's last joint, not an arm or held joint) moves by an
// equal share of the opening beyond closed_gap: value = clamp((w - closed_gap) / n, lower, upper)
// for n finger joints (Fetch: two fingers, each half).
//
// The in-class defaults are Fetch's gripper (data/robots/fetch/robot.yaml states them too), with
// finger_joints unset: then the fingers are the prismatic joints whose parent is the tip link.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace baseplan::grasp {

struct Gripper {
  /// The joints a grasp's opening width moves, by name. nullopt: every prismatic joint whose parent
  /// link is the tip link. Empty: none (a hand of one fixed shape, e.g. TIAGo's hey5 held in a
  /// pre-grasp pose through robot.joint_values).
  std::optional<std::vector<std::string>> finger_joints;
  /// Gap between the finger pads with every finger joint at 0 [m] (Fetch: 2 x 0.015425).
  double closed_gap = 0.03085;
  /// Opening range [m]: a grasp needs the object's width >= min_opening and its opening width
  /// (object width plus the clearances) <= max_opening (grasp/cuboid_grasps.h).
  double min_opening = 0.0;
  double max_opening = 0.1;  ///< Fetch's largest finger gap
  /// The tool frame's approach and closing axes, unit vectors in the tip link's frame, orthogonal.
  Eigen::Vector3d approach_axis = Eigen::Vector3d::UnitX();
  Eigen::Vector3d closing_axis = Eigen::Vector3d::UnitY();

  /// Empty when valid: finite non-negative closed_gap and min_opening, max_opening > 0 and
  /// >= min_opening, unit orthogonal axes (to 1e-9), finger names non-empty and distinct.
  /// Otherwise "<field>: expected ..., got ..." (field relative to the gripper block).
  std::string validate() const;

  /// The tool frame in the grasp frame: X_ObjectTip = X_ObjectGrasp * X_GraspTip. A pure rotation;
  /// identity for approach x, closing y.
  Eigen::Isometry3d X_GraspTip() const;
};

}  // namespace baseplan::grasp
