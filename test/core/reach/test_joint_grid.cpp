#include <gtest/gtest.h>

#include <random>

#include "baseplan/reach/joint_grid.h"
#include "baseplan/reach/voxel_grid.h"
#include "test_utils/test_paths.h"

namespace baseplan::reach {
namespace {

TEST(JointGrid, PaperStepGivesTheCountsOfTheFloorRule) {
  const auto model =
      robot::RobotModel::fromUrdfFile(test::sourcePath("data/robots/fetch/fetch.urdf"));
  const JointGrid grid = JointGrid::forModel(*model, 0.35);
  // fetch_kinematics.md: floor(range / step) + 1 gives 10, 8, 18, 13, 18, 13, 18 (78.8 million).
  EXPECT_EQ(grid.count, (std::vector<int>{10, 8, 18, 13, 18, 13, 18}));
  EXPECT_EQ(grid.size(), 10ull * 8 * 18 * 13 * 18 * 13 * 18);
  // Bounded joints: samples inside the limits, centred, at exactly the step.
  const Eigen::VectorXd lo = model->armLower(), hi = model->armUpper();
  for (int j = 0; j < grid.dof(); ++j) {
    const double first = grid.value(j, 0), last = grid.value(j, grid.count[j] - 1);
    EXPECT_GE(first, lo[j] - 1e-12);
    EXPECT_LE(last, hi[j] + 1e-12);
    if (!model->armJointIsContinuous(j)) {
      EXPECT_DOUBLE_EQ(grid.step[j], 0.35);
      EXPECT_NEAR(first - lo[j], hi[j] - last, 1e-12);
    } else {
      // Evenly round the circle, without sampling -pi and +pi twice.
      EXPECT_NEAR(grid.step[j] * grid.count[j], 2 * M_PI, 1e-12);
      EXPECT_LE(grid.step[j], 0.35);
    }
  }
}

TEST(JointGrid, EncodeDecodeRoundTrip) {
  const auto model =
      robot::RobotModel::fromUrdfFile(test::sourcePath("data/robots/fetch/fetch.urdf"));
  const JointGrid grid = JointGrid::forModel(*model, 0.35);
  std::mt19937 rng(5);
  std::uniform_int_distribution<std::uint64_t> pick(0, grid.size() - 1);
  for (int i = 0; i < 1000; ++i) {
    const auto index = static_cast<ConfigIndex>(pick(rng));
    const std::vector<int> s = grid.samples(index);
    EXPECT_EQ(grid.encode(s), index);
    const Eigen::VectorXd q = grid.decode(index);
    for (int j = 0; j < grid.dof(); ++j) EXPECT_DOUBLE_EQ(q[j], grid.value(j, s[j]));
  }
  // The last joint is the least significant digit.
  EXPECT_EQ(grid.samples(1).back(), 1);
  EXPECT_EQ(grid.samples(static_cast<ConfigIndex>(grid.count.back())).back(), 0);
}

TEST(VoxelGrid, PackUnpackAndBoundaries) {
  VoxelGrid voxels;
  voxels.binning_rpy.setZero();  // bin the tip frame itself
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> c(-400, 400);
  for (int i = 0; i < 1000; ++i) {
    VoxelCoords v;
    for (int& x : v.c) x = c(rng);
    EXPECT_EQ(VoxelGrid::unpack(VoxelGrid::pack(v)), v);
  }
  // The paper's query pose: 0.6 / 0.1 lands in voxel 6 despite rounding (5.999...).
  const VoxelCoords v = voxels.coordsOf(Pose6{0.6, 0, 0.8, 0, 0.5, 0.5});
  EXPECT_EQ(v.c, (std::array<int, 6>{6, 0, 8, 0, 1, 1}));
  EXPECT_EQ(voxels.coordsOf(Pose6{-0.05, 0, 0, 0, 0, 0}).c[0], -1);
  // Key order is lexicographic in (x, y, z, roll, pitch, yaw).
  VoxelCoords a{}, b{};
  a.c = {0, 5, 5, 5, 5, 5};
  b.c = {1, -5, -5, -5, -5, -5};
  EXPECT_LT(VoxelGrid::pack(a), VoxelGrid::pack(b));
}

TEST(VoxelGrid, BinningFrameMovesTopDownGraspsAwayFromTheSingularity) {
  const VoxelGrid voxels;  // default binning frame: the tip pitched by -pi/4
  // Top-down: gripper x pointing down (pitch pi/2 in the tip frame, the RPY singularity).
  const Pose6 top_down{0.6, 0.1, 0.8, 0.0, M_PI / 2, 0.3};
  const Pose6 bin = voxels.binningPose(toIsometry(top_down));
  EXPECT_NEAR(bin.pitch, M_PI / 4, 1e-9);
  EXPECT_NEAR(bin.yaw, 0.3, 1e-9);
  EXPECT_NEAR(bin.roll, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(bin.x, 0.6);
  // Horizontal, pointing forward: pitch -pi/4.
  EXPECT_NEAR(voxels.binningPose(toIsometry(Pose6{0.6, 0, 0.8, 0, 0, 0})).pitch, -M_PI / 4, 1e-9);
  // Voxel coordinates are those of the binning pose.
  EXPECT_EQ(voxels.coordsOf(top_down).c[4], voxelCoordinate(M_PI / 4, voxels.rpy_resolution));
  EXPECT_TRUE(voxels.contains(voxels.coordsOf(top_down), top_down));
}

}  // namespace
}  // namespace baseplan::reach
