#pragma once
// Grasps: gripper poses relative to an object, the plain data between grasp planning and regions.
//
// Gripper frame "Grasp" = Fetch's gripper_link: x points out of the palm towards the fingertips
// (the approach direction), y is the axis along which the two fingers close, z = x × y.
// The gripper_link origin lies between the fingertips (see data/robots/fetch/fetch.urdf).

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace baseplan::grasp {

struct Grasp {
  /// Pose of the gripper frame in the object frame [m, rad].
  Eigen::Isometry3d X_ObjectGrasp = Eigen::Isometry3d::Identity();
  /// Distance between the finger pads needed before closing [m].
  double opening_width = 0.0;
  /// Quality score, higher is better (1 for model-based grasps; the graspability score for
  /// Domae's method). Only used to order grasps.
  double score = 1.0;
};

/// All grasps of one object.
struct GraspSet {
  std::string object_id;
  std::vector<Grasp> grasps;
};

}  // namespace baseplan::grasp
