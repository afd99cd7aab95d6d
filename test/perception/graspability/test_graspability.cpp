// Fast graspability on synthetic top-down depth images of a tray (perception/depth_renderer.h).
#include <gtest/gtest.h>

#include <cmath>

#include "baseplan/common/error.h"
#include "baseplan/perception/graspability.h"
#include "baseplan/perception/graspability_overlay.h"
#include "graspability_scenes.h"

using namespace baseplan::perception;
using baseplan::perception::test::TrayScene;

namespace {

const Eigen::Vector3d kBox(0.03, 0.08, 0.04);  // narrow side 3 cm < 5 cm opening < 8 cm

bool inImage(const cv::Mat& m, const cv::Point& p) {
  return p.x >= 0 && p.y >= 0 && p.x < m.cols && p.y < m.rows;
}

// Independent check of a grasp against the definition, pixel by pixel on the depth image: some
// pixel of the contact region above the cut plane, no pixel of either finger above the fingertips.
void expectGraspMeetsDefinition(const cv::Mat& depth, const ImageGrasp& g,
                                const GraspabilityResult& r, const HandModel& hand) {
  const HandMasks m = makeHandMasks(hand, g.theta, r.px_per_m);
  const cv::Point c(static_cast<int>(g.u), static_cast<int>(g.v));
  bool object = false;
  for (const auto& p : m.contact) {
    if (!inImage(depth, c + p)) continue;
    const float z = depth.at<float>(c + p);
    if (std::isfinite(z) && z < g.cut_depth - 1e-4) object = true;
  }
  EXPECT_TRUE(object) << "no object between the fingers at (" << g.u << ", " << g.v << ")";
  for (const auto& p : m.collision) {
    if (!inImage(depth, c + p)) continue;
    const float z = depth.at<float>(c + p);
    if (std::isfinite(z)) {
      ASSERT_GE(z, g.cut_depth + hand.insertion_depth - 1e-4)
          << "finger pixel above the fingertips at (" << g.u << ", " << g.v << ") theta "
          << g.theta;
    }
  }
}

GraspabilityOptions optionsFor(const TrayScene& s) {
  GraspabilityOptions o;
  o.roi_mask = s.innerFloorMask();
  return o;
}

}  // namespace

TEST(Graspability, IsolatedBoxIsGraspedAcrossItsNarrowSide) {
  for (double yaw : {0.0, M_PI / 4, 0.3}) {
    TrayScene s;
    s.addBox(0.02, -0.01, yaw, kBox, 10);
    const DepthRender r = s.render();
    const GraspabilityOptions o = optionsFor(s);
    const GraspabilityResult g = evaluateGraspability(r.depth, s.K, o);
    ASSERT_EQ(g.status, GraspabilityResult::Status::Ok) << g.message;
    ASSERT_GE(g.grasps.size(), 1u);
    const Eigen::Vector3d short_axis =
        Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d::UnitX();
    // The nearest hand rotation to the box's short side is at most half a step (11.25 deg) away.
    const double step = M_PI / o.num_rotations;
    for (const auto& grasp : g.grasps) {
      const Eigen::Isometry3d X_WG = s.X_WorldCamera * grasp.X_CameraGrasp;
      const Eigen::Vector3d closing = X_WG.linear().col(1);
      const double angle = std::acos(std::min(1.0, std::abs(closing.dot(short_axis))));
      EXPECT_LE(angle, step / 2 + 1e-9) << "yaw " << yaw;
      // Approach straight down, centre over the box, between its bottom and its top.
      EXPECT_NEAR(X_WG.linear().col(0).z(), -1.0, 1e-9);
      const Eigen::Vector3d p_box = s.scene.boxes.back().X_WorldBox.inverse() * X_WG.translation();
      EXPECT_LE(std::abs(p_box.x()), kBox.x() / 2 + 0.003);
      EXPECT_LE(std::abs(p_box.y()), kBox.y() / 2 + 0.003);
      EXPECT_GT(X_WG.translation().z(), 0.0);
      EXPECT_LT(X_WG.translation().z(), kBox.z());
      expectGraspMeetsDefinition(r.depth, grasp, g, o.hand);
    }
  }
}

