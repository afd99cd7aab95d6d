#include "baseplan/plan/execution_check.h"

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
  out.trials = options.trials;
  const size_t n = plan.stops.size();
  out.stops.resize(n);
  for (size_t k = 0; k < n; ++k) {
    out.stops[k].centre_ok_without_error =
        stopOk(plan.stops[k], plan.stops[k].position, 0.0, graspable);
    out.stops[k].naive_ok_without_error =
        stopOk(plan.stops[k], plan.stops[k].naive_position, 0.0, graspable);
  }
  std::mt19937_64 rng(options.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<long> ok_c(n, 0), ok_n(n, 0);
  long all_c = 0, all_n = 0;
  for (int trial = 0; trial < options.trials; ++trial) {
    bool tc = true, tn = true;
    for (size_t k = 0; k < n; ++k) {
      const Eigen::Vector2d e(out.axis_std * normal(rng), out.axis_std * normal(rng));
      const double dyaw = options.yaw_std * normal(rng);
      const bool c = stopOk(plan.stops[k], plan.stops[k].position + e, dyaw, graspable);
      const bool v = stopOk(plan.stops[k], plan.stops[k].naive_position + e, dyaw, graspable);
      ok_c[k] += c;
      ok_n[k] += v;
      tc = tc && c;
      tn = tn && v;
    }
    all_c += tc;
    all_n += tn;
  }
  for (size_t k = 0; k < n; ++k) {
    out.stops[k].success_centre = static_cast<double>(ok_c[k]) / options.trials;
    out.stops[k].success_naive = static_cast<double>(ok_n[k]) / options.trials;
  }
  out.plan_success_centre = static_cast<double>(all_c) / options.trials;
  out.plan_success_naive = static_cast<double>(all_n) / options.trials;
  return out;
}

}  // namespace baseplan::plan
