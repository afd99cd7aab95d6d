#include "baseplan/ik/db_ik_query.h"

namespace baseplan::ik {

std::vector<reach::ConfigIndex> DbIkQuery::candidates(const Eigen::Isometry3d& X_RootTip) const {
  switch (voxels_) {
    case Voxels::kFaceNeighbours:
      return db_->queryFaceNeighbours(X_RootTip);
    case Voxels::kNearNeighbours:
      return db_->queryNearNeighbours(X_RootTip);
    case Voxels::kNeighbourhood:
      return db_->queryNeighbourhood(X_RootTip);
    case Voxels::kVoxel:
      break;
  }
  const reach::ConfigSpan span = db_->query(X_RootTip);
  return {span.begin(), span.end()};
}

bool DbIkQuery::forEachCandidate(
    const Eigen::Isometry3d& X_RootTip,
    const std::function<bool(const Eigen::VectorXd& q, std::uint32_t id)>& visit) const {
  Eigen::VectorXd q(db_->jointGrid().dof());
  auto visitAll = [&](const reach::ConfigIndex* begin, const reach::ConfigIndex* end) {
    for (const reach::ConfigIndex* it = begin; it != end; ++it) {
      db_->jointGrid().decode(*it, q);
      if (visit(q, *it)) return true;
    }
    return false;
  };
  if (voxels_ == Voxels::kVoxel) {  // no copy for the common case
    const reach::ConfigSpan span = db_->query(X_RootTip);
    return visitAll(span.begin(), span.end());
  }
  const std::vector<reach::ConfigIndex> all = candidates(X_RootTip);
  return visitAll(all.data(), all.data() + all.size());
}

bool DbIkQuery::mayHaveCandidates(const Eigen::Isometry3d& X_RootTip) const {
  if (voxels_ == Voxels::kVoxel) return !db_->query(X_RootTip).empty();
  if (voxels_ == Voxels::kNearNeighbours) return db_->anyNearNeighbour(X_RootTip);
  return !candidates(X_RootTip).empty();
}

}  // namespace baseplan::ik
