// Model-based cuboid grasps: frames, widths and order derived by hand.
#include <gtest/gtest.h>

#include "baseplan/common/error.h"
#include "baseplan/grasp/cuboid_grasps.h"

namespace baseplan::grasp {
namespace {

void expectRotation(const Eigen::Matrix3d& R) {
  EXPECT_TRUE((R.transpose() * R).isIdentity(1e-12));
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
}

TEST(CuboidGrasps, TopDownAcrossTheNarrowSideFirst) {
  CuboidGraspOptions o;  // clearance 0.01, depth 0.02, opening 0.1
  o.yaw_count = 2;
  const GraspSet set = cuboidGrasps("box", {0.04, 0.06, 0.05}, o);
  ASSERT_EQ(set.grasps.size(), 4u);  // 2 closing axes x 2 yaws
  EXPECT_EQ(set.object_id, "box");
  for (int i = 0; i < 4; ++i) {
    const Grasp& g = set.grasps[i];
    expectRotation(g.X_ObjectGrasp.linear());
    // Approach straight down, fingertips 0.02 below the top face (0.025 - 0.02).
    EXPECT_TRUE(g.X_ObjectGrasp.linear().col(0).isApprox(-Eigen::Vector3d::UnitZ()));
    EXPECT_TRUE(g.X_ObjectGrasp.translation().isApprox(Eigen::Vector3d(0, 0, 0.005)));
  }
  // First two close across x (0.04 + 2 * 0.01 = 0.06), then across y (0.08).
  EXPECT_NEAR(set.grasps[0].opening_width, 0.06, 1e-12);
  EXPECT_NEAR(set.grasps[1].opening_width, 0.06, 1e-12);
  EXPECT_NEAR(set.grasps[2].opening_width, 0.08, 1e-12);
  EXPECT_NEAR(std::abs(set.grasps[0].X_ObjectGrasp.linear().col(1).x()), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(set.grasps[2].X_ObjectGrasp.linear().col(1).y()), 1.0, 1e-12);
  // The two yaws are pi apart about the approach axis.
  EXPECT_TRUE(set.grasps[0].X_ObjectGrasp.linear().col(1).isApprox(
      -set.grasps[1].X_ObjectGrasp.linear().col(1)));
  // Open finger pads (at +-w/2 along the closing axis) clear the faces by the clearance.
  for (const Grasp& g : set.grasps)
    for (double side : {-1.0, 1.0}) {
      const Eigen::Vector3d pad =
          g.X_ObjectGrasp * Eigen::Vector3d(0, side * 0.5 * g.opening_width, 0);
      const double half = std::abs(pad.x()) > 1e-9 ? 0.02 : 0.03;
      EXPECT_NEAR(std::max(std::abs(pad.x()), std::abs(pad.y())), half + 0.01, 1e-12);
    }
}

TEST(CuboidGrasps, OnlySidesThatFitAndMaxGrasps) {
  CuboidGraspOptions o;
  // 0.09 + 0.02 > 0.1: only the 0.05 side fits.
  EXPECT_EQ(cuboidGrasps("b", {0.09, 0.05, 0.05}, o).grasps.size(), 1u);
  EXPECT_TRUE(cuboidGrasps("b", {0.2, 0.2, 0.05}, o).grasps.empty());
  o.yaw_count = 2;
  o.max_grasps = 1;
  EXPECT_EQ(cuboidGrasps("b", {0.04, 0.06, 0.05}, o).grasps.size(), 1u);
}

TEST(CuboidGrasps, SideGrasps) {
  CuboidGraspOptions o;
  o.top_down = false;
  o.side = true;
  const GraspSet set = cuboidGrasps("b", {0.04, 0.06, 0.05}, o);
  // Along +-x closing across y (0.06 fits) and along +-y closing across x (0.04 fits).
  ASSERT_EQ(set.grasps.size(), 4u);
  // Narrower closing first: along +-y closing across x (w = 0.06).
  EXPECT_NEAR(set.grasps[0].opening_width, 0.06, 1e-12);
  const Eigen::Isometry3d& X = set.grasps[0].X_ObjectGrasp;
  expectRotation(X.linear());
  EXPECT_NEAR(std::abs(X.linear().col(0).y()), 1.0, 1e-12);
  // Fingertips 0.02 past the near face at y = -+0.03: |y| = 0.01, on the approach side.
  EXPECT_NEAR(std::abs(X.translation().y()), 0.01, 1e-12);
  EXPECT_LT(X.translation().y() * X.linear().col(0).y(), 0.0);
}

TEST(CuboidGrasps, BadInput) {
  EXPECT_THROW(cuboidGrasps("b", {0.04, -0.06, 0.05}), InputError);
  CuboidGraspOptions o;
  o.yaw_count = 3;
  EXPECT_THROW(cuboidGrasps("b", {0.04, 0.06, 0.05}, o), InputError);
}

}  // namespace
}  // namespace baseplan::grasp