TEST(Graspability, NoGraspBetweenBoxesCloserThanAFinger) {
  // Two boxes side by side along their narrow side: gap 5 mm < finger thickness 10 mm: no finger
  // fits in between. Control: a 30 mm gap admits fingers.
  for (double gap : {0.005, 0.03}) {
    TrayScene s;
    const double dx = kBox.x() + gap;
    s.addBox(-dx / 2, 0, 0, kBox, 10);
    s.addBox(dx / 2, 0, 0, kBox, 11);
    const DepthRender r = s.render();
    const GraspabilityOptions o = optionsFor(s);
    const GraspabilityResult g = evaluateGraspability(r.depth, s.K, o);
    int fingers_in_gap = 0, centres_in_gap = 0;
    auto inGap = [&](const cv::Point& p) {
      if (!inImage(r.depth, p) || r.ids.at<int>(p) != kTrayId) return false;
      const Eigen::Vector3d w = s.worldPoint(r, p.x, p.y);
      return std::abs(w.x()) < gap / 2 && std::abs(w.y()) < kBox.y() / 2;
    };
    for (const auto& grasp : g.grasps) {
      for (const auto& p : fingerPixels(grasp, g, o.hand)) fingers_in_gap += inGap(p);
      centres_in_gap += inGap({static_cast<int>(grasp.u), static_cast<int>(grasp.v)});
      expectGraspMeetsDefinition(r.depth, grasp, g, o.hand);
    }
    if (gap < o.hand.finger_thickness) {
      EXPECT_EQ(fingers_in_gap, 0) << "gap " << gap;
      EXPECT_EQ(centres_in_gap, 0) << "gap " << gap;
      // Nothing else to grasp: each box needs a finger in the gap, the pair is wider than 5 cm.
      EXPECT_EQ(g.status, GraspabilityResult::Status::NoGrasp) << g.grasps.size();
    } else {
      EXPECT_GT(fingers_in_gap, 0) << "gap " << gap << ": the control admits fingers";
    }
  }
}

TEST(Graspability, NoFingerInATrayWall) {
  // Box A 4 mm from the +x wall (its narrow side across the wall: ungraspable), box B 30 mm from
  // the -x wall (a finger fits between), box C free.
  TrayScene s;
  const double wall_x = s.tray.innerSize().x() / 2;
  s.addBox(wall_x - 0.004 - kBox.x() / 2, 0.05, 0, kBox, 10);
  s.addBox(-wall_x + 0.045 + kBox.x() / 2, 0.0, 0, kBox, 11);
  s.addBox(0.0, -0.06, 0, kBox, 12);
  const DepthRender r = s.render();
  const GraspabilityOptions o = optionsFor(s);
  const GraspabilityResult g = evaluateGraspability(r.depth, s.K, o);
  ASSERT_EQ(g.status, GraspabilityResult::Status::Ok) << g.message;
  int on_a = 0, on_b = 0, on_c = 0;
  for (const auto& grasp : g.grasps) {
    for (const auto& p : fingerPixels(grasp, g, o.hand)) {
      if (!inImage(r.depth, p) || r.ids.at<int>(p) != kTrayId) continue;
      ASSERT_LT(s.worldPoint(r, p.x, p.y).z(), 0.002) << "finger on a tray wall";
    }
    const int id = r.ids.at<int>(static_cast<int>(grasp.v), static_cast<int>(grasp.u));
    on_a += id == 10;
    on_b += id == 11;
    on_c += id == 12;
    expectGraspMeetsDefinition(r.depth, grasp, g, o.hand);
  }
  EXPECT_EQ(on_a, 0);
  EXPECT_GT(on_b, 0);
  EXPECT_GT(on_c, 0);
}

TEST(Graspability, ThetaAndThetaPlus180GiveIdenticalMaps) {
  TrayScene s;
  PileOptions pile;
  pile.part_count = 15;
  pile.seed = 7;
  addRandomPile(s.scene, Eigen::Isometry3d::Identity(), s.tray, pile);
  const DepthRender r = s.render();
  GraspabilityOptions a = optionsFor(s), b = a;
  b.theta_offset = M_PI;
  const GraspabilityResult ga = evaluateGraspability(r.depth, s.K, a, true);
  const GraspabilityResult gb = evaluateGraspability(r.depth, s.K, b, true);
  ASSERT_EQ(ga.graspable.size(), gb.graspable.size());
  int graspable_pixels = 0;
  for (size_t i = 0; i < ga.graspable.size(); ++i) {
    EXPECT_EQ(cv::countNonZero(ga.graspable[i] != gb.graspable[i]), 0) << "map " << i;
    graspable_pixels += cv::countNonZero(ga.graspable[i]);
  }
  EXPECT_GT(graspable_pixels, 0);
  ASSERT_EQ(ga.grasps.size(), gb.grasps.size());
  for (size_t i = 0; i < ga.grasps.size(); ++i) {
    EXPECT_EQ(ga.grasps[i].u, gb.grasps[i].u);
    EXPECT_EQ(ga.grasps[i].v, gb.grasps[i].v);
    EXPECT_NEAR(ga.grasps[i].score, gb.grasps[i].score, 0);
    // Same finger positions: the closing axes are opposite.
    EXPECT_NEAR(
        ga.grasps[i].X_CameraGrasp.linear().col(1).dot(gb.grasps[i].X_CameraGrasp.linear().col(1)),
        -1.0, 1e-9);
  }
}

