// Tests of the synthetic depth renderer against hand-derived depths, an independent surface check
// (every hit pixel back-projects onto the surface of the primitive it reports) and the statistics
// of the noise / dropped-pixel options.
#include <gtest/gtest.h>

#include <cmath>

#include "baseplan/common/error.h"
#include "baseplan/perception/depth_renderer.h"
#include "test_utils/test_camera.h"

using namespace baseplan::perception;

namespace {

using baseplan::test::vgaCamera;

// Camera 1 m above the world origin looking straight down (image x along world x).
Eigen::Isometry3d topDown(double height) {
  return lookAt({0, 0, height}, {0, 0, 0}, Eigen::Vector3d::UnitY());
}

// Distance of p (world) to the surface of a box / cylinder.
double boxSurfaceDistance(const RenderBox& b, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p = b.X_WorldBox.inverse() * p_W;
  const Eigen::Vector3d h = b.size / 2;
  const Eigen::Vector3d q = p.cwiseAbs() - h;
  const double outside = q.cwiseMax(0.0).norm();
  const double inside = std::min(q.maxCoeff(), 0.0);
  return std::abs(outside + inside);
}
double cylinderSurfaceDistance(const RenderCylinder& c, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p = c.X_WorldCylinder.inverse() * p_W;
  const double dr = std::hypot(p.x(), p.y()) - c.radius, dz = std::abs(p.z()) - c.length / 2;
  const double outside = std::hypot(std::max(dr, 0.0), std::max(dz, 0.0));
  return std::abs(outside + std::min(std::max(dr, dz), 0.0));
}

}  // namespace

TEST(DepthRenderer, LookAtIsRightHandedAndLooksAtTarget) {
  const Eigen::Isometry3d X = lookAt({1, 2, 3}, {0, 0, 0.5});
  EXPECT_NEAR(X.linear().determinant(), 1.0, 1e-12);
  const Eigen::Vector3d fwd = (Eigen::Vector3d(0, 0, 0.5) - Eigen::Vector3d(1, 2, 3)).normalized();
  EXPECT_NEAR((X.linear().col(2) - fwd).norm(), 0, 1e-12);
  EXPECT_LT(X.linear().col(1).z(), 0);  // image down points down in the world
  EXPECT_THROW(lookAt({0, 0, 1}, {0, 0, 0}, Eigen::Vector3d::UnitZ()), baseplan::InputError);
}

TEST(DepthRenderer, BoxTopDepthAndFootprintMatchHandValues) {
  RenderScene scene;
  RenderBox box;
  box.size = {0.2, 0.1, 0.1};
  box.X_WorldBox.translation() = Eigen::Vector3d(0, 0, 0.05);
  box.id = 7;
  scene.boxes.push_back(box);
  const CameraIntrinsics K = vgaCamera();
  const DepthRender r = renderDepth(scene, K, topDown(1.0));
  // Top face at z = 0.1: depth 0.9 everywhere on it.
  EXPECT_FLOAT_EQ(r.depth.at<float>(240, 320), 0.9f);
  EXPECT_EQ(r.ids.at<int>(240, 320), 7);
  EXPECT_TRUE(std::isnan(r.depth.at<float>(10, 10)));
  EXPECT_EQ(r.ids.at<int>(10, 10), kNoHitId);
  // Straight down only the top face is visible: footprint 0.2 x 0.1 m at 0.9 m = 116.7 x 58.3 px.
  const double expected = (0.2 * 525 / 0.9) * (0.1 * 525 / 0.9);
  EXPECT_NEAR(r.hit_pixels, expected, 0.03 * expected);
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u)
      if (r.ids.at<int>(v, u) == 7) {
        EXPECT_FLOAT_EQ(r.depth.at<float>(v, u), 0.9f);
      }
}

