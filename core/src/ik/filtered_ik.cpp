#include "baseplan/ik/filtered_ik.h"

#include "baseplan/common/error.h"
#include "baseplan/common/pose.h"
#include "baseplan/ik/prefiltered_ik.h"
#include "baseplan/robot/kinematics.h"

namespace baseplan::ik {

FilteredIk::FilteredIk(std::shared_ptr<const IkSolver> inner,
                       std::shared_ptr<const robot::RobotModel> model, double position_tolerance,
                       double rotation_tolerance)
    : inner_(std::move(inner)),
      model_(std::move(model)),
      position_tolerance_(position_tolerance),
      rotation_tolerance_(rotation_tolerance) {
  if (!inner_ || !model_)
    throw InputError::field("FilteredIk", "inner, model", "a solver and a robot model", "null");
  if (!(position_tolerance > 0) || !(rotation_tolerance > 0))
    throw InputError::field(
        "FilteredIk", "position_tolerance, rotation_tolerance", "two positive numbers",
        std::to_string(position_tolerance) + ", " + std::to_string(rotation_tolerance));
}

bool FilteredIk::forEachCandidate(
    const Eigen::Isometry3d& X_RootTip,
    const std::function<bool(const Eigen::VectorXd& q, std::uint32_t id)>& visit) const {
  return inner_->forEachCandidate(X_RootTip, [&](const Eigen::VectorXd& q, std::uint32_t id) {
    const Eigen::Isometry3d X = robot::tipPose(*model_, q);
    if ((X.translation() - X_RootTip.translation()).norm() > position_tolerance_) return false;
    if (rotationDistance(X.linear(), X_RootTip.linear()) > rotation_tolerance_) return false;
    return visit(q, id);
  });
}

PrefilteredIk::PrefilteredIk(std::shared_ptr<const IkSolver> solver,
                             std::shared_ptr<const IkSolver> prefilter)
    : solver_(std::move(solver)), prefilter_(std::move(prefilter)) {
  if (!solver_ || !prefilter_)
    throw InputError::field("PrefilteredIk", "solver, prefilter", "two solvers", "null");
}

}  // namespace baseplan::ik