TEST(Graspability, MinFilterAndFilter2DGiveTheSameGraspableSet) {
  TrayScene s;
  PileOptions pile;
  pile.part_count = 20;
  pile.seed = 3;
  addRandomPile(s.scene, Eigen::Isometry3d::Identity(), s.tray, pile);
  DepthRenderOptions ro;
  ro.noise_sigma = 0.001;
  ro.dropped_fraction = 0.002;
  const DepthRender r = renderDepth(s.scene, s.K, s.X_WorldCamera, ro);
  for (bool invalid_is_obstacle : {false, true}) {
    GraspabilityOptions fast = optionsFor(s), plain = fast;
    fast.invalid_is_obstacle = plain.invalid_is_obstacle = invalid_is_obstacle;
    plain.method = GraspabilityOptions::Method::Filter2D;
    const GraspabilityResult gf = evaluateGraspability(r.depth, s.K, fast, true);
    const GraspabilityResult gp = evaluateGraspability(r.depth, s.K, plain, true);
    ASSERT_EQ(gf.graspable.size(), 40u);
    ASSERT_EQ(gp.graspable.size(), 40u);
    int graspable_pixels = 0;
    for (size_t i = 0; i < gf.graspable.size(); ++i) {
      EXPECT_EQ(cv::countNonZero(gf.graspable[i] != gp.graspable[i]), 0) << "map " << i;
      graspable_pixels += cv::countNonZero(gf.graspable[i]);
    }
    EXPECT_GT(graspable_pixels, 100);
    ASSERT_EQ(gf.grasps.size(), gp.grasps.size());
    ASSERT_GT(gf.grasps.size(), 0u) << "invalid_is_obstacle " << invalid_is_obstacle;
    for (size_t i = 0; i < gf.grasps.size(); ++i) {
      EXPECT_EQ(gf.grasps[i].u, gp.grasps[i].u);
      EXPECT_EQ(gf.grasps[i].v, gp.grasps[i].v);
      EXPECT_EQ(gf.grasps[i].theta, gp.grasps[i].theta);
      EXPECT_EQ(gf.grasps[i].level, gp.grasps[i].level);
    }
    // Each grasp meets the definition pixel by pixel (invalid pixels skipped).
    if (!invalid_is_obstacle)
      for (const auto& grasp : gf.grasps) expectGraspMeetsDefinition(r.depth, grasp, gf, fast.hand);
  }
}

TEST(Graspability, ResultDoesNotDependOnTheThreads) {
  TrayScene s;
  PileOptions pile;
  pile.part_count = 15;
  pile.seed = 7;  // the pile of ThetaAndThetaPlus180GiveIdenticalMaps
  addRandomPile(s.scene, Eigen::Isometry3d::Identity(), s.tray, pile);
  const DepthRender r = s.render();
  GraspabilityOptions one = optionsFor(s), three = one;
  one.threads = 1;
  three.threads = 3;
  const GraspabilityResult a = evaluateGraspability(r.depth, s.K, one, true);
  const GraspabilityResult b = evaluateGraspability(r.depth, s.K, three, true);
  ASSERT_GT(a.grasps.size(), 0u);
  ASSERT_EQ(a.grasps.size(), b.grasps.size());
  for (size_t i = 0; i < a.grasps.size(); ++i) {
    EXPECT_EQ(a.grasps[i].u, b.grasps[i].u);
    EXPECT_EQ(a.grasps[i].v, b.grasps[i].v);
    EXPECT_EQ(a.grasps[i].theta, b.grasps[i].theta);
    EXPECT_EQ(a.grasps[i].score, b.grasps[i].score);
  }
  ASSERT_EQ(a.graspable.size(), b.graspable.size());
  for (size_t i = 0; i < a.graspable.size(); ++i)
    EXPECT_EQ(cv::countNonZero(a.graspable[i] != b.graspable[i]), 0) << "map " << i;
  GraspabilityOptions bad = one;
  bad.threads = -1;
  EXPECT_THROW(evaluateGraspability(r.depth, s.K, bad), baseplan::InputError);
}

TEST(Graspability, BadInput) {
  const auto K = baseplan::test::vgaCamera();
  EXPECT_THROW(evaluateGraspability(cv::Mat(), K), baseplan::InputError);
  EXPECT_THROW(evaluateGraspability(cv::Mat(480, 640, CV_16UC1, cv::Scalar(700)), K),
               baseplan::InputError);
  EXPECT_THROW(evaluateGraspability(cv::Mat(240, 320, CV_32FC1, cv::Scalar(0.7)), K),
               baseplan::InputError);
  GraspabilityOptions o;
  o.num_levels = 0;
  EXPECT_THROW(evaluateGraspability(cv::Mat(480, 640, CV_32FC1, cv::Scalar(0.7)), K, o),
               baseplan::InputError);
  GraspabilityOptions m;
  m.roi_mask = cv::Mat(10, 10, CV_8UC1, cv::Scalar(255));
  EXPECT_THROW(evaluateGraspability(cv::Mat(480, 640, CV_32FC1, cv::Scalar(0.7)), K, m),
               baseplan::InputError);
  const GraspabilityResult none =
      evaluateGraspability(cv::Mat(480, 640, CV_32FC1, cv::Scalar(NAN)), K);
  EXPECT_EQ(none.status, GraspabilityResult::Status::NoValidDepth);
  EXPECT_TRUE(none.grasps.empty());
  // A flat floor: nothing above any cut plane but the floor itself, fingers collide everywhere.
  const GraspabilityResult flat =
      evaluateGraspability(cv::Mat(480, 640, CV_32FC1, cv::Scalar(0.7)), K);
  EXPECT_EQ(flat.status, GraspabilityResult::Status::NoGrasp) << flat.message;
}
