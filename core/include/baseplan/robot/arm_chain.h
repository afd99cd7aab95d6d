#pragma once
// The arm chain of a RobotModel flattened into a serial chain of joints with fixed offsets between
// them:
//
//   X_RootTip(q) = X_0 * M_0(q_0) * X_1 * M_1(q_1) * ... * M_{n-1}(q_{n-1}) * X_n
//
// where M_i is the motion of arm joint i (rotation about / translation along its axis, in the joint
// frame) and X_i the fixed transform from the frame after joint i-1 (the root for i = 0) to the
// frame of joint i before its motion (the tip link for i = n). Fixed joints and held joints (the
// torso at its fixed height) on the root→tip path are folded into these offsets. This is the form
// KDL's Chain and the Ceres refinement use; it needs no allocation per evaluation beyond the
// output.
//
// Frames: the model's root frame (base_link). Units m, rad. Immutable after construction;
// thread-safe.

#include <Eigen/Geometry>
#include <vector>

#include "baseplan/robot/robot_model.h"

namespace baseplan::robot {

class ArmChain {
 public:
  struct ArmJoint {
    Eigen::Isometry3d X_PrevJoint = Eigen::Isometry3d::Identity();  ///< X_i above
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit axis in the joint frame
    bool prismatic = false;           ///< translation along axis instead of rotation
    bool continuous = false;          ///< revolute without limits
    double lower = 0.0, upper = 0.0;  ///< limits [rad or m] ([-pi, pi] if continuous)
  };

  explicit ArmChain(const RobotModel& model);

  int dof() const { return static_cast<int>(joints_.size()); }
  const std::vector<ArmJoint>& joints() const { return joints_; }
  /// X_n above: from the frame after the last arm joint to the tip link.
  const Eigen::Isometry3d& X_LastTip() const { return X_last_tip_; }

  /// Pose of the tip link in the root frame for arm values q (size dof()). Equals robot::tipPose.
  Eigen::Isometry3d tipPose(const Eigen::Ref<const Eigen::VectorXd>& q) const;

  /// Tip pose and the geometric Jacobian of the tip in the root frame (6 x dof: rows 0-2 linear
  /// velocity of the tip origin, rows 3-5 angular velocity; same convention as robot::tipJacobian).
  /// J is resized when needed.
  void tipPoseAndJacobian(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Isometry3d& X_RootTip,
                          Eigen::Matrix<double, 6, Eigen::Dynamic>& J) const;

 private:
  std::vector<ArmJoint> joints_;
  Eigen::Isometry3d X_last_tip_ = Eigen::Isometry3d::Identity();
};

}  // namespace baseplan::robot
