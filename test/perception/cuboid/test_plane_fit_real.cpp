// Plane and cuboid fitting on PCL's real clouds: the table plane of table_scene_mug_stereo_textured
// against PCL's tutorial coefficients, and the box beside the laptop in the Kinect frame.
#include <gtest/gtest.h>

#include <pcl/io/pcd_io.h>

#include <cmath>

#include "baseplan/perception/cuboid_fit.h"
#include "baseplan/perception/depth_io.h"
#include "baseplan/perception/plane_fit.h"
#include "test_utils/test_camera.h"
#include "test_utils/test_paths.h"

using namespace baseplan::perception;

TEST(PlaneFitReal, TableSceneMatchesPclTutorialCoefficients) {
  BASEPLAN_REQUIRE_SHARED_DATA(path, "pointclouds/table_scene_mug_stereo_textured.pcd");
  pcl::PointCloud<pcl::PointXYZRGBA> cloud;
  ASSERT_EQ(pcl::io::loadPCDFile(path, cloud), 0);
  // The tutorial's pass-through: z in [0, 1.5] m (139897 points).
  std::vector<Eigen::Vector3f> pts;
  for (const auto& p : cloud.points)
    if (std::isfinite(p.z) && p.z >= 0 && p.z <= 1.5) pts.emplace_back(p.x, p.y, p.z);
  EXPECT_EQ(pts.size(), 139897u);
  PlaneFitOptions opt;
  opt.distance_threshold = 0.03;  // the tutorial's threshold
  const PlaneFitResult plane = fitPlane(pts, opt);
  ASSERT_TRUE(plane.found) << plane.message;
  Eigen::Vector4d ref(-0.0161854, 0.837724, 0.545855, -0.528787);
  ref /= ref.head<3>().norm();
  Eigen::Vector4d got = plane.coefficients;
  if (got.head<3>().dot(ref.head<3>()) < 0) got = -got;  // sign-normalise
  const double angle_deg = std::acos(std::min(1.0, got.head<3>().dot(ref.head<3>()))) * 180 / M_PI;
  std::cout << "table plane: (" << got.transpose() << "), " << plane.inliers.size()
            << " inliers; angle to PCL " << angle_deg << " deg, offset difference "
            << std::abs(got[3] - ref[3]) * 1000 << " mm\n";
  EXPECT_LE(angle_deg, 1.0);
  EXPECT_LE(std::abs(got[3] - ref[3]), 0.005);
}

TEST(CuboidFitReal, BoxBesideLaptop) {
  BASEPLAN_REQUIRE_SHARED_DATA(tiff, "depth/pcl_frame_20121214T142255.814212_depth.tiff");
  const CameraIntrinsics K = baseplan::test::pclFrameCamera();
  const cv::Mat depth = loadDepth(tiff, K);
  CuboidFitOptions opt;
  opt.floor_threshold = 0.01;  // Kinect noise at 1-1.7 m
  opt.min_object_height = 0.02;
  opt.min_segment_pixels = 1500;
  Eigen::Isometry3d X_FloorCamera;
  const CuboidFitResult r =
      fitCuboidsOnDominantPlane(depth, K, {4.0, 4.0}, 0.02, opt, &X_FloorCamera);
  ASSERT_EQ(r.status, CuboidFitStatus::kOk) << r.message;
  const Eigen::Isometry3d X_CameraFloor = X_FloorCamera.inverse();
  const Eigen::Vector3d n_C = X_CameraFloor.linear().col(2);
  std::cout << "floor plane (camera frame): n = (" << n_C.transpose()
            << "), d = " << -n_C.dot(X_CameraFloor.translation()) << "; " << r.message << "\n";
  // The box is seen at about u 375-505, v 178-315 (README): pick the fit whose top centre projects
  // there.
  const FittedCuboid* box = nullptr;
  for (const auto& c : r.cuboids) {
    const Eigen::Vector3d top_F = c.X_TrayBox * Eigen::Vector3d(0, 0, c.size.z() / 2);
    const Eigen::Vector2d uv = K.project(X_FloorCamera.inverse() * top_F);
    std::cout << "segment: size " << c.size.transpose() << " m, " << c.point_count
              << " points, rms " << c.rms_residual * 1000 << " mm, image (" << uv.transpose()
              << ")\n";
    if (uv.x() > 375 && uv.x() < 505 && uv.y() > 178 && uv.y() < 315) box = &c;
  }
  ASSERT_NE(box, nullptr);
  std::cout << "real box: " << box->size.x() << " x " << box->size.y() << " x " << box->size.z()
            << " m\n";
  // Loose sanity bounds around the README's rough estimate (0.24 x 0.16 x ~0.095-0.10 m, +-1-2 cm).
  EXPECT_NEAR(box->size.x(), 0.24, 0.03);
  EXPECT_NEAR(box->size.y(), 0.16, 0.03);
  EXPECT_NEAR(box->size.z(), 0.10, 0.02);
}
