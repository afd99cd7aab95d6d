#pragma once
// The paper's IK query as an ik::IkSolver: the candidates for a tip pose are the configurations
// stored in the pose's database voxel (optionally its ±1 neighbourhood), in database order.

#include <memory>
#include <vector>

#include "baseplan/ik/ik_solver.h"
#include "baseplan/reach/reachability_db.h"

namespace baseplan::reach {

class DbIkQuery : public ik::IkSolver {
 public:
  /// Which voxels are queried: the pose's voxel; its 12 face neighbours only (not the voxel
  /// itself: a fallback for when the voxel is empty); or the voxel and all its 3^6 - 1 neighbours.
  /// kNearNeighbours: the 26 position neighbours and 6 orientation face neighbours
  /// (ReachabilityDb::queryNearNeighbours), a wider fallback.
  enum class Voxels { kVoxel, kFaceNeighbours, kNearNeighbours, kNeighbourhood };

  explicit DbIkQuery(std::shared_ptr<const ReachabilityDb> db, bool neighbourhood = false)
      : DbIkQuery(std::move(db), neighbourhood ? Voxels::kNeighbourhood : Voxels::kVoxel) {}
  DbIkQuery(std::shared_ptr<const ReachabilityDb> db, Voxels voxels)
      : db_(std::move(db)), voxels_(voxels) {}

  /// Visits the configurations of the queried voxels of X_RootTip (root frame); id = ConfigIndex.
  bool forEachCandidate(
      const Eigen::Isometry3d& X_RootTip,
      const std::function<bool(const Eigen::VectorXd& q, std::uint32_t id)>& visit) const override;
  /// True when one of the queried voxels holds a configuration.
  bool mayHaveCandidates(const Eigen::Isometry3d& X_RootTip) const override;
  const char* name() const override { return "query"; }

  const ReachabilityDb& db() const { return *db_; }

 private:
  std::vector<ConfigIndex> candidates(const Eigen::Isometry3d& X_RootTip) const;

  std::shared_ptr<const ReachabilityDb> db_;
  Voxels voxels_;
};

}  // namespace baseplan::reach
