#pragma once
// Forward kinematics and the tip Jacobian of a RobotModel (Pinocchio-style: algorithm(model, data,
// q)).
//
// q: the arm joint values in the order of RobotModel::armJoints() [rad or m], size armDof().
// All poses are in the model's root frame (default base_link).

#include <Eigen/Geometry>
#include <vector>

#include "baseplan/robot/robot_model.h"

namespace baseplan::robot {

/// Per-thread scratch and results of forwardKinematics. Construct one per thread from the model.
struct RobotData {
  explicit RobotData(const RobotModel& model);
  /// Pose of every link in the root frame, indexed like RobotModel::links().
  std::vector<Eigen::Isometry3d> X_RootLink;
  /// Pose of every joint frame (after the joint's motion) in the root frame, indexed like joints().
  std::vector<Eigen::Isometry3d> X_RootJoint;
};

/// Computes the pose of every link for arm values q (links off the root→tip path use held values).
void forwardKinematics(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q);

/// forwardKinematics for the links that move with the arm only (RobotModel::armJointAbove >=
/// 0). The other links do not depend on q, so their poses in `data` are kept: `data` must hold a
/// forwardKinematics result of the same model (at any q). For repeated checks of one robot.
void forwardKinematicsArm(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q);

/// Pose of the tip link (default gripper_link) in the root frame for arm values q. Cheaper than
/// full FK: only the root→tip path is evaluated, on model.armChain() (the same chain the IK and
/// the reachability database use).
Eigen::Isometry3d tipPose(const RobotModel& model, const Eigen::VectorXd& q);

/// Geometric Jacobian of the tip, 6 x armDof, in the root frame: rows 0-2 the linear velocity of
/// the tip origin, rows 3-5 the angular velocity, per unit joint velocity.
Eigen::Matrix<double, 6, Eigen::Dynamic> tipJacobian(const RobotModel& model,
                                                     const Eigen::VectorXd& q);

}  // namespace baseplan::robot
