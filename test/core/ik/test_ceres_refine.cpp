// Exact IK refinement (Ceres): its residual Jacobian against finite differences, its SO(3) helpers
// against closed forms, convergence from database-voxel seeds, joint limits, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "baseplan/common/error.h"
#include "baseplan/robot/arm_chain.h"
#include "baseplan/ik/ceres_refine.h"
#include "baseplan/ik/db_ik_query.h"
#include "baseplan/reach/reachability_db.h"
#include "baseplan/robot/kinematics.h"
#include "ik_test_helpers.h"

namespace baseplan::ik {
namespace {

using test::fetchModel;
using test::randomConfiguration;

Eigen::Matrix3d expSo3(const Eigen::Vector3d& phi) {
  const double t = phi.norm();
  if (t == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(t, phi / t).toRotationMatrix();
}

// Errors measured with the robot model's own FK (independent of ArmChain).
void tipErrors(const robot::RobotModel& model, const Eigen::Isometry3d& target,
               const Eigen::VectorXd& q, double& pos, double& ori) {
  const Eigen::Isometry3d X = robot::tipPose(model, q);
  pos = (X.translation() - target.translation()).norm();
  ori = Eigen::AngleAxisd(target.linear().transpose() * X.linear()).angle();
}

void expectWithinLimits(const robot::RobotModel& model, const Eigen::VectorXd& q) {
  for (int i = 0; i < model.armDof(); ++i) {
    if (model.armJointIsContinuous(i)) {
      EXPECT_GE(q[i], -M_PI) << i;
      EXPECT_LT(q[i], M_PI) << i;
    } else {
      EXPECT_GE(q[i], model.armLower()[i]) << i;
      EXPECT_LE(q[i], model.armUpper()[i]) << i;
    }
  }
}

TEST(Rotation, LogMatchesAngleAxis) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double angle : {1e-9, 1e-5, 0.1, 1.0, 2.5, 3.1}) {
    const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    const Eigen::Vector3d phi = rotationLog(R);
    EXPECT_NEAR(phi.norm(), angle, 1e-12 + 1e-9 * angle) << angle;
    EXPECT_LT((phi - angle * axis).norm(), 1e-9 * std::max(1.0, angle)) << angle;
    EXPECT_LT((expSo3(phi) - R).norm(), 1e-12) << angle;
  }
  EXPECT_EQ(rotationLog(Eigen::Matrix3d::Identity()).norm(), 0.0);
}

TEST(Rotation, LeftJacobianInverseMatchesFiniteDifferences) {
  // d/dt log(exp(w t) exp(phi)) at t = 0 equals Jl^-1(phi) w.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double h = 1e-6;
  for (double angle : {0.0, 1e-5, 0.3, 1.5, 2.8}) {
    const Eigen::Vector3d phi = angle * Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const Eigen::Matrix3d A = so3LeftJacobianInverse(phi);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d w = Eigen::Vector3d::Unit(k);
      const Eigen::Vector3d fd =
          (rotationLog(expSo3(h * w) * expSo3(phi)) - rotationLog(expSo3(-h * w) * expSo3(phi))) /
          (2 * h);
      EXPECT_LT((A * w - fd).norm(), 1e-6) << "angle " << angle << " axis " << k;
    }
  }
}

TEST(RefineResidual, ZeroAtTargetAndJacobianMatchesFiniteDifferences) {
  const auto model = fetchModel();
  const robot::ArmChain chain(*model);
  std::mt19937_64 rng(13);
  const double w = 0.5, h = 1e-6;
  for (int k = 0; k < 40; ++k) {
    const Eigen::VectorXd q_target = randomConfiguration(*model, rng);
    const Eigen::Isometry3d target = robot::tipPose(*model, q_target);
    Eigen::Matrix<double, 6, 1> r;
    refineResidual(chain, target, w, q_target, r);
    EXPECT_LT(r.norm(), 1e-12);

    // A point away from the target (rotation error up to ~1 rad) for the Jacobian.
    Eigen::VectorXd q = q_target;
    std::uniform_real_distribution<double> d(-0.3, 0.3);
    for (int i = 0; i < 7; ++i) q[i] += d(rng);
    Eigen::Matrix<double, 6, Eigen::Dynamic> J;
    refineResidual(chain, target, w, q, r, &J);
    for (int i = 0; i < 7; ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      Eigen::Matrix<double, 6, 1> rp, rm;
      refineResidual(chain, target, w, qp, rp);
      refineResidual(chain, target, w, qm, rm);
      const Eigen::Matrix<double, 6, 1> fd = (rp - rm) / (2 * h);
      EXPECT_LT((J.col(i) - fd).norm(), 1e-6) << "sample " << k << " joint " << i;
    }
  }
}

