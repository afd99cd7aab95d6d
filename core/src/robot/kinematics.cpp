#include "baseplan/robot/kinematics.h"

#include "baseplan/robot/arm_chain.h"

#include <cassert>

namespace baseplan::robot {
namespace {

// The motion of a joint at value v: rotation about, or translation along, its axis.
Eigen::Isometry3d jointMotion(const Joint& joint, double v) {
  Eigen::Isometry3d M = Eigen::Isometry3d::Identity();
  switch (joint.type) {
    case JointType::kRevolute:
    case JointType::kContinuous:
      M.linear() = Eigen::AngleAxisd(v, joint.axis).toRotationMatrix();
      break;
    case JointType::kPrismatic:
      M.translation() = v * joint.axis;
      break;
    case JointType::kFixed:
      break;
  }
  return M;
}

// Value of joint j: the arm value when j is an arm joint, otherwise its held value.
double jointValue(const RobotModel& model, int j, const Eigen::VectorXd& q) {
  const auto& arm = model.armJoints();
  for (size_t i = 0; i < arm.size(); ++i)
    if (arm[i] == j) return q[static_cast<Eigen::Index>(i)];
  return model.heldJointValues()[j];
}

}  // namespace

RobotData::RobotData(const RobotModel& model)
    : X_RootLink(model.links().size(), Eigen::Isometry3d::Identity()),
      X_RootJoint(model.joints().size(), Eigen::Isometry3d::Identity()) {}

void forwardKinematics(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q) {
  assert(q.size() == model.armDof());
  const auto& links = model.links();
  const auto& joints = model.joints();
  for (int link : model.linkOrder()) {
    const int j = links[link].parent_joint;
    if (j < 0) {  // the URDF's root
      data.X_RootLink[link] = model.X_RootUrdfRoot();
      continue;
    }
    const Joint& joint = joints[j];
    data.X_RootJoint[j] = data.X_RootLink[joint.parent_link] * joint.X_ParentJoint *
                          jointMotion(joint, jointValue(model, j, q));
    data.X_RootLink[link] = data.X_RootJoint[j];
  }
}

void forwardKinematicsArm(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q) {
  assert(q.size() == model.armDof());
  const auto& links = model.links();
  const auto& joints = model.joints();
  for (int link : model.linkOrder()) {
    if (model.armJointAbove(link) < 0) continue;  // does not move with the arm
    const int j = links[link].parent_joint;
    const Joint& joint = joints[j];
    data.X_RootJoint[j] = data.X_RootLink[joint.parent_link] * joint.X_ParentJoint *
                          jointMotion(joint, jointValue(model, j, q));
    data.X_RootLink[link] = data.X_RootJoint[j];
  }
}

Eigen::Isometry3d tipPose(const RobotModel& model, const Eigen::VectorXd& q) {
  assert(q.size() == model.armDof());
  return model.armChain().tipPose(q);
}

Eigen::Matrix<double, 6, Eigen::Dynamic> tipJacobian(const RobotModel& model,
                                                     const Eigen::VectorXd& q) {
  assert(q.size() == model.armDof());
  Eigen::Isometry3d X_RootTip;
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, model.armDof());
  model.armChain().tipPoseAndJacobian(q, X_RootTip, J);
  return J;
}

}  // namespace baseplan::robot
