#include "baseplan/scene/random_bin_targets.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "baseplan/common/error.h"

namespace baseplan::scene {

std::string RandomBinTargetOptions::validate() const {
  if (!(group_size > 0) || !std::isfinite(group_size))
    return "group_size: expected a positive number of metres";
  if (max_grasps_per_group < 0) return "max_grasps_per_group: expected 0 (all) or a positive count";
  return {};
}

namespace {
std::pair<int, int> groupCell(const Eigen::Vector3d& p, double group_size) {
  return {static_cast<int>(std::floor(p.x() / group_size)),
          static_cast<int>(std::floor(p.y() / group_size))};
}
std::string groupId(const std::pair<int, int>& cell, const std::string& prefix) {
  return prefix + "g" + std::to_string(cell.first) + "_" + std::to_string(cell.second);
}
}  // namespace

std::string randomBinGroupId(const Eigen::Vector3d& p_Tray, const std::string& id_prefix,
                             const RandomBinTargetOptions& options) {
  if (const std::string why = options.validate(); !why.empty())
    throw InputError("randomBinGroupId: options: " + why);
  return groupId(groupCell(p_Tray, options.group_size), id_prefix);
}

RandomBinTargets randomBinTargets(const grasp::GraspSet& grasps_in_tray,
                                  const std::string& id_prefix,
                                  const RandomBinTargetOptions& options) {
  if (const std::string why = options.validate(); !why.empty())
    throw InputError("randomBinTargets: options: " + why);
  // Cells keyed by (ix, iy); std::map keeps a deterministic order.
  std::map<std::pair<int, int>, std::vector<grasp::Grasp>> cells;
  for (const grasp::Grasp& g : grasps_in_tray.grasps) {
    const Eigen::Vector3d p = g.X_ObjectGrasp.translation();
    cells[groupCell(p, options.group_size)].push_back(g);
  }
  RandomBinTargets out;
  for (auto& [cell, grasps] : cells) {
    std::stable_sort(
        grasps.begin(), grasps.end(),
        [](const grasp::Grasp& a, const grasp::Grasp& b) { return a.score > b.score; });
    if (options.max_grasps_per_group > 0 &&
        static_cast<int>(grasps.size()) > options.max_grasps_per_group)
      grasps.resize(options.max_grasps_per_group);
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const grasp::Grasp& g : grasps) mean += g.X_ObjectGrasp.translation();
    mean /= static_cast<double>(grasps.size());

    TrayObject object;
    object.id = groupId(cell, id_prefix);
    object.X_TrayObject = Eigen::Isometry3d(Eigen::Translation3d(mean));
    object.size = Eigen::Vector3d(options.group_size, options.group_size, 0.01);
    object.solid = false;
    grasp::GraspSet set;
    set.object_id = object.id;
    for (grasp::Grasp g : grasps) {
      g.X_ObjectGrasp = object.X_TrayObject.inverse() * g.X_ObjectGrasp;
      set.grasps.push_back(g);
    }
    out.objects.push_back(object);
    out.grasps.push_back(std::move(set));
  }
  return out;
}

}  // namespace baseplan::scene
