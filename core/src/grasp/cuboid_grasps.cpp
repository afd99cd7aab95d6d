#include "baseplan/grasp/cuboid_grasps.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "baseplan/common/error.h"

namespace baseplan::grasp {
namespace {

struct Candidate {
  Grasp grasp;
  int kind = 0;  // 0 top-down, 1 side
};

Eigen::Isometry3d frame(const Eigen::Vector3d& x, const Eigen::Vector3d& y,
                        const Eigen::Vector3d& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = x;
  X.linear().col(1) = y;
  X.linear().col(2) = x.cross(y);
  X.translation() = p;
  return X;
}

}  // namespace

std::string CuboidGraspOptions::validate() const {
  if (!(max_opening > 0) || !std::isfinite(max_opening)) return "max_opening: expected > 0";
  if (!(min_opening >= 0) || !std::isfinite(min_opening)) return "min_opening: expected >= 0";
  if (min_opening > max_opening) return "min_opening: expected at most max_opening";
  if (!(clearance >= 0) || !std::isfinite(clearance)) return "clearance: expected >= 0";
  if (!(depth > 0) || !std::isfinite(depth)) return "depth: expected > 0";
  if (yaw_count != 1 && yaw_count != 2) return "yaw_count: expected 1 or 2";
  if (max_grasps < 0) return "max_grasps: expected >= 0";
  if (!top_down && !side) return "top_down, side: expected at least one enabled";
  return {};
}

GraspSet cuboidGrasps(const std::string& object_id, const Eigen::Vector3d& size,
                      const CuboidGraspOptions& options) {
  if (const std::string e = options.validate(); !e.empty())
    throw InputError("cuboidGrasps: options." + e);
  if (!(size.minCoeff() > 0) || !size.allFinite()) {
    std::ostringstream got;
    got << "[" << size.x() << ", " << size.y() << ", " << size.z() << "]";
    throw InputError::field("cuboidGrasps", object_id + ".size", "three positive numbers",
                            got.str());
  }
  const Eigen::Vector3d ex = Eigen::Vector3d::UnitX(), ey = Eigen::Vector3d::UnitY(),
                        ez = Eigen::Vector3d::UnitZ();
  std::vector<Candidate> candidates;
  auto fits = [&](double width) {
    return width >= options.min_opening && width + 2 * options.clearance <= options.max_opening;
  };
  if (options.top_down) {
    const double d = std::min(options.depth, 0.5 * size.z());
    const Eigen::Vector3d p(0, 0, 0.5 * size.z() - d);
    for (int axis = 0; axis < 2; ++axis) {
      const double width = size[axis];
      if (!fits(width)) continue;
      const Eigen::Vector3d close = axis == 0 ? ex : ey;
      for (int k = 0; k < options.yaw_count; ++k) {
        Candidate c;
        c.grasp.X_ObjectGrasp = frame(-ez, k == 0 ? close : Eigen::Vector3d(-close), p);
        c.grasp.opening_width = width + 2 * options.clearance;
        candidates.push_back(c);
      }
    }
  }
  if (options.side) {
    // Approach along +-x closing across y, and along +-y closing across x.
    for (int axis = 0; axis < 2; ++axis) {
      const int other = 1 - axis;
      if (!fits(size[other])) continue;
      const Eigen::Vector3d approach = axis == 0 ? ex : ey;
      const Eigen::Vector3d close = axis == 0 ? ey : ex;
      const double d = std::min(options.depth, 0.5 * size[axis]);
      for (double sign : {1.0, -1.0}) {
        Candidate c;
        c.kind = 1;
        // Fingertips `d` past the face the gripper comes from (at -sign * size/2).
        const Eigen::Vector3d p = sign * (-0.5 * size[axis] + d) * approach;
        c.grasp.X_ObjectGrasp = frame(sign * approach, close, p);
        c.grasp.opening_width = size[other] + 2 * options.clearance;
        candidates.push_back(c);
      }
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) {
                     if (a.kind != b.kind) return a.kind < b.kind;
                     return a.grasp.opening_width < b.grasp.opening_width;
                   });
  GraspSet set;
  set.object_id = object_id;
  for (const Candidate& c : candidates) {
    if (options.max_grasps > 0 && static_cast<int>(set.grasps.size()) >= options.max_grasps) break;
    set.grasps.push_back(c.grasp);
  }
  return set;
}

}  // namespace baseplan::grasp
