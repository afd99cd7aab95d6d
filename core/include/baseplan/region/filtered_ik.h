#pragma once
// An IkSolver decorator that passes on only the candidates whose tip pose (robot::tipPose) lies
// within a position and rotation tolerance of the target: with the IK query's voxel neighbourhood
// (reach::DbIkQuery(db, true)) as the inner solver this is a query "every database configuration
// within (position_tolerance, rotation_tolerance) of the target", centred on the target and
// measured by distance and rotation angle, so a grasp near a voxel boundary is not penalised and
// candidates far from the grasp in the neighbouring voxels are dropped.
//
// Candidates keep their ids (database configuration indices). Thread-safe if the inner solver is.

#include <memory>

#include "baseplan/ik/ik_solver.h"
#include "baseplan/robot/robot_model.h"

namespace baseplan::region {

class FilteredIk final : public ik::IkSolver {
 public:
  /// position_tolerance [m], rotation_tolerance [rad]; both > 0 (InputError otherwise).
  FilteredIk(const ik::IkSolver& inner, std::shared_ptr<const robot::RobotModel> model,
             double position_tolerance, double rotation_tolerance);

  bool forEachCandidate(
      const Eigen::Isometry3d& X_RootTip,
      const std::function<bool(const Eigen::VectorXd& q, std::uint32_t id)>& visit) const override;
  bool mayHaveCandidates(const Eigen::Isometry3d& X_RootTip) const override {
    return inner_.mayHaveCandidates(X_RootTip);
  }
  const char* name() const override { return "query_filtered"; }

 private:
  const ik::IkSolver& inner_;
  std::shared_ptr<const robot::RobotModel> model_;
  double position_tolerance_, rotation_tolerance_;
};

/// An IkSolver whose candidates come from `solver` and whose cheap pre-test comes from `prefilter`:
/// e.g. KDL solves only where the reachability database's voxel neighbourhood holds a configuration
/// (DbIkQuery(db, true).mayHaveCandidates), so that unreachable cells cost no random restarts.
class PrefilteredIk final : public ik::IkSolver {
 public:
  PrefilteredIk(const ik::IkSolver& solver, const ik::IkSolver& prefilter)
      : solver_(solver), prefilter_(prefilter) {}
  bool forEachCandidate(
      const Eigen::Isometry3d& X_RootTip,
      const std::function<bool(const Eigen::VectorXd& q, std::uint32_t id)>& visit) const override {
    return solver_.forEachCandidate(X_RootTip, visit);
  }
  bool mayHaveCandidates(const Eigen::Isometry3d& X_RootTip) const override {
    return prefilter_.mayHaveCandidates(X_RootTip) && solver_.mayHaveCandidates(X_RootTip);
  }
  const char* name() const override { return solver_.name(); }

 private:
  const ik::IkSolver& solver_;
  const ik::IkSolver& prefilter_;
};

}  // namespace baseplan::region
