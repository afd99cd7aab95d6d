#include "baseplan/grasp/gripper.h"

#include <cmath>
#include <set>
#include <sstream>

#include "baseplan/common/format.h"

namespace baseplan::grasp {
namespace {

std::string showVector(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s.precision(15);
  s << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return s.str();
}

constexpr double kAxisTolerance = 1e-9;

}  // namespace

std::string Gripper::validate() const {
  if (!(closed_gap >= 0) || !std::isfinite(closed_gap))
    return "closed_gap: expected a finite gap >= 0 [m], got " + significant(closed_gap, 15);
  if (!(min_opening >= 0) || !std::isfinite(min_opening))
    return "min_opening: expected a finite width >= 0 [m], got " + significant(min_opening, 15);
  if (!(max_opening > 0) || !std::isfinite(max_opening))
    return "max_opening: expected a finite width > 0 [m], got " + significant(max_opening, 15);
  if (min_opening > max_opening)
    return "min_opening: expected at most max_opening (" + significant(max_opening, 15) +
           "), got " + significant(min_opening, 15);
  for (const auto& [name, axis] :
       {std::pair<const char*, const Eigen::Vector3d*>{"approach_axis", &approach_axis},
        {"closing_axis", &closing_axis}})
    if (!axis->allFinite() || std::abs(axis->norm() - 1.0) > kAxisTolerance)
      return std::string(name) + ": expected a unit vector, got " + showVector(*axis);
  if (std::abs(approach_axis.dot(closing_axis)) > kAxisTolerance)
    return "closing_axis: expected an axis orthogonal to approach_axis " +
           showVector(approach_axis) + ", got " + showVector(closing_axis);
  if (finger_joints) {
    std::set<std::string> seen;
    for (size_t i = 0; i < finger_joints->size(); ++i) {
      const std::string& n = (*finger_joints)[i];
      const std::string f = "finger_joints[" + std::to_string(i) + "]";
      if (n.empty()) return f + ": expected a joint name, got ''";
      if (!seen.insert(n).second) return f + ": expected each joint once, got '" + n + "' twice";
    }
  }
  return {};
}

Eigen::Isometry3d Gripper::X_GraspTip() const {
  // Columns: the grasp frame's axes in the tip frame (x = approach, y = closing, z = x × y).
  Eigen::Matrix3d R_TipGrasp;
  R_TipGrasp.col(0) = approach_axis;
  R_TipGrasp.col(1) = closing_axis;
  R_TipGrasp.col(2) = approach_axis.cross(closing_axis);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R_TipGrasp.transpose();
  return X;
}

}  // namespace baseplan::grasp
