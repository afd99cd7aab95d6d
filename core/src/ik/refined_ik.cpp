#include "baseplan/ik/refined_ik.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "baseplan/common/error.h"
#include "baseplan/common/pose.h"
#include "baseplan/ik/ceres_refine.h"
#include "required_model.h"

namespace baseplan::ik {

std::string RefinedIkOptions::validate() const {
  if (max_seeds <= 0) return "max_seeds: expected a positive count";
  if (max_candidates <= 0) return "max_candidates: expected a positive count";
  if (!(duplicate_distance >= 0)) return "duplicate_distance: expected >= 0";
  if (max_failures <= 0) return "max_failures: expected a positive count";
  if (const std::string why = dls.validate(); !why.empty()) return "dls." + why;
  return {};
}

RefinedIk::RefinedIk(std::shared_ptr<const IkSolver> inner,
                     std::shared_ptr<const robot::RobotModel> model,
                     const RefinedIkOptions& options, std::shared_ptr<const IkSolver> fallback)
    : inner_(std::move(inner)),
      fallback_(std::move(fallback)),
      model_(std::move(model)),
      chain_(requiredModel(model_, "RefinedIk")),
      options_(options) {
  if (!inner_) throw InputError::field("RefinedIk", "inner", "an IK solver", "null");
  if (const std::string why = options.validate(); !why.empty())
    throw InputError("RefinedIk: options." + why);
  // Tool-roll symmetry: when the last joint is a continuous rotation whose axis passes through the
  // tip origin, turning it by pi turns the tip by pi about that axis and moves nothing else.
  const auto& last = chain_.joints().back();
  const Eigen::Vector3d t = chain_.X_LastTip().translation();
  if (last.continuous && !last.prismatic && t.cross(last.axis).norm() < 1e-9) {
    roll_axis_tip_ = chain_.X_LastTip().linear().transpose() * last.axis;
    has_roll_symmetry_ = true;
  }
}

RefinedIk::Outcome RefinedIk::refineAndVisit(
    const ik::IkSolver& solver, const Eigen::Isometry3d& X_RootTip,
    const std::function<bool(const Eigen::VectorXd&, std::uint32_t)>& visit) const {
  // Rank the seeds by the distance of their tip pose from the target.
  std::vector<std::pair<double, Eigen::VectorXd>> seeds;
  const Eigen::Matrix3d R_T = X_RootTip.linear().transpose();
  const auto collect = [&](const Eigen::Isometry3d& X_query, double last_joint_shift) {
    solver.forEachCandidate(X_query, [&](const Eigen::VectorXd& candidate, std::uint32_t) {
      Eigen::VectorXd seed = candidate;
      seed[seed.size() - 1] = wrapAngle(seed[seed.size() - 1] + last_joint_shift);
      const Eigen::Isometry3d X = chain_.tipPose(seed);
      const double d =
          (X.translation() - X_RootTip.translation()).norm() +
          options_.dls.orientation_weight * ik::rotationLog(R_T * X.linear()).norm();
      seeds.emplace_back(d, std::move(seed));
      return static_cast<int>(seeds.size()) >= options_.max_seeds;  // true stops the search
    });
  };
  collect(X_RootTip, 0.0);
  // The voxel of the tip turned by pi about the roll axis holds seeds for the target too, with
  // the last joint turned back by pi.
  if (has_roll_symmetry_ && static_cast<int>(seeds.size()) < options_.max_seeds)
    collect(X_RootTip * Eigen::AngleAxisd(M_PI, roll_axis_tip_), -M_PI);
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
  if (n == 0) return Outcome::kNoSeeds;
  int failures = 0;
  for (size_t k = 0; k < n; ++k) {
    const ik::RefineResult r = ik::solveDls(chain_, X_RootTip, seeds[k].second, options_.dls);
    if (!r.converged()) {
      // The nearest seeds failing means the pose is out of reach: nearly all seeds converge
      // where it is reachable at all, none where it is not.
      if (++failures >= options_.max_failures)
        return offered.empty() ? Outcome::kOutOfReach : Outcome::kRejected;
      continue;
    }
    if (seen(r.q)) continue;
    if (visit(r.q, ik::kNoConfigId)) return Outcome::kAccepted;
    offered.push_back(r.q);
  }
  return Outcome::kRejected;
}

bool RefinedIk::forEachCandidate(
    const Eigen::Isometry3d& X_RootTip,
    const std::function<bool(const Eigen::VectorXd& q, std::uint32_t id)>& visit) const {
  const Outcome inner = refineAndVisit(*inner_, X_RootTip, visit);
  if (inner == Outcome::kAccepted) return true;
  // Out of reach by the voxel's own seeds: the neighbours' seeds would not converge either.
  if (inner == Outcome::kOutOfReach || fallback_ == nullptr) return false;
  return refineAndVisit(*fallback_, X_RootTip, visit) == Outcome::kAccepted;
}

bool RefinedIk::solveNear(const Eigen::Isometry3d& X_RootTip, const Eigen::VectorXd& seed,
                          Eigen::VectorXd& q) const {
  const ik::RefineResult r = ik::solveDls(chain_, X_RootTip, seed, options_.dls);
  if (!r.converged()) return false;
  q = r.q;
  return true;
}

}  // namespace baseplan::ik
