#pragma once
// Grasp targets for a randomly filled bin (the paper, section VII-B).
//
// The parts of a random bin have no known shapes, only grasps found on depth images (Domae's fast
// graspability evaluation), united over several captures: G = G_1 ∪ … ∪ G_n in the tray frame. The
// base region of the bin must let the robot pick wherever parts come to lie, so the grasps are
// grouped by where they are: the tray's floor is divided into square cells of `group_size`, and
// each non-empty cell becomes one target (a non-solid TrayObject) that is graspable when ANY
// of its grasps is. The bin's region is then, as for regular trays, the AND over its targets.

#include <string>
#include <vector>

#include "baseplan/grasp/grasp_set.h"
#include "baseplan/scene/scene.h"

namespace baseplan::scene {

struct RandomBinTargetOptions {
  double group_size = 0.06;      ///< side of the square grouping cells in the tray frame [m]
  int max_grasps_per_group = 8;  ///< best-scoring grasps kept per group (0: all)
  std::string validate() const;
};

struct RandomBinTargets {
  /// One non-solid object per group, X_TrayObject at the group's mean grasp position (axes of the
  /// tray), size = (group_size, group_size, 0.01); ids "<prefix>g<ix>_<iy>".
  std::vector<TrayObject> objects;
  /// The groups' grasps, parallel to `objects`, with X_ObjectGrasp = X_TrayObject^-1 X_TrayGrasp,
  /// best score first.
  std::vector<grasp::GraspSet> grasps;
};

/// The id of the group a grasp at p_Tray (tray frame [m]) falls in: "<prefix>g<ix>_<iy>" with
/// ix = floor(x / group_size), iy = floor(y / group_size) (the ids randomBinTargets gives).
std::string randomBinGroupId(const Eigen::Vector3d& p_Tray, const std::string& id_prefix,
                             const RandomBinTargetOptions& options = {});

/// Groups grasps given in the tray frame (GraspSet::grasps[i].X_ObjectGrasp = X_TrayGrasp, as
/// perception::uniteGraspSets returns them). Throws InputError on invalid options.
RandomBinTargets randomBinTargets(const grasp::GraspSet& grasps_in_tray,
                                  const std::string& id_prefix,
                                  const RandomBinTargetOptions& options = {});

}  // namespace baseplan::scene
