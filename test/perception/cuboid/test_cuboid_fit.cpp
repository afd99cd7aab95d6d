// Cuboid fitting on synthetic depth (renderer ground truth, 1 mm depth noise): position <= 5 mm,
// yaw <= 2 deg (mod the box's 180 deg symmetry), size <= 5 mm; touching boxes (3 mm gap) split;
// status and errors for empty trays and bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "baseplan/common/error.h"
#include "baseplan/perception/cuboid_fit.h"
#include "baseplan/perception/depth_renderer.h"
#include "test_utils/test_camera.h"

using namespace baseplan::perception;

namespace {

using baseplan::test::vgaCamera;

struct Errors {
  double position = 0, yaw_deg = 0, size = 0;
};

// Errors of a fitted box against a true one, with the true box's size ordered length >= width and
// its yaw taken modulo 180 deg (the fitted convention).
Errors compare(const FittedCuboid& fit, const RenderBox& truth) {
  Eigen::Vector3d size = truth.size;
  double yaw = std::atan2(truth.X_WorldBox.linear()(1, 0), truth.X_WorldBox.linear()(0, 0));
  if (size.x() < size.y()) {
    std::swap(size.x(), size.y());
    yaw += M_PI / 2;
  }
  const double fit_yaw = std::atan2(fit.X_TrayBox.linear()(1, 0), fit.X_TrayBox.linear()(0, 0));
  double dyaw = std::fmod(std::abs(fit_yaw - yaw), M_PI);
  dyaw = std::min(dyaw, M_PI - dyaw);
  Errors e;
  e.position = (fit.X_TrayBox.translation() - truth.X_WorldBox.translation()).norm();
  e.yaw_deg = dyaw * 180 / M_PI;
  e.size = (fit.size - size).cwiseAbs().maxCoeff();
  return e;
}

const FittedCuboid* nearest(const CuboidFitResult& r, const Eigen::Vector3d& p) {
  const FittedCuboid* best = nullptr;
  for (const auto& c : r.cuboids)
    if (!best ||
        (c.X_TrayBox.translation() - p).norm() < (best->X_TrayBox.translation() - p).norm())
      best = &c;
  return best;
}

RenderBox box(double x, double y, double yaw, const Eigen::Vector3d& size, int id) {
  RenderBox b;
  b.size = size;
  b.X_WorldBox.translation() = Eigen::Vector3d(x, y, size.z() / 2);
  b.X_WorldBox.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  b.id = id;
  return b;
}

// Renders the scene (world = tray frame) with 1 mm noise, fits, and checks every true box.
Errors fitAndCheck(const RenderScene& scene, const std::vector<RenderBox>& truths,
                   const Eigen::Isometry3d& X_TC, std::uint64_t seed) {
  DepthRenderOptions ropt;
  ropt.noise_sigma = 0.001;
  ropt.seed = seed;
  const DepthRender render = renderDepth(scene, vgaCamera(), X_TC, ropt);
  const CuboidFitResult r = fitCuboids(render.depth, vgaCamera(), X_TC, TrayGeometry{}.innerSize());
  EXPECT_EQ(r.status, CuboidFitStatus::kOk) << r.message;
  EXPECT_TRUE(r.floor_fitted);
  EXPECT_EQ(r.cuboids.size(), truths.size()) << r.message;
  Errors worst;
  for (const RenderBox& t : truths) {
    const FittedCuboid* f = nearest(r, t.X_WorldBox.translation());
    if (!f) {
      ADD_FAILURE() << "no box fitted";
      continue;
    }
    const Errors e = compare(*f, t);
    EXPECT_LE(e.position, 0.005) << "box id " << t.id;
    EXPECT_LE(e.yaw_deg, 2.0) << "box id " << t.id;
    EXPECT_LE(e.size, 0.005) << "box id " << t.id << " fitted " << f->size.transpose();
    EXPECT_LT(f->rms_residual, 0.004);
    worst.position = std::max(worst.position, e.position);
    worst.yaw_deg = std::max(worst.yaw_deg, e.yaw_deg);
    worst.size = std::max(worst.size, e.size);
  }
  return worst;
}

}  // namespace

