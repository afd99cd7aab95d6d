#pragma once
// 6D poses as (x, y, z, roll, pitch, yaw) and their conversion to Eigen::Isometry3d.
//
// Convention (the URDF one): R = Rz(yaw) * Ry(pitch) * Rx(roll), i.e. fixed-axis X-Y-Z rotations.
// Angles in rad, positions in m. fromIsometry returns roll, yaw in [-pi, pi] and pitch in [-pi/2,
// pi/2].

#include <Eigen/Geometry>
#include <array>
#include <string>

namespace baseplan {

/// A pose as six numbers: x, y, z [m], roll, pitch, yaw [rad].
struct Pose6 {
  double x = 0, y = 0, z = 0, roll = 0, pitch = 0, yaw = 0;

  std::array<double, 6> asArray() const { return {x, y, z, roll, pitch, yaw}; }
  static Pose6 fromArray(const std::array<double, 6>& a) {
    return {a[0], a[1], a[2], a[3], a[4], a[5]};
  }
};

/// Rotation matrix from roll, pitch, yaw (R = Rz(yaw) Ry(pitch) Rx(roll)).
Eigen::Matrix3d rotationFromRpy(double roll, double pitch, double yaw);

/// roll, pitch, yaw of a rotation matrix; pitch in [-pi/2, pi/2]. Within 1.4e-5 rad of pitch =
/// ±pi/2 roll is set to 0.
Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& R);

Eigen::Isometry3d toIsometry(const Pose6& pose);
Pose6 fromIsometry(const Eigen::Isometry3d& X);

/// A planar pose (x, y, yaw) on the floor as an isometry with z = 0.
Eigen::Isometry3d planarPose(double x, double y, double yaw);

/// Wraps an angle to [-pi, pi).
double wrapAngle(double angle);

/// Angle of the relative rotation between two rotations [rad], in [0, pi].
double rotationDistance(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B);

}  // namespace baseplan
