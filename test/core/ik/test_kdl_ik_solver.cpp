// KdlIkSolver: its KDL chain against the robot model's FK, solutions against the target, limits,
// distinctness, determinism across instances and threads, bad options.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <thread>

#include "baseplan/common/error.h"
#include "baseplan/ik/kdl_ik_solver.h"
#include "baseplan/robot/kinematics.h"
#include "ik_test_helpers.h"

namespace baseplan::ik {
namespace {

using test::fetchModel;
using test::randomConfiguration;

void expectSolves(const robot::RobotModel& model, const Eigen::Isometry3d& target,
                  const Eigen::VectorXd& q, const KdlIkOptions& o) {
  const Eigen::Isometry3d X = robot::tipPose(model, q);
  EXPECT_LE((X.translation() - target.translation()).norm(), o.position_tolerance);
  EXPECT_LE(Eigen::AngleAxisd(target.linear().transpose() * X.linear()).angle(),
            o.orientation_tolerance);
  for (int i = 0; i < model.armDof(); ++i) {
    if (model.armJointIsContinuous(i)) {
      EXPECT_GE(q[i], -M_PI);
      EXPECT_LT(q[i], M_PI);
    } else {
      EXPECT_GE(q[i], model.armLower()[i]);
      EXPECT_LE(q[i], model.armUpper()[i]);
    }
  }
}

TEST(KdlIkSolver, ChainForwardKinematicsEqualsRobotTipPose) {
  const auto model = fetchModel();
  const KdlIkSolver solver(model);
  EXPECT_EQ(solver.kdlJointCount(), 7);
  EXPECT_EQ(solver.kdlSegmentCount(), 8);
  std::mt19937_64 rng(23);
  for (int k = 0; k < 300; ++k) {
    const Eigen::VectorXd q = randomConfiguration(*model, rng);
    const Eigen::Isometry3d A = solver.kdlTipPose(q), B = robot::tipPose(*model, q);
    ASSERT_LT((A.matrix() - B.matrix()).cwiseAbs().maxCoeff(), 1e-9) << "sample " << k;
  }
  EXPECT_THROW(solver.kdlTipPose(Eigen::VectorXd::Zero(3)), InputError);
}

TEST(KdlIkSolver, SolutionsReachRandomReachableTargets) {
  const auto model = fetchModel();
  KdlIkOptions o;
  const KdlIkSolver solver(model, o);
  std::mt19937_64 rng(29);
  const int targets = 40;
  int solved = 0;
  for (int t = 0; t < targets; ++t) {
    const Eigen::Isometry3d target = robot::tipPose(*model, randomConfiguration(*model, rng));
    const auto sols = solver.solve(target);
    ASSERT_LE(sols.size(), 1u);
    if (!sols.empty()) {
      ++solved;
      expectSolves(*model, target, sols[0], o);
    }
  }
  std::printf("KDL LMA (%d attempts): solved %d of %d random reachable targets\n", o.max_attempts,
              solved, targets);
  EXPECT_GE(solved, 0.9 * targets);
}

TEST(KdlIkSolver, DistinctSolutionsAndEarlyStop) {
  const auto model = fetchModel();
  KdlIkOptions o;
  o.max_solutions = 4;
  const KdlIkSolver solver(model, o);
  std::mt19937_64 rng(31);
  const Eigen::Isometry3d target = robot::tipPose(*model, randomConfiguration(*model, rng));
  const auto sols = solver.solve(target);
  ASSERT_GE(sols.size(), 2u);  // a 7-DoF arm has a continuum of solutions
  ASSERT_LE(sols.size(), 4u);
  for (size_t a = 0; a < sols.size(); ++a) {
    expectSolves(*model, target, sols[a], o);
    for (size_t b = 0; b < a; ++b) {
      double d = 0;
      for (int i = 0; i < 7; ++i)
        d = std::max(d, std::abs(std::remainder(sols[a][i] - sols[b][i], 2 * M_PI)));
      EXPECT_GT(d, o.distinct_tolerance) << a << " vs " << b;
    }
  }
  // visit returning true stops at once and forEachCandidate reports it.
  int visits = 0;
  EXPECT_TRUE(solver.forEachCandidate(target, [&](const Eigen::VectorXd&, std::uint32_t id) {
    EXPECT_EQ(id, kNoConfigId);
    ++visits;
    return true;
  }));
  EXPECT_EQ(visits, 1);
}

TEST(KdlIkSolver, DeterministicAcrossInstancesAndThreads) {
  const auto model = fetchModel();
  KdlIkOptions o;
  o.max_solutions = 3;
  const KdlIkSolver a(model, o), b(model, o);
  std::mt19937_64 rng(37);
  std::vector<Eigen::Isometry3d> targets;
  for (int t = 0; t < 6; ++t)
    targets.push_back(robot::tipPose(*model, randomConfiguration(*model, rng)));
  std::vector<std::vector<Eigen::VectorXd>> in_thread(targets.size());
  std::thread th([&] {
    for (size_t t = targets.size(); t-- > 0;) in_thread[t] = b.solve(targets[t]);  // other order
  });
  th.join();
  for (size_t t = 0; t < targets.size(); ++t) {
    const auto first = a.solve(targets[t]);
    const auto again = a.solve(targets[t]);
    ASSERT_EQ(first.size(), again.size());
    ASSERT_EQ(first.size(), in_thread[t].size());
    for (size_t k = 0; k < first.size(); ++k) {
      EXPECT_EQ(first[k], again[k]);
      EXPECT_EQ(first[k], in_thread[t][k]);
    }
  }
  // Another seed changes the restarts (the first attempt is seed-independent, so compare all
  // three).
  KdlIkOptions o2 = o;
  o2.seed = 99;
  const KdlIkSolver c(model, o2);
  int differ = 0;
  for (const auto& target : targets) {
    const auto x = a.solve(target), y = c.solve(target);
    differ += x.size() != y.size() || (x.size() > 1 && x[1] != y[1]);
  }
  EXPECT_GT(differ, 0);
}

TEST(KdlIkSolver, UnreachableTargetHasNoSolution) {
  const auto model = fetchModel();
  KdlIkOptions o;
  o.max_attempts = 5;
  const KdlIkSolver solver(model, o);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() << 3.0, 0.0, 0.8;
  bool visited = false;
  EXPECT_FALSE(solver.forEachCandidate(far, [&](const Eigen::VectorXd&, std::uint32_t) {
    visited = true;
    return true;
  }));
  EXPECT_FALSE(visited);
  EXPECT_STREQ(solver.name(), "kdl_lma");
}

TEST(KdlIkSolver, InvalidOptionsThrow) {
  const auto model = fetchModel();
  KdlIkOptions o;
  EXPECT_EQ(o.validate(), "");
  o.max_attempts = 0;
  EXPECT_NE(o.validate().find("max_attempts"), std::string::npos);
  EXPECT_THROW(KdlIkSolver(model, o), InputError);
  o = KdlIkOptions{};
  o.distinct_tolerance = 0;
  EXPECT_NE(o.validate().find("distinct_tolerance"), std::string::npos);
  EXPECT_THROW(KdlIkSolver(nullptr), InputError);
}

}  // namespace
}  // namespace baseplan::ik
