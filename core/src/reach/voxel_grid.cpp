#include "baseplan/reach/voxel_grid.h"

#include <cmath>

namespace baseplan::reach {
namespace {
constexpr int kBits = 10;
constexpr int kOffset = 1 << (kBits - 1);  // 512
constexpr std::uint64_t kMask = (1u << kBits) - 1;
}  // namespace

std::string VoxelGrid::validate() const {
  if (!(xyz_resolution > 0) || !std::isfinite(xyz_resolution))
    return "xyz_resolution: expected a positive number of metres";
  if (!(rpy_resolution > 0) || !std::isfinite(rpy_resolution))
    return "rpy_resolution: expected a positive number of radians";
  if (M_PI / rpy_resolution >= kOffset - 1)
    return "rpy_resolution: too fine (over 500 bins per half turn)";
  if (!binning_rpy.allFinite()) return "binning_rpy: expected three finite angles";
  return {};
}

Pose6 VoxelGrid::binningPose(const Eigen::Isometry3d& X_RootTip) const {
  Eigen::Isometry3d X_RootBin = X_RootTip;
  X_RootBin.linear() =
      X_RootTip.linear() * rotationFromRpy(binning_rpy[0], binning_rpy[1], binning_rpy[2]);
  return fromIsometry(X_RootBin);
}

VoxelCoords VoxelGrid::coordsOf(const Eigen::Isometry3d& X_RootTip) const {
  const Pose6 p = binningPose(X_RootTip);
  VoxelCoords v;
  v.c = {voxelCoordinate(p.x, xyz_resolution),     voxelCoordinate(p.y, xyz_resolution),
         voxelCoordinate(p.z, xyz_resolution),     angleVoxelCoordinate(p.roll, rpy_resolution),
         voxelCoordinate(p.pitch, rpy_resolution), angleVoxelCoordinate(p.yaw, rpy_resolution)};
  return v;
}

std::array<double, 6> VoxelGrid::lowerCorner(const VoxelCoords& v) const {
  std::array<double, 6> a;
  for (int d = 0; d < 6; ++d) a[d] = v.c[d] * (d < 3 ? xyz_resolution : rpy_resolution);
  return a;
}

std::array<double, 6> VoxelGrid::upperCorner(const VoxelCoords& v) const {
  std::array<double, 6> a;
  for (int d = 0; d < 6; ++d) a[d] = (v.c[d] + 1) * (d < 3 ? xyz_resolution : rpy_resolution);
  return a;
}

bool VoxelGrid::contains(const VoxelCoords& v, const Pose6& tip_pose) const {
  return coordsOf(tip_pose) == v;
}

VoxelKey VoxelGrid::pack(const VoxelCoords& v) {
  VoxelKey key = 0;
  for (int d = 0; d < 6; ++d) {
    if (v.c[d] < -kOffset || v.c[d] >= kOffset) return kNoVoxel;
    key = (key << kBits) | (static_cast<std::uint64_t>(v.c[d] + kOffset) & kMask);
  }
  return key;
}

VoxelCoords VoxelGrid::unpack(VoxelKey key) {
  VoxelCoords v;
  for (int d = 5; d >= 0; --d) {
    v.c[d] = static_cast<int>(key & kMask) - kOffset;
    key >>= kBits;
  }
  return v;
}

}  // namespace baseplan::reach
