#pragma once
// Internal to the region module: one object's grasps as Map-frame tool targets, and which of them
// leave the links rigid with the tip free of collision. Used by the region builder and by the
// diagnosis of an unreachable object (region_diagnosis.cpp), which must test what the builder
// tests.

#include <Eigen/Geometry>
#include <vector>

#include "baseplan/region/region_builder.h"

namespace baseplan::region::detail {

/// Grasps of one object in the Map frame (as tool-frame targets, X_GraspTip applied), and whether
/// the links rigid with the tip are free of collision at each
/// (ConfigurationChecker::isTipCollisionFree). The tip sits at the grasp whatever the base pose
/// (X_MapBase * X_BaseGrasp = X_MapGrasp), so that test is made once per grasp, at a reference
/// base pose (the object's centre, the tray's base yaw), instead of once per cell.
struct ObjectGrasps {
  std::vector<Eigen::Isometry3d> X_Map;
  std::vector<char> tip_free;
};

/// Object `object` of tray `tray` of the problem; `scratch` from problem.checker->makeScratch().
ObjectGrasps mapGrasps(const RegionProblem& p, int tray, int object, CheckerScratch& scratch);

}  // namespace baseplan::region::detail
