#pragma once
// An IkSolver decorator that passes on only the candidates whose tip pose (robot::tipPose) lies
// within a position and rotation tolerance of the target: with the IK query's voxel neighbourhood
// (DbIkQuery(db, true)) as the inner solver this is a query "every database configuration
// within (position_tolerance, rotation_tolerance) of the target", centred on the target and
// measured by distance and rotation angle, so a grasp near a voxel boundary is not penalised and
// candidates far from the grasp in the neighbouring voxels are dropped.
//
// Candidates keep their ids (database configuration indices). Shares ownership of the inner solver
// and the model. Thread-safe if the inner solver is.

#include <memory>

#include "baseplan/ik/ik_solver.h"
#include "baseplan/robot/robot_model.h"

namespace baseplan::ik {

class FilteredIk final : public IkSolver {
 public:
  /// position_tolerance [m], rotation_tolerance [rad]; both > 0, inner and model non-null
  /// (InputError otherwise).
  FilteredIk(std::shared_ptr<const IkSolver> inner, std::shared_ptr<const robot::RobotModel> model,
             double position_tolerance, double rotation_tolerance);

  bool forEachCandidate(
      const Eigen::Isometry3d& X_RootTip,
      const std::function<bool(const Eigen::VectorXd& q, std::uint32_t id)>& visit) const override;
  bool mayHaveCandidates(const Eigen::Isometry3d& X_RootTip) const override {
    return inner_->mayHaveCandidates(X_RootTip);
  }
  const char* name() const override { return "query_filtered"; }

 private:
  std::shared_ptr<const IkSolver> inner_;
  std::shared_ptr<const robot::RobotModel> model_;
  double position_tolerance_, rotation_tolerance_;
};

}  // namespace baseplan::ik
