#include "baseplan/robot/arm_chain.h"

#include <algorithm>
#include <cassert>

namespace baseplan::robot {
namespace {

Eigen::Isometry3d heldMotion(const robot::Joint& joint, double v) {
  Eigen::Isometry3d M = Eigen::Isometry3d::Identity();
  switch (joint.type) {
    case robot::JointType::kRevolute:
    case robot::JointType::kContinuous:
      M.linear() = Eigen::AngleAxisd(v, joint.axis).toRotationMatrix();
      break;
    case robot::JointType::kPrismatic:
      M.translation() = v * joint.axis;
      break;
    case robot::JointType::kFixed:
      break;
  }
  return M;
}

// Motion of an arm joint at value v.
Eigen::Isometry3d armMotion(const ArmChain::ArmJoint& joint, double v) {
  Eigen::Isometry3d M = Eigen::Isometry3d::Identity();
  if (joint.prismatic)
    M.translation() = v * joint.axis;
  else
    M.linear() = Eigen::AngleAxisd(v, joint.axis).toRotationMatrix();
  return M;
}

}  // namespace

ArmChain::ArmChain(const RobotModel& model) {
  // The root→tip path, root first.
  std::vector<int> path;
  for (int link = model.tipLink(); link != model.rootLink();) {
    const int j = model.links()[link].parent_joint;
    path.push_back(j);
    link = model.joints()[j].parent_link;
  }
  std::reverse(path.begin(), path.end());

  const auto& arm = model.armJoints();
  const Eigen::VectorXd lower = model.armLower(), upper = model.armUpper();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();  // accumulated fixed part
  for (int j : path) {
    const robot::Joint& joint = model.joints()[j];
    X = X * joint.X_ParentJoint;
    const auto it = std::find(arm.begin(), arm.end(), j);
    if (it == arm.end()) {
      X = X * heldMotion(joint, model.heldJointValues()[j]);
      continue;
    }
    const int i = static_cast<int>(it - arm.begin());
    assert(i == static_cast<int>(joints_.size()));  // arm joints are listed root first
    ArmJoint a;
    a.X_PrevJoint = X;
    a.axis = joint.axis.normalized();
    a.prismatic = joint.type == robot::JointType::kPrismatic;
    a.continuous = model.armJointIsContinuous(i);
    a.lower = lower[i];
    a.upper = upper[i];
    joints_.push_back(a);
    X = Eigen::Isometry3d::Identity();
  }
  X_last_tip_ = X;
}

Eigen::Isometry3d ArmChain::tipPose(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  assert(q.size() == dof());
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < dof(); ++i) X = X * joints_[i].X_PrevJoint * armMotion(joints_[i], q[i]);
  return X * X_last_tip_;
}

void ArmChain::tipPoseAndJacobian(const Eigen::Ref<const Eigen::VectorXd>& q,
                                  Eigen::Isometry3d& X_RootTip,
                                  Eigen::Matrix<double, 6, Eigen::Dynamic>& J) const {
  assert(q.size() == dof());
  if (J.cols() != dof()) J.resize(6, dof());
  // Forward pass: store each joint's origin (rows 0-2) and world axis (rows 3-5) in J, then turn
  // the origins into linear-velocity columns once the tip position is known.
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < dof(); ++i) {
    const ArmJoint& a = joints_[i];
    X = X * a.X_PrevJoint;
    J.col(i).head<3>() = X.translation();
    J.col(i).tail<3>() = X.linear() * a.axis;
    X = X * armMotion(a, q[i]);
  }
  X_RootTip = X * X_last_tip_;
  const Eigen::Vector3d p_tip = X_RootTip.translation();
  for (int i = 0; i < dof(); ++i) {
    const Eigen::Vector3d axis = J.col(i).tail<3>();
    if (joints_[i].prismatic) {
      J.col(i) << axis, Eigen::Vector3d::Zero();
    } else {
      const Eigen::Vector3d origin = J.col(i).head<3>();
      J.col(i).head<3>() = axis.cross(p_tip - origin);
    }
  }
}

}  // namespace baseplan::robot
