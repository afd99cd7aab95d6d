#include "baseplan/robot/kinematics.h"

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
    if (j < 0) {
      data.X_RootLink[link] = Eigen::Isometry3d::Identity();
      continue;
    }
    const Joint& joint = joints[j];
    data.X_RootJoint[j] = data.X_RootLink[joint.parent_link] * joint.X_ParentJoint *
                          jointMotion(joint, jointValue(model, j, q));
    data.X_RootLink[link] = data.X_RootJoint[j];
  }
}

Eigen::Isometry3d tipPose(const RobotModel& model, const Eigen::VectorXd& q) {
  assert(q.size() == model.armDof());
  // Walk the path tip→root, composing from the right.
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int link = model.tipLink(); link != model.rootLink();) {
    const int j = model.links()[link].parent_joint;
    const Joint& joint = model.joints()[j];
    X = joint.X_ParentJoint * jointMotion(joint, jointValue(model, j, q)) * X;
    link = joint.parent_link;
  }
  return X;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> tipJacobian(const RobotModel& model,
                                                     const Eigen::VectorXd& q) {
  RobotData data(model);
  forwardKinematics(model, data, q);
  const Eigen::Vector3d p_tip = data.X_RootLink[model.tipLink()].translation();
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, model.armDof());
  for (int i = 0; i < model.armDof(); ++i) {
    const int j = model.armJoints()[i];
    const Joint& joint = model.joints()[j];
    const Eigen::Isometry3d& X = data.X_RootJoint[j];
    const Eigen::Vector3d axis = X.linear() * joint.axis;
    if (joint.type == JointType::kPrismatic) {
      J.col(i) << axis, Eigen::Vector3d::Zero();
    } else {
      J.col(i) << axis.cross(p_tip - X.translation()), axis;
    }
  }
  return J;
}

}  // namespace baseplan::robot
