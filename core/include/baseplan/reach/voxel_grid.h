#pragma once
// 6D voxels over tip poses (x, y, z, roll, pitch, yaw), the bins of the reachability database.
//
// A pose (in the database frame, the robot's root link "base_link") falls in the voxel
//   (floor(x / dx), floor(y / dx), floor(z / dx), floor(roll / da), floor(pitch / da), floor(yaw /
//   da))
// (see voxelCoordinate for the rounding tolerance)
// with dx = xyz_resolution [m], da = rpy_resolution [rad], and (roll, pitch, yaw) from
// baseplan::rpyFromRotation (URDF convention, roll/yaw in (-pi, pi], pitch in [-pi/2, pi/2]).
// The paper: dx = 0.1 m, da = 0.26 rad.
//
// Why a binning frame: roll-pitch-yaw is singular at pitch = ±pi/2, where the voxels degenerate
// (the last pitch bin is a 0.01 rad sliver and roll/yaw are ill-defined), and Fetch's gripper_link
// has pitch = pi/2 exactly for the most common grasp, top-down (gripper x pointing down). Binning
// the tip rotated by pitch -pi/4 puts top-down grasps at pitch pi/4 and horizontal forward grasps
// at -pi/4, both far from the singularity (it moves to the gripper pointing 45 deg upwards).
// binning_rpy = 0 bins the tip frame itself.

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include "baseplan/common/pose.h"

namespace baseplan::reach {

/// The voxel number of a coordinate no voxel key can hold (outside the 10-bit fields, or NaN): its
/// key is kNoVoxel, which no database holds, and it stays outside after a ±1 step.
inline constexpr int kOutsideVoxel = -(1 << 20);

/// The voxel number of one coordinate: floor(value / resolution), with a 1e-9 tolerance so that
/// values on a voxel boundary up to rounding (0.6 / 0.1 = 5.999…) fall in the upper voxel;
/// kOutsideVoxel beyond the keys' range [-512, 511] and for NaN. The database build and every query
/// use this one function, so they always agree.
inline int voxelCoordinate(double value, double resolution) {
  const double c = std::floor(value / resolution + 1e-9);
  return c >= -512 && c <= 511 ? static_cast<int>(c) : kOutsideVoxel;
}

/// The voxel number of a periodic angle (roll, yaw): voxelCoordinate after mapping angles within
/// 1e-9 of -pi to +pi, so that -pi and +pi (the same angle, which rounding turns into either) share
/// a voxel.
inline int angleVoxelCoordinate(double angle, double resolution) {
  if (angle < -M_PI + 1e-9) angle += 2.0 * M_PI;
  return voxelCoordinate(angle, resolution);
}

/// Packed voxel coordinates: six signed 10-bit fields (offset by 512), x most significant, the top
/// four bits zero. Sorting keys sorts voxels lexicographically by (x, y, z, roll, pitch, yaw).
using VoxelKey = std::uint64_t;

/// The key of coordinates outside the fields' range (never a voxel of a database).
inline constexpr VoxelKey kNoVoxel = ~VoxelKey{0};

struct VoxelCoords {
  std::array<int, 6> c{};  ///< x, y, z, roll, pitch, yaw voxel numbers
  bool operator==(const VoxelCoords& o) const { return c == o.c; }
};

struct VoxelGrid {
  double xyz_resolution = 0.1;   ///< [m]
  double rpy_resolution = 0.26;  ///< [rad]
  /// Rotation of the binning frame in the tip frame (roll, pitch, yaw) [rad]; see above.
  Eigen::Vector3d binning_rpy{0.0, -M_PI / 4, 0.0};

  /// Empty when valid (both positive; coordinates must fit the 10-bit fields: |x| / dx < 500 …).
  std::string validate() const;

  /// Voxel of a tip pose (given as an isometry, or as six numbers of the tip frame).
  VoxelCoords coordsOf(const Eigen::Isometry3d& X_RootTip) const;
  VoxelCoords coordsOf(const Pose6& tip_pose) const { return coordsOf(toIsometry(tip_pose)); }
  VoxelKey keyOf(const Eigen::Isometry3d& X_RootTip) const { return pack(coordsOf(X_RootTip)); }
  VoxelKey keyOf(const Pose6& pose) const { return pack(coordsOf(pose)); }

  /// The pose of the binning frame for a tip pose, as six numbers.
  Pose6 binningPose(const Eigen::Isometry3d& X_RootTip) const;

  /// Lower and upper corners of a voxel in the binning frame's (x, y, z, roll, pitch, yaw).
  std::array<double, 6> lowerCorner(const VoxelCoords& v) const;
  std::array<double, 6> upperCorner(const VoxelCoords& v) const;
  /// Whether a tip pose (given as six numbers of the tip frame) lies in the voxel.
  bool contains(const VoxelCoords& v, const Pose6& tip_pose) const;

  /// kNoVoxel when a coordinate lies outside [-512, 511].
  static VoxelKey pack(const VoxelCoords& v);
  static VoxelCoords unpack(VoxelKey key);
};

}  // namespace baseplan::reach