// The must-show: from seeds in the target's database voxel, refinement converges below
// 1e-6 m / 1e-5 rad for at least 95% of random reachable targets. Coarse database for speed.
TEST(RefineIk, ConvergesFromVoxelSeedsForRandomReachableTargets) {
  const auto model = fetchModel();
  reach::DbBuildOptions build;
  build.joint_step = 0.5;
  build.voxels.xyz_resolution = 0.15;
  build.voxels.rpy_resolution = 0.4;
  const auto db = reach::ReachabilityDb::build(model, build);
  const ik::DbIkQuery query(db);
  const robot::ArmChain chain(*model);
  RefineOptions options;  // defaults: 1e-6 m, 1e-5 rad

  std::mt19937_64 rng(2024);
  const int targets = 200, seeds_per_target = 10;
  int nonempty = 0, first_ok = 0, any_ok = 0, seeds_tried = 0, seeds_ok = 0;
  for (int t = 0; t < targets; ++t) {
    const Eigen::Isometry3d target = robot::tipPose(*model, randomConfiguration(*model, rng));
    int tried = 0;
    bool first = false, any = false;
    query.forEachCandidate(target, [&](const Eigen::VectorXd& seed, std::uint32_t) {
      const RefineResult res = refineIk(chain, target, seed, options);
      if (res.converged()) {
        double pos, ori;
        tipErrors(*model, target, res.q, pos, ori);  // check with the model's FK
        EXPECT_LE(pos, 1e-6);
        EXPECT_LE(ori, 1e-5);
        EXPECT_NEAR(pos, res.position_error, 1e-12);
        expectWithinLimits(*model, res.q);
      }
      if (tried == 0) first = res.converged();
      any = any || res.converged();
      seeds_ok += res.converged();
      ++seeds_tried;
      return ++tried >= seeds_per_target;
    });
    nonempty += tried > 0;
    first_ok += first;
    any_ok += any;
  }
  std::printf(
      "coarse db (0.5 rad, 0.15 m, 0.4 rad): %llu poses, %llu voxels\n"
      "targets %d, with a non-empty voxel %d; of these converged from the first seed %d (%.1f%%), "
      "from one of the first %d seeds %d (%.1f%%); per seed %d / %d (%.1f%%)\n",
      static_cast<unsigned long long>(db->poseCount()),
      static_cast<unsigned long long>(db->voxelCount()), targets, nonempty, first_ok,
      100.0 * first_ok / nonempty, seeds_per_target, any_ok, 100.0 * any_ok / nonempty, seeds_ok,
      seeds_tried, 100.0 * seeds_ok / seeds_tried);
  // Targets whose voxel the coarse grid leaves empty have no seed at all (a database property).
  EXPECT_GE(nonempty, 0.9 * targets);
  EXPECT_GE(first_ok, 0.95 * nonempty);
  EXPECT_GE(any_ok, 0.95 * targets);
  EXPECT_GE(seeds_ok, 0.95 * seeds_tried);
}

TEST(RefineIk, RespectsJointLimits) {
  // Target reached by a configuration with elbow_flex beyond its upper limit; the seed is that
  // configuration clamped. Unbounded LM would walk straight to it; the bounded solve must not leave
  // the limits, whatever its status.
  const auto model = fetchModel();
  std::mt19937_64 rng(17);
  for (int k = 0; k < 20; ++k) {
    Eigen::VectorXd q_out = randomConfiguration(*model, rng);
    q_out[3] = model->armUpper()[3] + 0.3;
    const Eigen::Isometry3d target = robot::tipPose(*model, q_out);
    Eigen::VectorXd seed = q_out;
    seed[3] = model->armUpper()[3];
    for (bool retry : {false, true}) {
      RefineOptions options;
      options.limit_retry = retry;
      const RefineResult res = refineIk(*model, target, seed, options);
      ASSERT_NE(res.status, RefineStatus::kInvalidInput);
      expectWithinLimits(*model, res.q);
      double pos, ori;
      tipErrors(*model, target, res.q, pos, ori);
      EXPECT_NEAR(pos, res.position_error, 1e-12);
      if (res.converged()) {
        EXPECT_LE(pos, 1e-6);
        EXPECT_LE(ori, 1e-5);
      }
      // One bounded solve; with the retry, three solves unless the first converged.
      if (!retry)
        EXPECT_EQ(res.solves, 1);
      else
        EXPECT_TRUE(res.solves == 3 || (res.solves == 1 && res.converged())) << res.solves;
    }
  }
}

