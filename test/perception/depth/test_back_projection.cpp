// Back-projection of real depth: PCL's 16-bit TIFF with fx = fy = 525, cx = 320, cy = 240
// reproduces PCL's own PCD of the same frame point for point; and the camera-pose transform.
#include <gtest/gtest.h>

#include <pcl/io/pcd_io.h>

#include <cmath>

#include "baseplan/perception/depth_io.h"
#include "baseplan/perception/depth_renderer.h"
#include "baseplan/perception/point_cloud.h"
#include "depth/point_cloud_pcl.h"
#include "test_utils/test_camera.h"
#include "test_utils/test_paths.h"

using namespace baseplan::perception;

TEST(BackProjection, RealTiffReproducesPclCloudPointByPoint) {
  BASEPLAN_REQUIRE_SHARED_DATA(tiff, "depth/pcl_frame_20121214T142255.814212_depth.tiff");
  BASEPLAN_REQUIRE_SHARED_DATA(pcd, "pointclouds/frame_20121214T142255.814212.pcd");
  const CameraIntrinsics K = baseplan::test::pclFrameCamera();
  const cv::Mat depth = loadDepth(tiff, K);  // 16-bit millimetres -> metres
  const pcl::PointCloud<pcl::PointXYZ> cloud = depthToCloud(depth, K);
  pcl::PointCloud<pcl::PointXYZRGBA> ref;
  ASSERT_EQ(pcl::io::loadPCDFile(pcd, ref), 0);
  ASSERT_EQ(ref.width, 640u);
  ASSERT_EQ(ref.height, 480u);
  const std::vector<Eigen::Vector3f> plain = backProjectDepth(depth, K);
  int valid = 0, nan_mismatch = 0;
  double max_err = 0, max_plain_diff = 0;
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u) {
      const auto& p = cloud.at(u, v);
      const auto& q = ref.at(u, v);
      if (std::isnan(p.z) != std::isnan(q.z)) ++nan_mismatch;
      if (std::isnan(p.z) || std::isnan(q.z)) continue;
      ++valid;
      max_err = std::max({max_err, double(std::abs(p.x - q.x)), double(std::abs(p.y - q.y)),
                          double(std::abs(p.z - q.z))});
      const Eigen::Vector3f& r = plain[v * 640 + u];
      max_plain_diff =
          std::max(max_plain_diff, double((r - Eigen::Vector3f(p.x, p.y, p.z)).norm()));
    }
  std::cout << "back-projection vs PCD: " << valid << " valid points, max |error| = " << max_err
            << " m\n";
  EXPECT_EQ(nan_mismatch, 0);
  EXPECT_EQ(valid, 271575);  // README
  // Tolerance: 1 micrometre (float rounding of x = (u - cx) z / fx at z <= 1.7 m is ~1e-7 m).
  EXPECT_LE(max_err, 1e-6);
  EXPECT_EQ(max_plain_diff, 0.0);
  EXPECT_FALSE(cloud.is_dense);
}

TEST(BackProjection, TransformByCameraPose) {
  const CameraIntrinsics K = baseplan::test::centredCamera(64, 48, 50);
  RenderScene scene;
  addTable(scene, Eigen::Isometry3d::Identity(), {8, 8});
  const Eigen::Isometry3d X_WC = lookAt({0.3, -0.4, 0.8}, {0, 0, 0});
  cv::Mat depth = renderDepth(scene, K, X_WC).depth;
  depth.at<float>(3, 4) = std::numeric_limits<float>::quiet_NaN();
  // Every point of the table top in the world frame lies at z = 0 (an independent property).
  const std::vector<Eigen::Vector3f> pts = backProjectDepth(depth, K, X_WC);
  ASSERT_EQ(pts.size(), 64u * 48u);
  EXPECT_TRUE(std::isnan(pts[3 * 64 + 4].z()));
  int n = 0;
  for (const auto& p : pts)
    if (std::isfinite(p.z())) {
      EXPECT_NEAR(p.z(), 0.0, 1e-6);
      ++n;
    }
  EXPECT_EQ(n, 64 * 48 - 1);
  EXPECT_EQ(backProjectValidDepth(depth, K, X_WC).size(), size_t(n));
  const auto cloud_W = transformCloud(depthToCloud(depth, K), X_WC);
  EXPECT_EQ(cloud_W.width, 64u);
  for (int i = 0; i < 64 * 48; ++i) {
    if (!std::isfinite(pts[i].z())) {
      EXPECT_TRUE(std::isnan(cloud_W.points[i].z));
      continue;
    }
    EXPECT_NEAR((cloud_W.points[i].getVector3fMap() - pts[i]).norm(), 0.0, 1e-6);
  }
}
