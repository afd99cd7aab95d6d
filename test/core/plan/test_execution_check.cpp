#include <gtest/gtest.h>

#include <cmath>

#include "baseplan/common/error.h"
#include "baseplan/plan/execution_check.h"

namespace baseplan::plan {
namespace {

Plan twoStopPlan() {
  Plan p;
  PlanStop a;
  a.position = {1.0, 2.0};
  a.centre = a.position;
  a.naive_position = {1.05, 2.0};
  a.max_position = {0.98, 2.0};
  a.trays = {1, 2};
  a.yaws = {0.0, 0.0};
  a.objects = {{0, 1}, {3}};
  PlanStop b = a;
  b.position = {4.0, 2.0};
  b.centre = b.position;
  b.naive_position = {4.0, 2.0};
  b.max_position = {4.0, 2.0};
  b.trays = {3};
  b.yaws = {0.0};
  b.objects = {{}};
  p.stops = {a, b};
  return p;
}

TEST(ExecutionCheck, RayleighClosedForm) {
  // Graspable iff the base is within R of the planned centre: P = 1 - exp(-R^2 / (2 s^2)),
  // s = sigma / sqrt(pi / 2).
  const Plan plan = twoStopPlan();
  const double R = 0.12;
  const auto pred = [&](const Eigen::Vector2d& p, double, int tray, int) {
    const Eigen::Vector2d c = tray == 3 ? plan.stops[1].position : plan.stops[0].position;
    return (p - c).norm() <= R;
  };
  ExecutionCheckOptions o;
  o.sigma = 0.10;
  o.trials = 20000;
  o.seed = 42;
  const ExecutionCheck r = checkExecution(plan, pred, o);
  const double s = 0.10 / std::sqrt(M_PI / 2);
  EXPECT_NEAR(r.axis_std, s, 1e-12);
  const double p = 1 - std::exp(-R * R / (2 * s * s));
  const double tol = 4 * std::sqrt(p * (1 - p) / o.trials);  // 4 standard errors
  EXPECT_NEAR(r.stops[0].success_centre, p, tol);
  EXPECT_NEAR(r.stops[1].success_centre, p, tol);
  EXPECT_NEAR(r.plan_success_centre, p * p, 4 * std::sqrt(p * p * (1 - p * p) / o.trials));
  EXPECT_TRUE(r.stops[0].centre_ok_without_error);
  // The naive stop of stop 0 is 0.05 m off the disc centre: strictly worse.
  EXPECT_LT(r.stops[0].success_naive, r.stops[0].success_centre);
  EXPECT_DOUBLE_EQ(r.stops[1].success_naive, r.stops[1].success_centre);  // same point, same errors
  EXPECT_DOUBLE_EQ(r.stops[0].success, r.stops[0].success_centre);  // position = centre here
  EXPECT_DOUBLE_EQ(r.plan_success, r.plan_success_centre);
}

TEST(ExecutionCheck, MeanDeviationIsSigma) {
  // The sampled deviations have mean sigma: success of "|e| <= median" is 1/2, where the Rayleigh
  // median is s * sqrt(2 ln 2).
  const Plan plan = twoStopPlan();
  ExecutionCheckOptions o;
  o.sigma = 0.07;
  o.trials = 20000;
  const double median = o.axisStd() * std::sqrt(2 * std::log(2.0));
  const auto pred = [&](const Eigen::Vector2d& p, double, int tray, int) {
    return (p - (tray == 3 ? plan.stops[1].position : plan.stops[0].position)).norm() <= median;
  };
  const ExecutionCheck r = checkExecution(plan, pred, o);
  EXPECT_NEAR(r.stops[0].success_centre, 0.5, 4 * std::sqrt(0.25 / o.trials));
  EXPECT_NEAR(o.axisStd() * std::sqrt(M_PI / 2), o.sigma, 1e-15);
}

TEST(ExecutionCheck, YawErrorIsApplied) {
  // Graspable iff the base heading is within 0.05 rad of the planned yaw (0): with yaw_std 0.05 rad
  // each stop succeeds with P(|N(0, 1)| <= 1) = erf(1 / sqrt 2); without yaw error always.
  const Plan plan = twoStopPlan();
  const auto pred = [](const Eigen::Vector2d&, double yaw, int, int) {
    return std::abs(yaw) <= 0.05;
  };
  ExecutionCheckOptions o;
  o.trials = 20000;
  o.yaw_std = 0.05;
  const ExecutionCheck r = checkExecution(plan, pred, o);
  const double p = std::erf(1 / std::sqrt(2.0));
  EXPECT_NEAR(r.stops[0].success, p, 4 * std::sqrt(p * (1 - p) / o.trials));
  EXPECT_NEAR(r.plan_success, p * p, 4 * std::sqrt(p * p * (1 - p * p) / o.trials));
  EXPECT_DOUBLE_EQ(r.yaw_std, 0.05);
  o.yaw_std = 0;
  EXPECT_DOUBLE_EQ(checkExecution(plan, pred, o).plan_success, 1.0);
}

TEST(ExecutionCheck, EveryAssignedObjectIsTested) {
  const Plan plan = twoStopPlan();
  std::vector<std::tuple<int, int>> calls;
  const auto pred = [&](const Eigen::Vector2d&, double, int tray, int obj) {
    calls.emplace_back(tray, obj);
    return true;
  };
  ExecutionCheckOptions o;
  o.trials = 1;
  const ExecutionCheck r = checkExecution(plan, pred, o);
  EXPECT_DOUBLE_EQ(r.plan_success_centre, 1.0);
  // Distinct positions: stop 0 has three (position = centre, naive, max), stop 1 one. Each is
  // checked without error and in the one trial: stop 0 -> (1,0), (1,1), (2,3); stop 1 -> (3,-1).
  EXPECT_EQ(calls.size(), 2u * (3u * 3u + 1u * 1u));
  EXPECT_THROW(checkExecution(plan, nullptr, o), InputError);
  o.trials = 0;
  EXPECT_THROW(checkExecution(plan, pred, o), InputError);
}

}  // namespace
}  // namespace baseplan::plan
