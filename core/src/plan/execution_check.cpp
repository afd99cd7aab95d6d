#include "baseplan/plan/execution_check.h"

#include <array>
#include <cmath>
#include <random>

#include "baseplan/common/error.h"

namespace baseplan::plan {

std::string ExecutionCheckOptions::validate() const {
  if (!(sigma >= 0) || !std::isfinite(sigma))
    return "sigma: expected a non-negative number of metres";
  if (!(yaw_std >= 0) || !std::isfinite(yaw_std))
    return "yaw_std: expected a non-negative angle [rad]";
  if (trials < 1) return "trials: expected >= 1";
  return {};
}

double ExecutionCheckOptions::axisStd() const { return sigma / std::sqrt(M_PI / 2.0); }

namespace {
bool stopOk(const PlanStop& st, const Eigen::Vector2d& p, double dyaw,
            const GraspablePredicate& g) {
  for (size_t t = 0; t < st.trays.size(); ++t) {
    const double yaw = st.yaws[t] + dyaw;
    const std::vector<int>& objs = st.objects[t];
    if (objs.empty()) {
      if (!g(p, yaw, st.trays[t], -1)) return false;
    } else {
      for (int o : objs)
        if (!g(p, yaw, st.trays[t], o)) return false;
    }
  }
  return true;
}
}  // namespace

ExecutionCheck checkExecution(const Plan& plan, const GraspablePredicate& graspable,
                              const ExecutionCheckOptions& options) {
  const std::string err = options.validate();
  if (!err.empty()) throw InputError("checkExecution: options." + err);
  if (!graspable)
    throw InputError::field("checkExecution", "graspable", "a predicate", "empty std::function");
  ExecutionCheck out;
  out.axis_std = options.axisStd();
  out.yaw_std = options.yaw_std;
  out.trials = options.trials;
  const size_t n = plan.stops.size();
  out.stops.resize(n);
  // Per stop the four positions (position, centre, naive, max) and which of them are distinct:
  // same[k][i] = the first index j <= i with the same point.
  constexpr int kPositions = 4;
  std::vector<std::array<Eigen::Vector2d, kPositions>> pts(n);
  std::vector<std::array<int, kPositions>> same(n);
  for (size_t k = 0; k < n; ++k) {
    const PlanStop& st = plan.stops[k];
    pts[k] = {st.position, st.centre, st.naive_position, st.max_position};
    for (int i = 0; i < kPositions; ++i) {
      same[k][i] = i;
      for (int j = 0; j < i; ++j)
        if (pts[k][j] == pts[k][i]) {
          same[k][i] = same[k][j];
          break;
        }
    }
    std::array<bool, kPositions> ok{};
    for (int i = 0; i < kPositions; ++i)
      ok[i] = same[k][i] == i ? stopOk(st, pts[k][i], 0.0, graspable) : ok[same[k][i]];
    out.stops[k].ok_without_error = ok[0];
    out.stops[k].centre_ok_without_error = ok[1];
    out.stops[k].naive_ok_without_error = ok[2];
    out.stops[k].max_ok_without_error = ok[3];
  }
  std::mt19937_64 rng(options.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<std::array<long, kPositions>> ok_stop(n, std::array<long, kPositions>{});
  std::array<long, kPositions> ok_plan{};
  for (int trial = 0; trial < options.trials; ++trial) {
    std::array<bool, kPositions> all{true, true, true, true};
    for (size_t k = 0; k < n; ++k) {
      const Eigen::Vector2d e(out.axis_std * normal(rng), out.axis_std * normal(rng));
      const double dyaw = options.yaw_std * normal(rng);
      std::array<bool, kPositions> ok{};
      for (int i = 0; i < kPositions; ++i) {
        ok[i] = same[k][i] == i ? stopOk(plan.stops[k], pts[k][i] + e, dyaw, graspable)
                                : ok[same[k][i]];
        ok_stop[k][i] += ok[i];
        all[i] = all[i] && ok[i];
      }
    }
    for (int i = 0; i < kPositions; ++i) ok_plan[i] += all[i];
  }
  const double t = options.trials;
  for (size_t k = 0; k < n; ++k) {
    out.stops[k].success = ok_stop[k][0] / t;
    out.stops[k].success_centre = ok_stop[k][1] / t;
    out.stops[k].success_naive = ok_stop[k][2] / t;
    out.stops[k].success_max = ok_stop[k][3] / t;
  }
  out.plan_success = ok_plan[0] / t;
  out.plan_success_centre = ok_plan[1] / t;
  out.plan_success_naive = ok_plan[2] / t;
  out.plan_success_max = ok_plan[3] / t;
  return out;
}

}  // namespace baseplan::plan