TEST(CuboidFit, IsolatedBoxesFromSeveralViewpoints) {
  struct Case {
    double x, y, yaw;
    Eigen::Vector3d size, eye;
  };
  const std::vector<Case> cases = {
      {0.03, -0.02, 0.3, {0.12, 0.08, 0.06}, {0.05, -0.1, 0.6}},
      {-0.06, 0.04, -1.1, {0.15, 0.1, 0.04}, {-0.1, 0.1, 0.55}},
      {0.0, 0.0, 0.0, {0.2, 0.12, 0.08}, {0.0, -0.15, 0.65}},
      {0.08, 0.05, 0.75, {0.06, 0.05, 0.03}, {0.1, 0.05, 0.5}},
  };
  Errors worst;
  for (size_t k = 0; k < cases.size(); ++k) {
    const Case& c = cases[k];
    RenderScene scene;
    addTray(scene, Eigen::Isometry3d::Identity());
    const RenderBox b = box(c.x, c.y, c.yaw, c.size, kFirstPartId);
    scene.boxes.push_back(b);
    const Errors e = fitAndCheck(scene, {b}, lookAt(c.eye, {c.x, c.y, 0}), 100 + k);
    worst.position = std::max(worst.position, e.position);
    worst.yaw_deg = std::max(worst.yaw_deg, e.yaw_deg);
    worst.size = std::max(worst.size, e.size);
  }
  std::cout << "isolated boxes: worst position error " << worst.position * 1000 << " mm, yaw "
            << worst.yaw_deg << " deg, size " << worst.size * 1000 << " mm\n";
}

TEST(CuboidFit, TouchingBoxesInAGridSplit) {
  // 2 x 3 boxes of equal height 3 mm apart, and a second scene of two different heights touching
  // with no gap at all (the height step separates them).
  RenderScene scene;
  addTray(scene, Eigen::Isometry3d::Identity());
  addBoxGrid(scene, Eigen::Isometry3d::Identity(), TrayGeometry{}, 2, 3, {0.1, 0.07, 0.05}, 0.003,
             0.0);
  std::vector<RenderBox> truths(scene.boxes.begin() + 5, scene.boxes.end());
  ASSERT_EQ(truths.size(), 6u);
  const Errors e = fitAndCheck(scene, truths, lookAt({0.02, -0.05, 0.6}, {0, 0, 0}), 7);
  std::cout << "2x3 grid, 3 mm gaps: worst position error " << e.position * 1000 << " mm, yaw "
            << e.yaw_deg << " deg, size " << e.size * 1000 << " mm\n";

  RenderScene steps;
  addTray(steps, Eigen::Isometry3d::Identity());
  const RenderBox a = box(-0.05, 0.0, 0.0, {0.1, 0.08, 0.05}, 10);
  const RenderBox b = box(0.05, 0.0, 0.0, {0.1, 0.08, 0.07}, 11);  // touches a exactly at x = 0
  steps.boxes.push_back(a);
  steps.boxes.push_back(b);
  const Errors e2 = fitAndCheck(steps, {a, b}, lookAt({0.0, -0.08, 0.6}, {0, 0, 0}), 8);
  std::cout << "two heights touching (no gap): worst position error " << e2.position * 1000
            << " mm, yaw " << e2.yaw_deg << " deg, size " << e2.size * 1000 << " mm\n";
}

TEST(CuboidFit, DroppedPixelsAndTwoBoxesAtDifferentYaws) {
  // 5 % of the pixels missing (holes inside the top faces must not move the footprint).
  RenderScene scene;
  addTray(scene, Eigen::Isometry3d::Identity());
  const RenderBox a = box(-0.08, 0.05, 0.5, {0.11, 0.07, 0.045}, 10);
  const RenderBox b = box(0.07, -0.04, -0.2, {0.09, 0.09, 0.06}, 11);  // square top: yaw mod 90 deg
  scene.boxes.push_back(a);
  scene.boxes.push_back(b);
  DepthRenderOptions ropt;
  ropt.noise_sigma = 0.001;
  ropt.dropped_fraction = 0.05;
  const Eigen::Isometry3d X_TC = lookAt({0.0, -0.12, 0.6}, {0, 0, 0});
  const CuboidFitResult r = fitCuboids(renderDepth(scene, vgaCamera(), X_TC, ropt).depth,
                                       vgaCamera(), X_TC, {0.38, 0.28});
  ASSERT_EQ(r.cuboids.size(), 2u) << r.message;
  const Errors ea = compare(*nearest(r, a.X_WorldBox.translation()), a);
  EXPECT_LE(ea.position, 0.005);
  EXPECT_LE(ea.yaw_deg, 2.0);
  EXPECT_LE(ea.size, 0.005);
  const FittedCuboid& fb = *nearest(r, b.X_WorldBox.translation());
  EXPECT_LE((fb.X_TrayBox.translation() - b.X_WorldBox.translation()).norm(), 0.005);
  EXPECT_LE((fb.size - b.size).cwiseAbs().maxCoeff(), 0.005);
  const double yaw_b = std::atan2(fb.X_TrayBox.linear()(1, 0), fb.X_TrayBox.linear()(0, 0));
  double d = std::fmod(std::abs(yaw_b - (-0.2)), M_PI / 2);
  d = std::min(d, M_PI / 2 - d);
  EXPECT_LE(d * 180 / M_PI, 2.0);
  std::cout << "5% dropped pixels: box a errors " << ea.position * 1000 << " mm, " << ea.yaw_deg
            << " deg, " << ea.size * 1000 << " mm; square box b yaw error (mod 90) "
            << d * 180 / M_PI << " deg\n";
}

