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
  return {};
}

VoxelCoords VoxelGrid::coordsOf(const Pose6& p) const {
  VoxelCoords v;
  const double values[6] = {p.x, p.y, p.z, p.roll, p.pitch, p.yaw};
  for (int d = 0; d < 6; ++d)
    v.c[d] = voxelCoordinate(values[d], d < 3 ? xyz_resolution : rpy_resolution);
  return v;
}

VoxelCoords VoxelGrid::coordsOf(const Eigen::Isometry3d& X) const {
  return coordsOf(fromIsometry(X));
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

bool VoxelGrid::contains(const VoxelCoords& v, const Pose6& pose) const {
  return coordsOf(pose) == v;
}

VoxelKey VoxelGrid::pack(const VoxelCoords& v) {
  VoxelKey key = 0;
  for (int d = 0; d < 6; ++d)
    key = (key << kBits) | (static_cast<std::uint64_t>(v.c[d] + kOffset) & kMask);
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
