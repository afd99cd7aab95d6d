// Union of grasp sets over several captures of one bin (the paper's G = G1 u ... u G4).
#include <gtest/gtest.h>

#include <cmath>

#include "baseplan/common/error.h"
#include "baseplan/perception/graspability.h"
#include "graspability_scenes.h"

using namespace baseplan::perception;

namespace {
ImageGrasp at(const Eigen::Vector3d& p, double theta, double score) {
  ImageGrasp g;
  g.theta = theta;
  g.score = score;
  g.opening_width = 0.05;
  g.X_CameraGrasp = Eigen::Translation3d(p) * Eigen::Isometry3d::Identity();
  g.X_CameraGrasp.linear() =
      graspPoseInCamera(baseplan::test::vgaCamera(), 0, 0, theta, 1).linear();
  return g;
}
}  // namespace

TEST(GraspUnion, MergesNearDuplicatesKeepsTheBestAndTransformsToTheTray) {
  const Eigen::Isometry3d X_TC1 =
      Eigen::Translation3d(0.1, 0, 0.7) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());
  const Eigen::Isometry3d X_TC2 = Eigen::Translation3d(0.0, 0.05, 0.7) *
                                  Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()) *
                                  Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ());
  GraspCapture c1{{at({0.0, 0.0, 0.65}, 0.0, 0.6), at({0.05, 0.0, 0.65}, 0.0, 0.9)}, X_TC1};
  // In capture 2: the first grasp of capture 1 seen again 2 mm off and with the fingers swapped
  // (theta + pi), with a better score; and a new grasp.
  const Eigen::Vector3d p_T =
      X_TC1 * Eigen::Vector3d(0.0, 0.0, 0.65) + Eigen::Vector3d(0.002, 0, 0);
  const Eigen::Vector3d p_C2 = X_TC2.inverse() * p_T;
  // Closing axis of c1's grasp in the tray: X_TC1 (1, 0, 0); in camera 2, its angle:
  const Eigen::Vector3d axis_C2 =
      X_TC2.linear().transpose() * X_TC1.linear() * Eigen::Vector3d::UnitX();
  const double theta2 = std::atan2(axis_C2.y(), axis_C2.x()) + M_PI;
  GraspCapture c2{{at(p_C2, theta2, 0.8), at({0.0, 0.1, 0.66}, 1.0, 0.7)}, X_TC2};
  const baseplan::grasp::GraspSet set = uniteGraspSets({c1, c2}, "bin_A");
  EXPECT_EQ(set.object_id, "bin_A");
  ASSERT_EQ(set.grasps.size(), 3u);
  // Captures in order, grasps by score: c1's 0.9 first, then c1's 0.6 (replaced by c2's 0.8), c2's
  // new.
  EXPECT_NEAR(set.grasps[0].score, 0.9, 1e-12);
  EXPECT_NEAR(set.grasps[1].score, 0.8, 1e-12);
  EXPECT_NEAR(set.grasps[2].score, 0.7, 1e-12);
  EXPECT_TRUE(set.grasps[1].X_ObjectGrasp.translation().isApprox(p_T, 1e-9));
  const Eigen::Vector3d p0 = X_TC1 * Eigen::Vector3d(0.05, 0, 0.65);
  EXPECT_TRUE(set.grasps[0].X_ObjectGrasp.translation().isApprox(p0, 1e-9));
  // Approach in the tray frame: straight down (camera z = tray -z).
  EXPECT_NEAR(set.grasps[0].X_ObjectGrasp.linear().col(0).z(), -1.0, 1e-9);
  // Tighter position tolerance: nothing merges.
  GraspUnionOptions tight;
  tight.position_tolerance = 0.001;
  EXPECT_EQ(uniteGraspSets({c1, c2}, "bin_A", tight).grasps.size(), 4u);
  GraspUnionOptions bad;
  bad.angle_tolerance = -1;
  EXPECT_THROW(uniteGraspSets({c1}, "x", bad), baseplan::InputError);
}

TEST(GraspUnion, TwoCapturesOfOneSceneShareTheirGrasps) {
  // The same pile seen from two camera positions 1 cm apart: the union is smaller than the sum.
  test::TrayScene s;
  PileOptions pile;
  pile.seed = 5;
  addRandomPile(s.scene, Eigen::Isometry3d::Identity(), s.tray, pile);
  GraspabilityOptions o;
  o.roi_mask = s.innerFloorMask();
  std::vector<GraspCapture> captures;
  for (double dx : {0.0, 0.01}) {
    s.X_WorldCamera = lookAt({dx, 0, 0.7}, {dx, 0, 0}, Eigen::Vector3d::UnitX());
    const GraspabilityResult r = evaluateGraspability(s.render().depth, s.K, o);
    ASSERT_GT(r.grasps.size(), 0u);
    captures.push_back({r.grasps, s.X_WorldCamera});
  }
  const size_t n1 = captures[0].grasps.size(), n2 = captures[1].grasps.size();
  GraspUnionOptions u;
  u.position_tolerance = 0.006;
  const auto set = uniteGraspSets(captures, "pile", u);
  std::printf("capture grasps %zu + %zu, union %zu\n", n1, n2, set.grasps.size());
  EXPECT_LT(set.grasps.size(), n1 + n2);
  EXPECT_GE(set.grasps.size(), std::max(n1, n2));
  // Uniting a capture with itself changes nothing.
  EXPECT_EQ(uniteGraspSets({captures[0], captures[0]}, "pile", u).grasps.size(),
            uniteGraspSets({captures[0]}, "pile", u).grasps.size());
}
