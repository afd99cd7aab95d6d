// Plane and cuboid fitting on PCL's real clouds: the table plane of table_scene_mug_stereo_textured
// against PCL's tutorial coefficients, fitPlane against pcl::SACSegmentation (the second method:
// fitPlane runs PCL's RANSAC without the segmentation library), and the box beside the laptop in
// the Kinect frame.
#include <gtest/gtest.h>

#include <pcl/ModelCoefficients.h>
#include <pcl/io/pcd_io.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <cmath>
#include <random>

#include "baseplan/perception/cuboid_fit.h"
#include "baseplan/perception/depth_io.h"
#include "baseplan/perception/plane_fit.h"
#include "test_utils/test_camera.h"
#include "test_utils/test_paths.h"

using namespace baseplan::perception;

namespace {

// The points of the table scene after the PCL tutorial's pass-through (z in [0, 1.5] m); empty
// when PCL cannot read the file.
std::vector<Eigen::Vector3f> tableScenePoints(const std::string& path) {
  pcl::PointCloud<pcl::PointXYZRGBA> cloud;
  std::vector<Eigen::Vector3f> points;
  if (pcl::io::loadPCDFile(path, cloud) != 0) return points;
  for (const auto& p : cloud.points)
    if (std::isfinite(p.z) && p.z >= 0 && p.z <= 1.5) points.emplace_back(p.x, p.y, p.z);
  return points;
}

// What fitPlane gave before it ran RANSAC itself: pcl::SACSegmentation with the same options,
// coefficients normalised and oriented the same way.
PlaneFitResult fitPlaneBySacSegmentation(const std::vector<Eigen::Vector3f>& points,
                                         const PlaneFitOptions& options) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  for (const Eigen::Vector3f& p : points) cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setOptimizeCoefficients(options.refine);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(options.distance_threshold);
  seg.setMaxIterations(options.max_iterations);
  if (options.axis.norm() > 0) {
    seg.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
    seg.setAxis(options.axis.normalized().cast<float>());
    seg.setEpsAngle(options.max_axis_angle);
  } else {
    seg.setModelType(pcl::SACMODEL_PLANE);
  }
  seg.setInputCloud(cloud);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coeffs;
  seg.segment(inliers, coeffs);
  PlaneFitResult r;
  if (inliers.indices.empty() || coeffs.values.size() != 4) return r;
  Eigen::Vector4d c(coeffs.values[0], coeffs.values[1], coeffs.values[2], coeffs.values[3]);
  c /= c.head<3>().norm();
  if (c.head<3>().dot(options.viewpoint) + c[3] < 0) c = -c;
  r.found = true;
  r.coefficients = c;
  r.inliers.assign(inliers.indices.begin(), inliers.indices.end());
  return r;
}

}  // namespace

TEST(PlaneFitReal, TableSceneMatchesPclTutorialCoefficients) {
  BASEPLAN_REQUIRE_SHARED_DATA(path, "pointclouds/table_scene_mug_stereo_textured.pcd");
  const std::vector<Eigen::Vector3f> pts = tableScenePoints(path);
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

// The same planes and inliers, bit for bit, on the table scene (with and without the axis
// constraint and the refit) and on a synthetic floor with a box and outliers.
TEST(PlaneFitReal, SameResultAsPclSacSegmentation) {
#ifdef __SANITIZE_ADDRESS__
  // The reference, not fitPlane, trips ASan: SACSegmentation's model is allocated by Eigen's
  // aligned_malloc as the uninstrumented libpcl_io provides it and freed by the global operator
  // delete in ~SACSegmentation (alloc-dealloc-mismatch, malloc vs operator delete; both are malloc
  // and free underneath on x86-64). fitPlane makes its models with std::make_shared; it runs under
  // ASan in the test above and in test_cuboid_fit. This comparison runs in the Release suite.
  GTEST_SKIP() << "pcl::SACSegmentation's allocations mismatch under AddressSanitizer";
#endif
  BASEPLAN_REQUIRE_SHARED_DATA(path, "pointclouds/table_scene_mug_stereo_textured.pcd");
  const std::vector<Eigen::Vector3f> table = tableScenePoints(path);
  ASSERT_FALSE(table.empty());
  std::vector<Eigen::Vector3f> floor_and_box;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int i = 0; i < 4000; ++i) floor_and_box.emplace_back(u(rng), u(rng), 0.002f * u(rng));
  for (int i = 0; i < 1500; ++i)
    floor_and_box.emplace_back(0.2f * u(rng), 0.2f * u(rng), 0.3f + 0.002f * u(rng));
  for (int i = 0; i < 1000; ++i) floor_and_box.emplace_back(u(rng), u(rng), 0.5f + 0.5f * u(rng));

  struct Case {
    const char* name;
    const std::vector<Eigen::Vector3f>* points;
    PlaneFitOptions options;
  };
  std::vector<Case> cases;
  PlaneFitOptions o;
  o.distance_threshold = 0.03;
  cases.push_back({"table, plane", &table, o});
  o.refine = false;
  cases.push_back({"table, plane, no refit", &table, o});
  o.refine = true;
  o.axis = {0, 0.84, 0.55};
  o.viewpoint = {0, 0, 0};
  cases.push_back({"table, perpendicular to an axis", &table, o});
  PlaneFitOptions f;
  f.distance_threshold = 0.005;
  f.max_iterations = 200;
  f.viewpoint = {0, 0, 2};
  cases.push_back({"floor and box", &floor_and_box, f});
  f.axis = {0.05, 0, 1};
  cases.push_back({"floor and box, perpendicular to z", &floor_and_box, f});
  for (const Case& c : cases) {
    const PlaneFitResult ours = fitPlane(*c.points, c.options);
    const PlaneFitResult pcl = fitPlaneBySacSegmentation(*c.points, c.options);
    ASSERT_TRUE(ours.found) << c.name << ": " << ours.message;
    ASSERT_TRUE(pcl.found) << c.name;
    EXPECT_EQ(ours.coefficients, pcl.coefficients) << c.name;
    EXPECT_EQ(ours.inliers, pcl.inliers) << c.name;
    EXPECT_GT(ours.inliers.size(), c.points->size() / 3) << c.name;
  }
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