TEST(RefineIk, WrapsContinuousJointsAndClampsSeed) {
  const auto model = fetchModel();
  std::mt19937_64 rng(19);
  const Eigen::VectorXd q_target = randomConfiguration(*model, rng);
  const Eigen::Isometry3d target = robot::tipPose(*model, q_target);
  Eigen::VectorXd seed = q_target;
  seed[2] += 6 * M_PI;  // upperarm_roll, continuous: same pose
  seed[4] -= 4 * M_PI;  // forearm_roll
  const RefineResult res = refineIk(*model, target, seed);
  ASSERT_TRUE(res.converged()) << res.message;
  expectWithinLimits(*model, res.q);
  EXPECT_LE(res.iterations, 1);  // the seed already is a solution
  for (int i = 0; i < 7; ++i)
    EXPECT_NEAR(std::remainder(res.q[i] - q_target[i], 2 * M_PI), 0, 1e-6);

  // A bounded joint outside its limits in the seed is clamped in first.
  Eigen::VectorXd bad = q_target;
  bad[0] = model->armUpper()[0] + 1.0;
  const RefineResult res2 = refineIk(*model, target, bad);
  EXPECT_NE(res2.status, RefineStatus::kInvalidInput);
  expectWithinLimits(*model, res2.q);
}

TEST(RefineIk, InvalidInput) {
  const auto model = fetchModel();
  const Eigen::Isometry3d target = robot::tipPose(*model, Eigen::VectorXd::Zero(7));
  RefineResult r = refineIk(*model, target, Eigen::VectorXd::Zero(6));
  EXPECT_EQ(r.status, RefineStatus::kInvalidInput);
  EXPECT_NE(r.message.find("6 values"), std::string::npos) << r.message;
  Eigen::VectorXd nan = Eigen::VectorXd::Zero(7);
  nan[3] = std::nan("");
  EXPECT_EQ(refineIk(*model, target, nan).status, RefineStatus::kInvalidInput);
  Eigen::Isometry3d bad_target = target;
  bad_target.translation().x() = std::numeric_limits<double>::infinity();
  EXPECT_EQ(refineIk(*model, bad_target, Eigen::VectorXd::Zero(7)).status,
            RefineStatus::kInvalidInput);

  RefineOptions o;
  EXPECT_EQ(o.validate(), "");
  o.orientation_weight = 0.0;
  EXPECT_NE(o.validate().find("orientation_weight"), std::string::npos);
  EXPECT_THROW(refineIk(*model, target, Eigen::VectorXd::Zero(7), o), InputError);
  o = RefineOptions{};
  o.max_iterations = 0;
  EXPECT_NE(o.validate().find("max_iterations"), std::string::npos);
  o = RefineOptions{};
  o.limit_penalty_weight = -1;
  EXPECT_NE(o.validate().find("limit_penalty_weight"), std::string::npos);
  o = RefineOptions{};
  o.position_tolerance = -1;
  EXPECT_NE(o.validate().find("position_tolerance"), std::string::npos);
}

TEST(RefineIk, UnreachableTargetIsNotConverged) {
  const auto model = fetchModel();
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() << 3.0, 0.0, 0.8;  // the arm reaches about 1.1 m
  const RefineResult r = refineIk(*model, far, Eigen::VectorXd::Zero(7));
  EXPECT_EQ(r.status, RefineStatus::kNotConverged);
  EXPECT_GT(r.position_error, 1.5);
  expectWithinLimits(*model, r.q);
}

}  // namespace
}  // namespace baseplan::ik
