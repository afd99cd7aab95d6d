// Fast graspability on the three real PhoXi bin images (../shared/data/depth, Dex-Net / GQ-CNN
// examples) with a 0.05 m opening: the bin interior is found from heights, every grasp lies inside
// it, and no finger lands on the rim or on anything above the fingertips.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "baseplan/common/error.h"
#include "baseplan/perception/autolab_calib.h"
#include "baseplan/perception/bin_interior.h"
#include "baseplan/perception/depth_io.h"
#include "baseplan/perception/graspability.h"
#include "baseplan/perception/graspability_overlay.h"
#include "test_utils/test_paths.h"

using namespace baseplan::perception;

class PhoxiBin : public ::testing::TestWithParam<const char*> {};

TEST_P(PhoxiBin, GraspsInsideTheBinAndNoFingerOnTheRim) {
  BASEPLAN_REQUIRE_SHARED_DATA(depth_path, std::string("depth/") + GetParam() + ".npy");
  BASEPLAN_REQUIRE_SHARED_DATA(intr_path, "depth/phoxi.intr");
  BASEPLAN_REQUIRE_SHARED_DATA(tf_path, "depth/phoxi_to_world.tf");
  const CameraIntrinsics K = loadAutolabIntrinsics(intr_path);
  ASSERT_EQ(K.width, 516);
  ASSERT_EQ(K.height, 386);
  const cv::Mat depth = loadDepth(depth_path, K);
  const Eigen::Isometry3d X_WorldCamera = loadAutolabTransform(tf_path);

  const BinInterior bin = findBinInterior(depth, K, X_WorldCamera);
  ASSERT_EQ(bin.status, BinInterior::Status::Ok) << bin.message;
  // The dataset's README (measured independently): floor about -0.006 m, rim about 0.14 m.
  EXPECT_NEAR(bin.floor_height, -0.006, 0.01);
  EXPECT_NEAR(bin.rim_height, 0.14, 0.01);
  // The bin fills a large part of the image but not all of it.
  EXPECT_GT(bin.area, depth.total() / 3);
  EXPECT_LT(bin.area, depth.total() * 3 / 4);
  // The rim is seen (the high band of the walls), outside the interior by construction.
  EXPECT_GT(cv::countNonZero(bin.rim), 1000);

  GraspabilityOptions o;
  o.hand.opening_width = 0.05;
  o.level_step = 0.02;  // 5 levels over the top 10 cm of the heap (it is about 0.10 m high)
  o.roi_mask = bin.objects;
  const GraspabilityResult r = evaluateGraspability(depth, K, o);
  ASSERT_EQ(r.status, GraspabilityResult::Status::Ok) << r.message;
  int fingers_on_rim = 0, centres_outside = 0, fingers_above_tips = 0;
  double max_height = -1, min_height = 1;
  for (const auto& g : r.grasps) {
    const cv::Point c(static_cast<int>(g.u), static_cast<int>(g.v));
    centres_outside += bin.mask.at<uint8_t>(c) == 0;
    const double h = (X_WorldCamera * g.X_CameraGrasp).translation().z();
    max_height = std::max(max_height, h);
    min_height = std::min(min_height, h);
    for (const auto& p : fingerPixels(g, r, o.hand)) {
      if (p.x < 0 || p.y < 0 || p.x >= depth.cols || p.y >= depth.rows) continue;
      fingers_on_rim += bin.rim.at<uint8_t>(p) != 0;
      const float z = depth.at<float>(p);
      fingers_above_tips += std::isfinite(z) && z < g.cut_depth + o.hand.insertion_depth - 1e-4;
    }
  }
  std::printf(
      "%s: %zu grasps, bin interior %d px, rim %.3f m, floor %.3f m, grasp heights %.3f..%.3f m\n",
      GetParam(), r.grasps.size(), bin.area, bin.rim_height, bin.floor_height, min_height,
      max_height);
  EXPECT_GE(r.grasps.size(), 1u);
  EXPECT_EQ(centres_outside, 0);
  EXPECT_EQ(fingers_on_rim, 0);
  EXPECT_EQ(fingers_above_tips, 0);
  // Grasp origins (fingertips) lie between the bin floor and the rim.
  EXPECT_GT(min_height, bin.floor_height - 0.005);
  EXPECT_LT(max_height, bin.rim_height);
}

INSTANTIATE_TEST_SUITE_P(Real, PhoxiBin,
                         ::testing::Values("gqcnn_phoxi_dexnet4_depth_0",
                                           "gqcnn_phoxi_dexnet4_depth_3",
                                           "gqcnn_phoxi_fcgqcnn_depth_1"));

TEST(AutolabCalib, MissingFilesThrow) {
  EXPECT_THROW(loadAutolabIntrinsics("/nonexistent/phoxi.intr"), baseplan::InputError);
  EXPECT_THROW(loadAutolabTransform("/nonexistent/phoxi.tf"), baseplan::InputError);
}
