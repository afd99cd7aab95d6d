#include "baseplan/region/refined_ik.h"

#include "baseplan/common/error.h"

namespace baseplan::region {

std::string RefinedIkOptions::validate() const {
  if (max_candidates <= 0) return "max_candidates: expected a positive count";
  if (const std::string why = refine.validate(); !why.empty()) return "refine." + why;
  return {};
}

RefinedIk::RefinedIk(const ik::IkSolver& inner, std::shared_ptr<const robot::RobotModel> model,
                     const RefinedIkOptions& options, const ik::IkSolver* fallback)
    : inner_(inner),
      fallback_(fallback),
      model_(std::move(model)),
      chain_(*model_),
      options_(options) {
  if (const std::string why = options.validate(); !why.empty())
    throw InputError("RefinedIk: options." + why);
}

bool RefinedIk::refineAndVisit(
    const ik::IkSolver& solver, const Eigen::Isometry3d& X_RootTip,
    const std::function<bool(const Eigen::VectorXd&, std::uint32_t)>& visit) const {
  int refined = 0;
  bool accepted = false;
  solver.forEachCandidate(X_RootTip, [&](const Eigen::VectorXd& seed, std::uint32_t) {
    if (refined++ >= options_.max_candidates) return true;  // stop the inner search
    const ik::RefineResult r = ik::refineIk(chain_, X_RootTip, seed, options_.refine);
    if (!r.converged()) return false;
    accepted = visit(r.q, ik::kNoConfigId);
    return accepted;
  });
  return accepted;
}

bool RefinedIk::forEachCandidate(
    const Eigen::Isometry3d& X_RootTip,
    const std::function<bool(const Eigen::VectorXd& q, std::uint32_t id)>& visit) const {
  if (refineAndVisit(inner_, X_RootTip, visit)) return true;
  return fallback_ != nullptr && refineAndVisit(*fallback_, X_RootTip, visit);
}

}  // namespace baseplan::region
