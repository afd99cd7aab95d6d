#include "baseplan/region/refined_ik.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "baseplan/common/error.h"
#include "baseplan/ik/ik_refine.h"

namespace baseplan::region {

std::string RefinedIkOptions::validate() const {
  if (max_seeds <= 0) return "max_seeds: expected a positive count";
  if (max_candidates <= 0) return "max_candidates: expected a positive count";
  if (!(duplicate_distance >= 0)) return "duplicate_distance: expected >= 0";
  if (max_failures <= 0) return "max_failures: expected a positive count";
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
  // Rank the seeds by the distance of their tip pose from the target.
  std::vector<std::pair<double, Eigen::VectorXd>> seeds;
  const Eigen::Matrix3d R_T = X_RootTip.linear().transpose();
  solver.forEachCandidate(X_RootTip, [&](const Eigen::VectorXd& seed, std::uint32_t) {
    const Eigen::Isometry3d X = chain_.tipPose(seed);
    const double d = (X.translation() - X_RootTip.translation()).norm() +
                     options_.refine.orientation_weight * ik::rotationLog(R_T * X.linear()).norm();
    seeds.emplace_back(d, seed);
    return static_cast<int>(seeds.size()) >= options_.max_seeds;  // true stops the inner search
  });
  const size_t n = std::min(seeds.size(), static_cast<size_t>(options_.max_candidates));
  std::partial_sort(seeds.begin(), seeds.begin() + n, seeds.end(),
                    [](const auto& a, const auto& b) { return a.first < b.first; });
  // Seeds of one branch refine to the same solution: offer each distinct solution once.
  std::vector<Eigen::VectorXd> offered;
  const auto seen = [&](const Eigen::VectorXd& q) {
    for (const Eigen::VectorXd& o : offered) {
      double d = 0.0;
      for (int i = 0; i < q.size(); ++i) {
        const double di =
            chain_.joints()[i].continuous ? std::remainder(q[i] - o[i], 2 * M_PI) : q[i] - o[i];
        d = std::max(d, std::abs(di));
      }
      if (d <= options_.duplicate_distance) return true;
    }
    return false;
  };
  int failures = 0;
  for (size_t k = 0; k < n; ++k) {
    const ik::RefineResult r = ik::solveDls(chain_, X_RootTip, seeds[k].second, options_.refine);
    if (!r.converged()) {
      // The nearest seeds failing means the pose is out of reach: nearly all seeds converge
      // where it is reachable at all, none where it is not.
      if (++failures >= options_.max_failures) return false;
      continue;
    }
    if (seen(r.q)) continue;
    if (visit(r.q, ik::kNoConfigId)) return true;
    offered.push_back(r.q);
  }
  return false;
}

bool RefinedIk::forEachCandidate(
    const Eigen::Isometry3d& X_RootTip,
    const std::function<bool(const Eigen::VectorXd& q, std::uint32_t id)>& visit) const {
  if (refineAndVisit(inner_, X_RootTip, visit)) return true;
  return fallback_ != nullptr && refineAndVisit(*fallback_, X_RootTip, visit);
}

bool RefinedIk::solveNear(const Eigen::Isometry3d& X_RootTip, const Eigen::VectorXd& seed,
                          Eigen::VectorXd& q) const {
  const ik::RefineResult r = ik::solveDls(chain_, X_RootTip, seed, options_.refine);
  if (!r.converged()) return false;
  q = r.q;
  return true;
}

}  // namespace baseplan::region
