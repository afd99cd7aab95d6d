// The damped-least-squares IK (dls_ik.h) against the Ceres refinement (ik_refine.h) on the same
// targets and seeds, with errors measured by the robot model's own FK; joint limits; bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "baseplan/common/error.h"
#include "baseplan/robot/arm_chain.h"
#include "baseplan/ik/dls_ik.h"
#include "baseplan/ik/ceres_refine.h"
#include "baseplan/robot/kinematics.h"
#include "ik_test_helpers.h"

namespace baseplan::ik {
namespace {

using test::fetchModel;
using test::randomConfiguration;

double positionError(const robot::RobotModel& m, const Eigen::Isometry3d& T,
                     const Eigen::VectorXd& q) {
  return (robot::tipPose(m, q).translation() - T.translation()).norm();
}
double orientationError(const robot::RobotModel& m, const Eigen::Isometry3d& T,
                        const Eigen::VectorXd& q) {
  return Eigen::AngleAxisd(T.linear().transpose() * robot::tipPose(m, q).linear()).angle();
}

bool withinLimits(const robot::RobotModel& m, const Eigen::VectorXd& q) {
  for (int i = 0; i < m.armDof(); ++i) {
    if (m.armJointIsContinuous(i)) {
      if (q[i] < -M_PI || q[i] >= M_PI) return false;
    } else if (q[i] < m.armLower()[i] || q[i] > m.armUpper()[i]) {
      return false;
    }
  }
  return true;
}

// Targets reached by random configurations; seeds perturbed from them by `spread` per joint.
struct Case {
  Eigen::Isometry3d target;
  Eigen::VectorXd seed;
};
std::vector<Case> perturbedCases(int count, double spread, unsigned seed) {
  const auto model = fetchModel();
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, spread);
  std::vector<Case> out;
  for (int k = 0; k < count; ++k) {
    const Eigen::VectorXd q = randomConfiguration(*model, rng);
    Case c{robot::tipPose(*model, q), q};
    for (int i = 0; i < q.size(); ++i) c.seed[i] += noise(rng);
    out.push_back(c);
  }
  return out;
}

TEST(DlsIk, ConvergedSolutionsReachTheTargetByIndependentFk) {
  const auto model = fetchModel();
  const robot::ArmChain chain(*model);
  const DlsOptions options;
  int converged = 0;
  const auto cases = perturbedCases(300, 0.05, 11);
  for (const Case& c : cases) {
    const RefineResult r = solveDls(chain, c.target, c.seed, options);
    EXPECT_TRUE(withinLimits(*model, r.q));
    // The reported errors are the true ones, converged or not.
    EXPECT_NEAR(r.position_error, positionError(*model, c.target, r.q), 1e-9);
    EXPECT_NEAR(r.orientation_error, orientationError(*model, c.target, r.q), 1e-7);
    if (!r.converged()) continue;
    ++converged;
    EXPECT_LE(positionError(*model, c.target, r.q), options.position_tolerance);
    EXPECT_LE(orientationError(*model, c.target, r.q), options.orientation_tolerance);
  }
  // Seeds 0.05 rad per joint from an exact solution: nearly always within reach of a descent.
  EXPECT_GE(converged, 0.95 * cases.size());
}

TEST(DlsIk, ConvergesAsOftenAsCeresFromVoxelSizedSeeds) {
  // Seeds 0.25 rad per joint away (about a database voxel): the same problem solved by two methods;
  // the fast one may not lose more than a few percent against Ceres (with its limit retry).
  const auto model = fetchModel();
  const robot::ArmChain chain(*model);
  DlsOptions dls;
  RefineOptions ceres;
  ceres.position_tolerance = dls.position_tolerance;
  ceres.orientation_tolerance = dls.orientation_tolerance;
  int by_dls = 0, by_ceres = 0;
  const auto cases = perturbedCases(300, 0.25, 12);
  for (const Case& c : cases) {
    if (solveDls(chain, c.target, c.seed, dls).converged()) ++by_dls;
    if (refineIk(chain, c.target, c.seed, ceres).converged()) ++by_ceres;
  }
  std::printf("voxel-sized seeds: dls %d, ceres %d of %zu\n", by_dls, by_ceres, cases.size());
  EXPECT_GE(by_dls, 0.5 * cases.size());
  EXPECT_GE(by_dls, by_ceres - static_cast<int>(0.05 * cases.size()));
}

TEST(DlsIk, StaysNearTheSeedOnTheRedundantArm) {
  // The minimum-norm steps keep the solution in the seed's neighbourhood: from a seed 0.02 rad off
  // an exact solution the answer lies within a small joint distance of that solution, although the
  // 7-DoF arm has a continuum of solutions.
  const auto model = fetchModel();
  const robot::ArmChain chain(*model);
  std::mt19937_64 rng(13);
  std::normal_distribution<double> noise(0.0, 0.02);
  int checked = 0;
  for (int k = 0; k < 100; ++k) {
    const Eigen::VectorXd q = randomConfiguration(*model, rng);
    Eigen::VectorXd seed = q;
    for (int i = 0; i < q.size(); ++i) seed[i] += noise(rng);
    const RefineResult r = solveDls(chain, robot::tipPose(*model, q), seed);
    if (!r.converged() || !withinLimits(*model, seed)) continue;
    ++checked;
    Eigen::VectorXd d = r.q - q;
    for (int i = 0; i < d.size(); ++i)
      if (model->armJointIsContinuous(i)) d[i] = std::remainder(d[i], 2 * M_PI);
    EXPECT_LT(d.norm(), 0.2) << k;
  }
  EXPECT_GE(checked, 50);
}

TEST(DlsIk, ClampsSeedsIntoTheLimits) {
  const auto model = fetchModel();
  const robot::ArmChain chain(*model);
  Eigen::VectorXd seed = model->armUpper() + Eigen::VectorXd::Constant(model->armDof(), 1.0);
  for (int i = 0; i < model->armDof(); ++i)
    if (model->armJointIsContinuous(i)) seed[i] = 0.3;
  const RefineResult r = solveDls(chain, robot::tipPose(*model, Eigen::VectorXd::Zero(7)), seed);
  EXPECT_TRUE(withinLimits(*model, r.q));
}

TEST(DlsIk, BadInput) {
  const auto model = fetchModel();
  const robot::ArmChain chain(*model);
  const Eigen::Isometry3d T = robot::tipPose(*model, Eigen::VectorXd::Zero(7));
  EXPECT_EQ(solveDls(chain, T, Eigen::VectorXd::Zero(3)).status, RefineStatus::kInvalidInput);
  Eigen::VectorXd nan = Eigen::VectorXd::Zero(7);
  nan[2] = NAN;
  EXPECT_EQ(solveDls(chain, T, nan).status, RefineStatus::kInvalidInput);
  DlsOptions bad;
  bad.max_step = 0;
  EXPECT_THROW(solveDls(chain, T, Eigen::VectorXd::Zero(7), bad), InputError);
}

}  // namespace
}  // namespace baseplan::ik
