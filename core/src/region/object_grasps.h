#pragma once
// Internal to the region module: one object's grasps as Map-frame tool targets, and which of them
// leave the links rigid with the tip free of collision. Used by the region builder and by the
// diagnosis of an unreachable object (region_diagnosis.cpp), which must test what the builder
// tests.

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "baseplan/region/region_builder.h"

namespace baseplan::region::detail {

/// Grasps of one object in the Map frame (as tool-frame targets, X_GraspTip applied), and whether
/// the links rigid with the tip are free of collision at each
/// (ConfigurationChecker::isTipCollisionFree). The tip sits at the grasp whatever the base pose
/// (X_MapBase * X_BaseGrasp = X_MapGrasp), so that test is made once per grasp, at a reference
/// base pose (the object's centre, the tray's base yaw), instead of once per cell — when the
/// problem's solver puts every candidate's tip on the target (ik::IkSolver::candidatesReachTarget:
/// tip_apart). Otherwise no such test is made, every grasp counts as tip-free, and each candidate
/// is checked whole (GraspContext::tip_checked stays false).
struct ObjectGrasps {
  std::vector<Eigen::Isometry3d> X_Map;
  bool tip_apart = false;  ///< the tip links were tested per grasp (callers set tip_checked)
  std::vector<char> tip_free;
  /// Per grasp whose tip links collide: what they touch (ConfigurationChecker::lastCollision).
  std::vector<std::optional<validity::CollisionContact>> tip_contact;
};

/// Object `object` of tray `tray` of the problem; `scratch` from problem.checker->makeScratch().
ObjectGrasps mapGrasps(const RegionProblem& p, int tray, int object, CheckerScratch& scratch);

}  // namespace baseplan::region::detail
