#pragma once
// The paper's IK query as an ik::IkSolver: the candidates for a tip pose are the configurations
// stored in the pose's database voxel (optionally its ±1 neighbourhood), in database order.

#include <memory>

#include "baseplan/ik/ik_solver.h"
#include "baseplan/reach/reachability_db.h"

namespace baseplan::reach {

class DbIkQuery : public ik::IkSolver {
 public:
  explicit DbIkQuery(std::shared_ptr<const ReachabilityDb> db, bool neighbourhood = false)
      : db_(std::move(db)), neighbourhood_(neighbourhood) {}

  /// Visits the configurations of the voxel of X_RootTip (root frame); id = the ConfigIndex.
  bool forEachCandidate(
      const Eigen::Isometry3d& X_RootTip,
      const std::function<bool(const Eigen::VectorXd& q, std::uint32_t id)>& visit) const override;
  /// True when the voxel (or, with neighbourhood, any of its neighbours) holds a configuration.
  bool mayHaveCandidates(const Eigen::Isometry3d& X_RootTip) const override;
  const char* name() const override { return "query"; }

  const ReachabilityDb& db() const { return *db_; }

 private:
  std::shared_ptr<const ReachabilityDb> db_;
  bool neighbourhood_;
};

}  // namespace baseplan::reach
