// RefinedIk: every offered configuration reaches the exact target (within the refinement's
// tolerances), where the plain IK query's candidates are up to a voxel away.

#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "baseplan/common/pose.h"
#include "baseplan/ik/db_ik_query.h"
#include "baseplan/ik/refined_ik.h"
#include "baseplan/robot/kinematics.h"
#include "test_utils/test_paths.h"

namespace baseplan::ik {
namespace {

TEST(RefinedIk, OffersOnlyExactConfigurationsAndFallsBackToFaceNeighbours) {
  const auto model =
      robot::RobotModel::fromUrdfFile(test::sourcePath("data/robots/fetch/fetch.urdf"));
  reach::DbBuildOptions options;
  options.joint_step = 0.6;
  options.voxels.xyz_resolution = 0.2;
  options.voxels.rpy_resolution = 0.5;
  const auto db = reach::ReachabilityDb::build(model, options);
  const auto voxel_query = std::make_shared<const DbIkQuery>(db);
  const auto faces = std::make_shared<const DbIkQuery>(db, DbIkQuery::Voxels::kFaceNeighbours);
  const DbIkQuery& voxel = *voxel_query;
  const RefinedIk refined(voxel_query, model, {}, faces);

  std::mt19937 rng(4);
  const Eigen::VectorXd lo = model->armLower(), hi = model->armUpper();
  int offered = 0, approximate_far = 0, from_fallback = 0;
  for (int trial = 0; trial < 60; ++trial) {
    Eigen::VectorXd q(7);
    for (int j = 0; j < 7; ++j) q[j] = std::uniform_real_distribution<double>(lo[j], hi[j])(rng);
    const Eigen::Isometry3d target = robot::tipPose(*model, q);
    // The plain query's first candidate, for comparison.
    voxel.forEachCandidate(target, [&](const Eigen::VectorXd& c, std::uint32_t) {
      approximate_far +=
          (robot::tipPose(*model, c).translation() - target.translation()).norm() > 0.01;
      return true;
    });
    const bool voxel_empty = !voxel.mayHaveCandidates(target);
    refined.forEachCandidate(target, [&](const Eigen::VectorXd& c, std::uint32_t id) {
      const Eigen::Isometry3d X = robot::tipPose(*model, c);
      EXPECT_LT((X.translation() - target.translation()).norm(), 5e-4);
      EXPECT_LT(rotationDistance(X.linear(), target.linear()), 5e-3);
      EXPECT_EQ(id, ik::kNoConfigId);
      for (int j = 0; j < 7; ++j) {
        EXPECT_GE(c[j], lo[j] - 1e-9);
        EXPECT_LE(c[j], hi[j] + 1e-9);
      }
      ++offered;
      from_fallback += voxel_empty;
      return false;  // see every candidate
    });
  }
  EXPECT_GT(offered, 60);          // several exact solutions per target on average
  EXPECT_GT(approximate_far, 30);  // while raw candidates are centimetres off
  EXPECT_GT(from_fallback, 0) << "no target exercised the face-neighbour fallback";
}

// A solver that knows one configuration and offers it only for the pose it reaches.
class OnePoseSolver final : public ik::IkSolver {
 public:
  OnePoseSolver(const robot::RobotModel& model, Eigen::VectorXd q)
      : q_(std::move(q)), X_(robot::tipPose(model, q_)) {}
  bool forEachCandidate(
      const Eigen::Isometry3d& X,
      const std::function<bool(const Eigen::VectorXd&, std::uint32_t)>& visit) const override {
    if ((X.translation() - X_.translation()).norm() > 1e-6 ||
        rotationDistance(X.linear(), X_.linear()) > 1e-6)
      return false;
    return visit(q_, 7);
  }
  const char* name() const override { return "one_pose"; }

 private:
  Eigen::VectorXd q_;
  Eigen::Isometry3d X_;
};

TEST(RefinedIk, SeedsFromTheTargetTurnedAboutTheWristRoll) {
  // Fetch's wrist roll is continuous about the gripper's x axis through the tip: the configuration
  // of the tip turned by pi about x, with the roll turned back by pi, reaches the target itself.
  const auto model =
      robot::RobotModel::fromUrdfFile(test::sourcePath("data/robots/fetch/fetch.urdf"));
  Eigen::VectorXd q(7);
  q << 0.3, -0.4, 0.5, 1.2, -0.2, 0.9, 0.4;
  const Eigen::Isometry3d turned = robot::tipPose(*model, q);
  const Eigen::Isometry3d target = turned * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());
  const auto inner_solver = std::make_shared<const OnePoseSolver>(*model, q);
  const OnePoseSolver& inner = *inner_solver;
  const RefinedIk refined(inner_solver, model);
  int offered = 0;
  refined.forEachCandidate(target, [&](const Eigen::VectorXd& c, std::uint32_t) {
    const Eigen::Isometry3d X = robot::tipPose(*model, c);
    EXPECT_LT((X.translation() - target.translation()).norm(), 5e-4);
    EXPECT_LT(rotationDistance(X.linear(), target.linear()), 5e-3);
    for (int j = 0; j < 6; ++j) EXPECT_NEAR(c[j], q[j], 1e-3) << j;  // the same posture
    ++offered;
    return true;
  });
  EXPECT_EQ(offered, 1);
  // The inner solver alone has nothing for the target.
  EXPECT_FALSE(
      inner.forEachCandidate(target, [](const Eigen::VectorXd&, std::uint32_t) { return true; }));
}

}  // namespace
}  // namespace baseplan::ik
