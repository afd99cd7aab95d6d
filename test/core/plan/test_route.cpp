#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "baseplan/common/error.h"
#include "baseplan/plan/distance.h"
#include "baseplan/plan/route.h"

namespace baseplan::plan {
namespace {

Eigen::MatrixXd randomPoints(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 5);
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < n + 2; ++i) p.emplace_back(u(rng), u(rng));
  return StraightLineDistance().matrix(p);
}

double bruteForce(const Eigen::MatrixXd& d, std::vector<int>* best_order) {
  const int n = static_cast<int>(d.rows()) - 2;
  std::vector<int> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  double best = 1e18;
  do {
    const double v = routeLength(d, perm);
    if (v < best) {
      best = v;
      *best_order = perm;
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

TEST(Route, HeldKarpEqualsBruteForcePermutations) {
  std::mt19937 rng(5);
  for (int n = 0; n <= 8; ++n)
    for (int trial = 0; trial < 4; ++trial) {
      const Eigen::MatrixXd d = randomPoints(n, rng);
      std::vector<int> bf_order;
      const double bf = bruteForce(d, &bf_order);
      RouteOptions o;
      o.method = RouteOptions::Method::kExact;
      const Route r = orderStops(d, o);
      EXPECT_TRUE(r.exact);
      EXPECT_NEAR(r.length, bf, 1e-9) << "n = " << n;
      EXPECT_NEAR(routeLength(d, r.order), r.length, 1e-9);
      std::vector<int> sorted = r.order;
      std::sort(sorted.begin(), sorted.end());
      for (int i = 0; i < n; ++i) EXPECT_EQ(sorted[i], i);
    }
}

TEST(Route, HeldKarpOnAsymmetricMatrix) {
  // Non-metric, asymmetric distances: the DP does not assume symmetry.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0, 10);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::MatrixXd d(9, 9);
    for (int i = 0; i < 9; ++i)
      for (int j = 0; j < 9; ++j) d(i, j) = i == j ? 0 : u(rng);
    std::vector<int> bf_order;
    EXPECT_NEAR(orderStops(d).length, bruteForce(d, &bf_order), 1e-9);
  }
}

TEST(Route, HeuristicIsValidAndNearOptimal) {
  std::mt19937 rng(21);
  double worst_gap = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const Eigen::MatrixXd d = randomPoints(12, rng);
    RouteOptions h;
    h.method = RouteOptions::Method::kHeuristic;
    h.restarts = 100;
    const Route rh = orderStops(d, h);
    const Route re = orderStops(d);
    ASSERT_TRUE(re.exact);
    EXPECT_FALSE(rh.exact);
    EXPECT_NEAR(routeLength(d, rh.order), rh.length, 1e-9);
    EXPECT_GE(rh.length, re.length - 1e-9);
    worst_gap = std::max(worst_gap, rh.length / re.length - 1);
  }
  // Iterated 2-opt/Or-opt on 12 random points: within 3 % of the optimum on every instance.
  EXPECT_LT(worst_gap, 0.03);
  // Same seed, same answer.
  const Eigen::MatrixXd d = randomPoints(14, rng);
  RouteOptions h;
  h.method = RouteOptions::Method::kHeuristic;
  EXPECT_EQ(orderStops(d, h).order, orderStops(d, h).order);
}

TEST(Route, UnreachableAndBadInput) {
  Eigen::MatrixXd d = Eigen::MatrixXd::Ones(4, 4);
  d(1, 3) = d(3, 1) = d(0, 1) = d(1, 0) = d(1, 2) = d(2, 1) =
      std::numeric_limits<double>::infinity();
  EXPECT_EQ(orderStops(d).status, Route::Status::kUnreachable);
  Eigen::MatrixXd bad = Eigen::MatrixXd::Ones(3, 3);
  bad(0, 1) = -1;
  EXPECT_THROW(orderStops(bad), InputError);
  EXPECT_THROW(orderStops(Eigen::MatrixXd::Ones(3, 4)), InputError);
  RouteOptions o;
  o.method = RouteOptions::Method::kExact;
  EXPECT_THROW(orderStops(Eigen::MatrixXd::Ones(23, 23), o), InputError);
}

}  // namespace
}  // namespace baseplan::plan
