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

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include "baseplan/common/pose.h"

namespace baseplan::reach {

/// The voxel number of one coordinate: floor(value / resolution), with a 1e-9 tolerance so that
/// values on a voxel boundary up to rounding (0.6 / 0.1 = 5.999…) fall in the upper voxel. The
/// database build and every query use this one function, so they always agree.
inline int voxelCoordinate(double value, double resolution) {
  return static_cast<int>(std::floor(value / resolution + 1e-9));
}

/// Packed voxel coordinates: six signed 10-bit fields (offset by 512), x most significant. Sorting
/// keys sorts voxels lexicographically by (x, y, z, roll, pitch, yaw).
using VoxelKey = std::uint64_t;

struct VoxelCoords {
  std::array<int, 6> c{};  ///< x, y, z, roll, pitch, yaw voxel numbers
  bool operator==(const VoxelCoords& o) const { return c == o.c; }
};

struct VoxelGrid {
  double xyz_resolution = 0.1;   ///< [m]
  double rpy_resolution = 0.26;  ///< [rad]

  /// Empty when valid (both positive; coordinates must fit the 10-bit fields: |x| / dx < 500 …).
  std::string validate() const;

  VoxelCoords coordsOf(const Pose6& pose) const;
  VoxelCoords coordsOf(const Eigen::Isometry3d& X_RootTip) const;
  VoxelKey keyOf(const Eigen::Isometry3d& X_RootTip) const { return pack(coordsOf(X_RootTip)); }
  VoxelKey keyOf(const Pose6& pose) const { return pack(coordsOf(pose)); }

  /// Lower and upper corners of a voxel in (x, y, z, roll, pitch, yaw).
  std::array<double, 6> lowerCorner(const VoxelCoords& v) const;
  std::array<double, 6> upperCorner(const VoxelCoords& v) const;
  /// Whether a pose's 6 numbers lie in the voxel (lower <= value < upper).
  bool contains(const VoxelCoords& v, const Pose6& pose) const;

  static VoxelKey pack(const VoxelCoords& v);
  static VoxelCoords unpack(VoxelKey key);
};

}  // namespace baseplan::reach
