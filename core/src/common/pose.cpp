#include "baseplan/common/pose.h"

#include <cmath>

namespace baseplan {

Eigen::Matrix3d rotationFromRpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& R) {
  // R(2,0) = -sin(pitch). Clamp against rounding just outside [-1, 1].
  const double s = std::max(-1.0, std::min(1.0, -R(2, 0)));
  const double pitch = std::asin(s);
  double roll, yaw;
  // Within 1.4e-5 rad of pitch = ±pi/2 (|sin| > 1 - 1e-10) roll and yaw are so ill-conditioned that
  // rounding noise of 1e-16 in R would move them by whole radians; there the pose is treated as
  // locked (roll = 0), which reproduces R within 1.4e-5 rad and is stable under rounding.
  if (std::abs(s) < 1.0 - 1e-10) {
    roll = std::atan2(R(2, 1), R(2, 2));
    yaw = std::atan2(R(1, 0), R(0, 0));
  } else {
    // Gimbal lock: only roll - yaw (pitch = +pi/2) or roll + yaw (pitch = -pi/2) is defined.
    roll = 0.0;
    yaw = std::atan2(-R(0, 1), R(1, 1));
  }
  return {roll, pitch, yaw};
}

Eigen::Isometry3d toIsometry(const Pose6& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = rotationFromRpy(p.roll, p.pitch, p.yaw);
  X.translation() = Eigen::Vector3d(p.x, p.y, p.z);
  return X;
}

Pose6 fromIsometry(const Eigen::Isometry3d& X) {
  const Eigen::Vector3d rpy = rpyFromRotation(X.linear());
  const Eigen::Vector3d t = X.translation();
  return {t.x(), t.y(), t.z(), rpy[0], rpy[1], rpy[2]};
}

Eigen::Isometry3d planarPose(double x, double y, double yaw) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(x, y, 0.0);
  return X;
}

double wrapAngle(double angle) {
  double a = std::fmod(angle + M_PI, 2.0 * M_PI);
  if (a < 0) a += 2.0 * M_PI;
  return a - M_PI;
}

double rotationDistance(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  return Eigen::AngleAxisd(A.transpose() * B).angle();
}

}  // namespace baseplan