TEST(DepthRenderer, CylinderCapAndSideDepths) {
  const CameraIntrinsics K = vgaCamera();
  RenderScene scene;
  RenderCylinder c;
  c.radius = 0.05;
  c.length = 0.2;
  c.id = 3;
  scene.cylinders.push_back(c);
  // Looking down the axis from 1 m: the cap at z = 0.1 gives 0.9.
  DepthRender r = renderDepth(scene, K, topDown(1.0));
  EXPECT_NEAR(r.depth.at<float>(240, 320), 0.9, 1e-6);
  // Disc radius at 0.9 m: 0.05 * 525 / 0.9 = 29.2 px -> area pi r^2.
  const double disc = M_PI * std::pow(0.05 * 525 / 0.9, 2);
  EXPECT_NEAR(r.hit_pixels, disc, 0.03 * disc);
  // Looking from the side along x: the lateral surface at x = 0.05 gives depth 0.95 at the centre.
  r = renderDepth(scene, K, lookAt({1, 0, 0}, {0, 0, 0}, Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(r.depth.at<float>(240, 320), 0.95, 2e-4);  // the centre ray is 0.5 px off the axis
}

TEST(DepthRenderer, EveryHitLiesOnTheSurfaceOfThePrimitiveItReports) {
  RenderScene scene;
  const Eigen::Isometry3d X_WorldTray = Eigen::Isometry3d::Identity();
  addTray(scene, X_WorldTray);
  PileOptions pile;
  pile.part_count = 30;
  pile.seed = 4;
  addRandomPile(scene, X_WorldTray, TrayGeometry{}, pile);
  ASSERT_GT(scene.cylinders.size(), 3u);
  const CameraIntrinsics K = vgaCamera();
  const Eigen::Isometry3d X_WC = lookAt({0.15, -0.35, 0.6}, {0, 0, 0.02});
  const DepthRender r = renderDepth(scene, K, X_WC);
  int checked = 0;
  for (int v = 0; v < K.height; v += 3)
    for (int u = 0; u < K.width; u += 3) {
      const float z = r.depth.at<float>(v, u);
      const int id = r.ids.at<int>(v, u);
      if (std::isnan(z)) {
        EXPECT_EQ(id, kNoHitId);
        continue;
      }
      const Eigen::Vector3d p_W = X_WC * K.backProject(u, v, z);
      double best = 1e9;
      for (const auto& b : scene.boxes)
        if (b.id == id) best = std::min(best, boxSurfaceDistance(b, p_W));
      for (const auto& c : scene.cylinders)
        if (c.id == id) best = std::min(best, cylinderSurfaceDistance(c, p_W));
      EXPECT_LT(best, 1e-5) << "pixel " << u << "," << v << " id " << id;
      // Nothing is in front of the hit: no primitive contains the point 1 mm before it on the ray.
      const Eigen::Vector3d q_W = X_WC * K.backProject(u, v, z - 0.001);
      for (const auto& b : scene.boxes) {
        const Eigen::Vector3d q = b.X_WorldBox.inverse() * q_W;
        EXPECT_FALSE((q.cwiseAbs().array() < (b.size / 2).array()).all()) << "occluder missed";
      }
      for (const auto& c : scene.cylinders) {
        const Eigen::Vector3d q = c.X_WorldCylinder.inverse() * q_W;
        EXPECT_FALSE(std::hypot(q.x(), q.y()) < c.radius && std::abs(q.z()) < c.length / 2)
            << "occluder missed";
      }
      ++checked;
    }
  EXPECT_GT(checked, 5000);
}

TEST(DepthRenderer, PileHasNoInterpenetrationAndStaysInTheTray) {
  RenderScene scene;
  PileOptions pile;
  pile.part_count = 50;
  pile.seed = 11;
  const TrayGeometry tray;
  const int n = addRandomPile(scene, Eigen::Isometry3d::Identity(), tray, pile);
  EXPECT_EQ(n, static_cast<int>(scene.boxes.size() + scene.cylinders.size()));
  EXPECT_GT(n, 20);
  // World AABBs of the parts, computed from their corners (independent of the builder's
  // footprints).
  std::vector<Eigen::AlignedBox3d> boxes;
  auto aabb = [](const Eigen::Isometry3d& X, const Eigen::Vector3d& half) {
    Eigen::AlignedBox3d b;
    for (int i = 0; i < 8; ++i)
      b.extend(X * Eigen::Vector3d((i & 1 ? 1 : -1) * half.x(), (i & 2 ? 1 : -1) * half.y(),
                                   (i & 4 ? 1 : -1) * half.z()));
    return b;
  };
  for (const auto& b : scene.boxes) boxes.push_back(aabb(b.X_WorldBox, b.size / 2));
  for (const auto& c : scene.cylinders)
    boxes.push_back(aabb(c.X_WorldCylinder, {c.radius, c.radius, c.length / 2}));
  const Eigen::Vector2d inner = tray.innerSize();
  for (size_t i = 0; i < boxes.size(); ++i) {
    EXPECT_GE(boxes[i].min().z(), -1e-9);
    EXPECT_LE(boxes[i].max().z(), pile.max_height + 1e-9);
    EXPECT_GE(boxes[i].min().x(), -inner.x() / 2 - 1e-9);
    EXPECT_LE(boxes[i].max().x(), inner.x() / 2 + 1e-9);
    EXPECT_GE(boxes[i].min().y(), -inner.y() / 2 - 1e-9);
    EXPECT_LE(boxes[i].max().y(), inner.y() / 2 + 1e-9);
    for (size_t j = i + 1; j < boxes.size(); ++j) {
      const Eigen::AlignedBox3d inter = boxes[i].intersection(boxes[j]);
      const bool overlap = !inter.isEmpty() && (inter.sizes().array() > 1e-9).all();
      EXPECT_FALSE(overlap) << "parts " << i << " and " << j << " interpenetrate";
    }
  }
  // Same seed, same pile.
  RenderScene again;
  addRandomPile(again, Eigen::Isometry3d::Identity(), tray, pile);
  ASSERT_EQ(again.boxes.size(), scene.boxes.size());
  for (size_t i = 0; i < scene.boxes.size(); ++i)
    EXPECT_TRUE(again.boxes[i].X_WorldBox.isApprox(scene.boxes[i].X_WorldBox));
}

TEST(DepthRenderer, TrayFrameIsAtTheInnerFloorAndWallsAreCorrect) {
  RenderScene scene;
  addTray(scene, Eigen::Isometry3d::Identity());
  const DepthRender r = renderDepth(scene, vgaCamera(), topDown(1.0));
  EXPECT_FLOAT_EQ(r.depth.at<float>(240, 320), 1.0f);  // floor surface at z = 0
  // Wall top at z = 0.1; the +x wall spans x in [0.19, 0.2]: at 0.9 m, x = 0.195 -> u = 319.5 +
  // 113.75.
  EXPECT_NEAR(r.depth.at<float>(240, 433), 0.9, 1e-6);
  EXPECT_THROW(
      addBoxGrid(scene, Eigen::Isometry3d::Identity(), TrayGeometry{}, 3, 3, {0.2, 0.1, 0.05}),
      baseplan::InputError);
}

TEST(DepthRenderer, NoiseAndDroppedPixelsFollowTheOptions) {
  RenderScene scene;
  addTable(scene, Eigen::Isometry3d::Identity(), {3, 3});
  DepthRenderOptions opt;
  opt.noise_sigma = 0.002;
  opt.dropped_fraction = 0.1;
  opt.seed = 5;
  const DepthRender r = renderDepth(scene, vgaCamera(), topDown(1.0), opt);
  EXPECT_EQ(r.hit_pixels, 640 * 480);
  EXPECT_NEAR(r.dropped_pixels / double(r.hit_pixels), 0.1, 0.005);
  double s = 0, s2 = 0;
  int n = 0;
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u) {
      const float z = r.depth.at<float>(v, u);
      if (std::isnan(z)) continue;
      const double e = z - r.true_depth.at<float>(v, u);
      s += e;
      s2 += e * e;
      ++n;
    }
  EXPECT_EQ(n, r.hit_pixels - r.dropped_pixels);
  EXPECT_NEAR(s / n, 0.0, 5e-5);
  EXPECT_NEAR(std::sqrt(s2 / n), 0.002, 5e-5);
  const DepthRender again = renderDepth(scene, vgaCamera(), topDown(1.0), opt);
  EXPECT_EQ(cv::norm(r.depth != r.depth, again.depth != again.depth, cv::NORM_L1), 0.0);
  opt.dropped_fraction = 1.0;
  EXPECT_THROW(renderDepth(scene, vgaCamera(), topDown(1.0), opt), baseplan::InputError);
  CameraIntrinsics bad = vgaCamera();
  bad.fx = 0;
  EXPECT_THROW(renderDepth(scene, bad, topDown(1.0)), baseplan::InputError);
}