TEST(CuboidFit, EmptyTrayAndBadInput) {
  RenderScene scene;
  addTray(scene, Eigen::Isometry3d::Identity());
  const Eigen::Isometry3d X_TC = lookAt({0, -0.1, 0.6}, {0, 0, 0});
  DepthRenderOptions ropt;
  ropt.noise_sigma = 0.001;
  const DepthRender render = renderDepth(scene, vgaCamera(), X_TC, ropt);
  const CuboidFitResult empty =
      fitCuboids(render.depth, vgaCamera(), X_TC, TrayGeometry{}.innerSize());
  EXPECT_EQ(empty.status, CuboidFitStatus::kNoObjects) << empty.message;
  EXPECT_TRUE(empty.cuboids.empty());
  EXPECT_TRUE(empty.floor_fitted);
  EXPECT_NEAR(empty.floor_plane_Tray[2], 1.0, 1e-3);
  EXPECT_NEAR(empty.floor_plane_Tray[3], 0.0, 1e-3);

  cv::Mat none(480, 640, CV_32FC1, cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
  EXPECT_EQ(fitCuboids(none, vgaCamera(), X_TC, {0.38, 0.28}).status, CuboidFitStatus::kNoPoints);
  EXPECT_THROW(fitCuboids(cv::Mat(240, 320, CV_32FC1), vgaCamera(), X_TC, {0.38, 0.28}),
               baseplan::InputError);
  EXPECT_THROW(fitCuboids(render.depth, vgaCamera(), X_TC, {0.0, 0.28}), baseplan::InputError);
  CuboidFitOptions bad;
  bad.edge_height_step = 0;
  EXPECT_THROW(fitCuboids(render.depth, vgaCamera(), X_TC, {0.38, 0.28}, bad),
               baseplan::InputError);
}

TEST(CuboidFit, ASlopeIsRefusedAndTheBoxBesideItIsStillFitted) {
  // A board tilted 0.3 rad about the tray's x axis (within max_flat_tilt, so its pixels count as
  // flat): its flat pixels span heights 0.02 .. 0.08 m, of which only the top 8 mm band is at its
  // top height. Beside it, a real box.
  RenderScene scene;
  addTray(scene, Eigen::Isometry3d::Identity());
  RenderBox board;
  board.size = {0.15, 0.2, 0.005};
  board.X_WorldBox.translation() = Eigen::Vector3d(-0.09, 0, 0.05);
  board.X_WorldBox.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
  board.id = 1;
  const RenderBox real = box(0.1, 0.0, 0.2, {0.06, 0.04, 0.05}, 2);
  scene.boxes.push_back(board);
  scene.boxes.push_back(real);
  const Eigen::Isometry3d X_TC = lookAt({0, -0.1, 0.6}, {0, 0, 0});
  DepthRenderOptions ropt;
  ropt.noise_sigma = 0.001;
  const DepthRender render = renderDepth(scene, vgaCamera(), X_TC, ropt);
  const CuboidFitResult r = fitCuboids(render.depth, vgaCamera(), X_TC, TrayGeometry{}.innerSize());
  EXPECT_EQ(r.sloped_segments, 1) << r.message;
  ASSERT_EQ(r.cuboids.size(), 1u) << r.message;
  const Errors e = compare(r.cuboids[0], real);
  EXPECT_LE(e.position, 0.005);
  EXPECT_LE(e.size, 0.005);
  // Without the check (any share accepted), the slope comes out as a second, phantom box.
  CuboidFitOptions any;
  any.min_top_fraction = 1e-6;
  const CuboidFitResult old =
      fitCuboids(render.depth, vgaCamera(), X_TC, TrayGeometry{}.innerSize(), any);
  EXPECT_EQ(old.sloped_segments, 0);
  EXPECT_EQ(old.cuboids.size(), 2u) << old.message;
  // The board alone: no box, and the message says why.
  scene.boxes.pop_back();
  const DepthRender alone = renderDepth(scene, vgaCamera(), X_TC, ropt);
  const CuboidFitResult none =
      fitCuboids(alone.depth, vgaCamera(), X_TC, TrayGeometry{}.innerSize());
  EXPECT_EQ(none.status, CuboidFitStatus::kNoObjects);
  EXPECT_NE(none.message.find("1 sloped surface(s) refused"), std::string::npos) << none.message;
  CuboidFitOptions bad;
  bad.min_top_fraction = 0;
  EXPECT_THROW(fitCuboids(alone.depth, vgaCamera(), X_TC, TrayGeometry{}.innerSize(), bad),
               baseplan::InputError);
}
