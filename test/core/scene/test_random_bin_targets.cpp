// Grouping a random bin's grasps into targets: hand-built grasp sets with known groups.

#include <gtest/gtest.h>

#include "baseplan/common/error.h"
#include "baseplan/scene/random_bin_targets.h"

namespace baseplan::scene {
namespace {

grasp::Grasp graspAt(double x, double y, double z, double score, double yaw = 0.0) {
  grasp::Grasp g;
  g.X_ObjectGrasp =
      Eigen::Translation3d(x, y, z) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  g.score = score;
  g.opening_width = 0.05;
  return g;
}

TEST(RandomBinTargets, GroupsGraspsByCellAndKeepsTheirTrayPoses) {
  grasp::GraspSet in;
  in.object_id = "bin";
  // Cell (0, 0) of 0.06 m: three grasps; cell (-1, 0): one; cell (2, -1): two.
  in.grasps = {graspAt(0.01, 0.01, 0.03, 0.5),  graspAt(0.05, 0.02, 0.05, 0.9, 1.0),
               graspAt(0.03, 0.05, 0.04, 0.7),  graspAt(-0.02, 0.03, 0.02, 0.6),
               graspAt(0.13, -0.01, 0.03, 0.8), graspAt(0.17, -0.05, 0.03, 0.4)};
  RandomBinTargetOptions options;
  options.max_grasps_per_group = 2;
  const RandomBinTargets t = randomBinTargets(in, "bin/", options);
  ASSERT_EQ(t.objects.size(), 3u);
  ASSERT_EQ(t.grasps.size(), 3u);
  // std::map order: (-1, 0), (0, 0), (2, -1).
  EXPECT_EQ(t.objects[0].id, "bin/g-1_0");
  EXPECT_EQ(t.objects[1].id, "bin/g0_0");
  EXPECT_EQ(t.objects[2].id, "bin/g2_-1");
  for (const auto& o : t.objects) EXPECT_FALSE(o.solid);
  // Cell (0, 0) keeps its best two grasps (0.9, 0.7); the object sits at their mean position.
  ASSERT_EQ(t.grasps[1].grasps.size(), 2u);
  EXPECT_DOUBLE_EQ(t.grasps[1].grasps[0].score, 0.9);
  EXPECT_DOUBLE_EQ(t.grasps[1].grasps[1].score, 0.7);
  EXPECT_TRUE(
      t.objects[1].X_TrayObject.translation().isApprox(Eigen::Vector3d(0.04, 0.035, 0.045)));
  // X_TrayObject * X_ObjectGrasp reproduces the tray-frame grasp.
  const Eigen::Isometry3d X_TrayGrasp =
      t.objects[1].X_TrayObject * t.grasps[1].grasps[0].X_ObjectGrasp;
  EXPECT_TRUE(X_TrayGrasp.isApprox(in.grasps[1].X_ObjectGrasp, 1e-12));
  EXPECT_EQ(t.grasps[1].object_id, t.objects[1].id);
}

TEST(RandomBinTargets, EmptyInputGivesNoTargetsAndBadOptionsThrow) {
  EXPECT_TRUE(randomBinTargets(grasp::GraspSet{}, "x/").objects.empty());
  RandomBinTargetOptions bad;
  bad.group_size = 0;
  EXPECT_THROW(randomBinTargets(grasp::GraspSet{}, "x/", bad), InputError);
}

}  // namespace
}  // namespace baseplan::scene
