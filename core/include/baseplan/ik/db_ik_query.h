#pragma once
// The paper's IK query as an IkSolver: the candidates for a tip pose are the configurations stored
// in the pose's reachability-database voxel (optionally its neighbours), in database order. The
// query shares ownership of the database. Approximate: a candidate reaches a pose up to one voxel
// away from the target (refined_ik.h makes them exact).

#include <memory>
#include <vector>

#include "baseplan/ik/ik_solver.h"
#include "baseplan/reach/reachability_db.h"

namespace baseplan::ik {

class DbIkQuery final : public IkSolver {
 public:
  /// Which voxels are queried: the pose's voxel; its 12 face neighbours only (not the voxel
  /// itself: a fallback for when the voxel is empty); or the voxel and all its 3^6 - 1 neighbours.
  /// kNearNeighbours: the 26 position neighbours and 6 orientation face neighbours
  /// (ReachabilityDb::queryNearNeighbours), a wider fallback.
  enum class Voxels { kVoxel, kFaceNeighbours, kNearNeighbours, kNeighbourhood };

  explicit DbIkQuery(std::shared_ptr<const reach::ReachabilityDb> db, bool neighbourhood = false)
      : DbIkQuery(std::move(db), neighbourhood ? Voxels::kNeighbourhood : Voxels::kVoxel) {}
  DbIkQuery(std::shared_ptr<const reach::ReachabilityDb> db, Voxels voxels)
      : db_(std::move(db)), voxels_(voxels) {}

  /// Visits the configurations of the queried voxels of X_RootTip (root frame); id = ConfigIndex.
  bool forEachCandidate(
      const Eigen::Isometry3d& X_RootTip,
      const std::function<bool(const Eigen::VectorXd& q, std::uint32_t id)>& visit) const override;
  /// True when one of the queried voxels holds a configuration.
  bool mayHaveCandidates(const Eigen::Isometry3d& X_RootTip) const override;
  const char* name() const override { return "query"; }

  const reach::ReachabilityDb& db() const { return *db_; }

 private:
  std::vector<reach::ConfigIndex> candidates(const Eigen::Isometry3d& X_RootTip) const;

  std::shared_ptr<const reach::ReachabilityDb> db_;
  Voxels voxels_;
};

}  // namespace baseplan::ik
