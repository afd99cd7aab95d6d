#pragma once
// An IkSolver whose candidates come from one solver and whose cheap pre-test
// (mayHaveCandidates) also asks a second one: e.g. KDL solves only where the reachability
// database's voxel neighbourhood holds a configuration (DbIkQuery(db, true).mayHaveCandidates), so
// that unreachable cells cost no random restarts. Shares ownership of both solvers; thread-safe if
// they are.

#include <memory>

#include "baseplan/ik/ik_solver.h"

namespace baseplan::ik {

class PrefilteredIk final : public IkSolver {
 public:
  /// Both non-null (InputError otherwise).
  PrefilteredIk(std::shared_ptr<const IkSolver> solver, std::shared_ptr<const IkSolver> prefilter);

  bool forEachCandidate(
      const Eigen::Isometry3d& X_RootTip,
      const std::function<bool(const Eigen::VectorXd& q, std::uint32_t id)>& visit) const override {
    return solver_->forEachCandidate(X_RootTip, visit);
  }
  bool mayHaveCandidates(const Eigen::Isometry3d& X_RootTip) const override {
    return prefilter_->mayHaveCandidates(X_RootTip) && solver_->mayHaveCandidates(X_RootTip);
  }
  bool candidatesReachTarget() const override { return solver_->candidatesReachTarget(); }
  const char* name() const override { return solver_->name(); }

 private:
  std::shared_ptr<const IkSolver> solver_;
  std::shared_ptr<const IkSolver> prefilter_;
};

}  // namespace baseplan::ik
