// perceiveSession over the bundled sessions with the trays perceived one after the other
// (SessionPerceptionOptions::threads = 1, the reference) and side by side (2 and 4 threads): every
// tray's outcome, pose, boxes, grasps and the perceived scenario's objects are identical, bit for
// bit; and a session naming a tray the scenario lacks is refused with the same message whatever
// the threads. A tray whose pose the session states (no tag images) takes that pose as it is and is
// perceived in it exactly as a tag-localised tray at the same pose.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <limits>

#include "baseplan/common/error.h"
#include "baseplan/io/session.h"
#include "baseplan/session/session_perception.h"
#include "test_utils/test_paths.h"

namespace baseplan::session {
namespace {

SessionPerception perceive(const io::Session& s, int threads) {
  SessionPerceptionOptions o;
  o.threads = threads;
  o.overlays = false;
  return perceiveSession(s, o);
}

void expectSame(const SessionPerception& a, const SessionPerception& b, const std::string& what) {
  EXPECT_EQ(a.status, b.status) << what;
  EXPECT_EQ(a.message, b.message) << what;
  ASSERT_EQ(a.trays.size(), b.trays.size()) << what;
  for (size_t i = 0; i < a.trays.size(); ++i) {
    const TrayPerception &x = a.trays[i], &y = b.trays[i];
    const std::string w = what + " " + x.tray_id;
    EXPECT_EQ(x.tray_id, y.tray_id) << w;
    EXPECT_EQ(x.ok, y.ok) << w;
    EXPECT_EQ(x.message, y.message) << w;
    EXPECT_TRUE(x.X_MapTray.matrix() == y.X_MapTray.matrix()) << w;
    EXPECT_EQ(x.tags_detected, y.tags_detected) << w;
    EXPECT_EQ(x.targets, y.targets) << w;
    EXPECT_EQ(x.grasps_per_capture, y.grasps_per_capture) << w;
    ASSERT_EQ(x.cuboids.size(), y.cuboids.size()) << w;
    for (size_t k = 0; k < x.cuboids.size(); ++k) {
      EXPECT_TRUE(x.cuboids[k].X_TrayBox.matrix() == y.cuboids[k].X_TrayBox.matrix()) << w << k;
      EXPECT_TRUE(x.cuboids[k].size == y.cuboids[k].size) << w << k;
    }
  }
  ASSERT_EQ(a.scenario.trays.size(), b.scenario.trays.size()) << what;
  for (size_t t = 0; t < a.scenario.trays.size(); ++t) {
    const scene::Tray &x = a.scenario.trays[t], &y = b.scenario.trays[t];
    EXPECT_TRUE(x.X_MapTray.matrix() == y.X_MapTray.matrix()) << what << " " << x.id;
    ASSERT_EQ(x.objects.size(), y.objects.size()) << what << " " << x.id;
    for (size_t o = 0; o < x.objects.size(); ++o)
      EXPECT_TRUE(x.objects[o].X_TrayObject.matrix() == y.objects[o].X_TrayObject.matrix())
          << what << " " << x.id << " object " << o;
  }
  ASSERT_EQ(a.grasps.size(), b.grasps.size()) << what;
  for (size_t g = 0; g < a.grasps.size(); ++g) {
    ASSERT_EQ(a.grasps[g].grasps.size(), b.grasps[g].grasps.size()) << what << " object " << g;
    for (size_t k = 0; k < a.grasps[g].grasps.size(); ++k)
      EXPECT_TRUE(a.grasps[g].grasps[k].X_ObjectGrasp.matrix() ==
                  b.grasps[g].grasps[k].X_ObjectGrasp.matrix())
          << what << " object " << g << " grasp " << k;
  }
}

class SessionPerceptionThreads : public ::testing::TestWithParam<const char*> {};

TEST_P(SessionPerceptionThreads, SameResultAsOneAfterTheOther) {
  const io::Session s =
      io::loadSession(::baseplan::test::sourcePath(std::string("data/sessions/") + GetParam()));
  ASSERT_GE(s.recordings.size(), 2u);
  const SessionPerception one = perceive(s, 1);
  EXPECT_EQ(one.status, SessionPerception::Status::kOk) << one.message;
  EXPECT_EQ(one.trays.size(), s.recordings.size());
  for (int threads : {2, 4}) expectSame(one, perceive(s, threads), GetParam());
}

INSTANTIATE_TEST_SUITE_P(BundledSessions, SessionPerceptionThreads,
                         ::testing::Values("demo_regular", "demo_random"));

TEST(SessionPerception, UnknownTrayIsRefusedWhateverTheThreads) {
  io::Session s = io::loadSession(::baseplan::test::sourcePath("data/sessions/demo_regular"));
  ASSERT_GE(s.recordings.size(), 2u);
  s.recordings[1].tray_id = "no_such_tray";
  std::string messages[2];
  for (int threads : {1, 2}) {
    try {
      perceive(s, threads);
      ADD_FAILURE() << "accepted an unknown tray with " << threads << " threads";
    } catch (const InputError& e) {
      messages[threads - 1] = e.what();
    }
  }
  EXPECT_NE(messages[0].find("no_such_tray"), std::string::npos) << messages[0];
  EXPECT_EQ(messages[0], messages[1]);
}

TEST(SessionPerception, StatedTrayPoseIsUsedAsALocalisedOne) {
  io::Session tags = io::loadSession(::baseplan::test::sourcePath("data/sessions/demo_random"));
  tags.recordings.resize(1);  // bin1
  const SessionPerception by_tags = perceive(tags, 1);
  ASSERT_EQ(by_tags.trays.size(), 1u);
  ASSERT_TRUE(by_tags.trays[0].ok) << by_tags.trays[0].message;
  ASSERT_GT(by_tags.trays[0].tags_detected, 0);

  // The same recording with the tags' pose stated instead: the same grasps, groups and objects.
  io::Session stated = tags;
  stated.recordings[0].tag_images.clear();
  stated.recordings[0].pose_stated = true;
  stated.recordings[0].X_MapTray = by_tags.trays[0].X_MapTray;
  const SessionPerception a = perceive(stated, 1);
  ASSERT_EQ(a.trays.size(), 1u);
  const TrayPerception& t = a.trays[0];
  EXPECT_TRUE(t.ok) << t.message;
  EXPECT_TRUE(t.pose_stated);
  EXPECT_FALSE(by_tags.trays[0].pose_stated);
  EXPECT_EQ(t.tags_detected, 0);
  EXPECT_TRUE(t.X_MapTray.matrix() == by_tags.trays[0].X_MapTray.matrix());
  EXPECT_EQ(t.grasps_per_capture, by_tags.trays[0].grasps_per_capture);
  EXPECT_EQ(t.united_grasps, by_tags.trays[0].united_grasps);
  EXPECT_EQ(t.targets, by_tags.trays[0].targets);
  EXPECT_GT(t.united_grasps, 0);
  ASSERT_EQ(a.grasps.size(), by_tags.grasps.size());
  for (size_t g = 0; g < a.grasps.size(); ++g) {
    ASSERT_EQ(a.grasps[g].grasps.size(), by_tags.grasps[g].grasps.size()) << g;
    for (size_t k = 0; k < a.grasps[g].grasps.size(); ++k)
      EXPECT_TRUE(a.grasps[g].grasps[k].X_ObjectGrasp.matrix() ==
                  by_tags.grasps[g].grasps[k].X_ObjectGrasp.matrix())
          << g << " " << k;
  }

  // A pose 3 cm and 0.1 rad away from the nominal one is taken as it is; its distance from the
  // nominal pose is reported.
  const Eigen::Isometry3d nominal = tags.scenario.trays[0].X_MapTray;
  Eigen::Isometry3d moved = nominal;
  moved.translation() += Eigen::Vector3d(0.03, 0.0, 0.0);
  moved.linear() =
      moved.linear() * Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  stated.recordings[0].X_MapTray = moved;
  const SessionPerception b = perceive(stated, 1);
  ASSERT_EQ(b.trays.size(), 1u);
  EXPECT_TRUE(b.trays[0].X_MapTray.matrix() == moved.matrix());
  EXPECT_TRUE(b.scenario.trays[0].X_MapTray.matrix() == moved.matrix());
  EXPECT_NEAR(b.trays[0].correction_m, 0.03, 1e-12);
  EXPECT_NEAR(b.trays[0].correction_rad, 0.1, 1e-9);
}

TEST(SessionPerception, SessionGraspabilitySettingsOverrideTheOptions) {
  io::Session s = io::loadSession(::baseplan::test::sourcePath("data/sessions/demo_random"));
  s.recordings.resize(1);  // bin1
  SessionPerceptionOptions o;
  o.threads = 1;
  o.overlays = false;
  o.graspability.num_levels = 8;
  o.graspability.level_step = 0.008;
  const SessionPerception by_options = perceiveSession(s, o);
  s.graspability.levels = 8;
  s.graspability.level_step = 0.008;
  const SessionPerception by_session = perceive(s, 1);  // default options: 5 levels, 0.01 m
  expectSame(by_options, by_session, "levels 8, step 0.008");
  s.graspability = {};
  const SessionPerception defaults = perceive(s, 1);
  // The settings matter here: the default 5 levels find another grasp count in bin1.
  EXPECT_NE(defaults.trays[0].grasps_per_capture, by_session.trays[0].grasps_per_capture);
}

// bin1's first capture with its pose stated `dz` metres below (dz < 0) or above the perceived one,
// perceived with the given bin-volume bounds and overlays on (the kept grasps of each capture).
TrayPerception perceiveShiftedBin(double dz, double pile_above_rim, double bin_slack) {
  static const io::Session base = [] {
    io::Session s = io::loadSession(::baseplan::test::sourcePath("data/sessions/demo_random"));
    s.recordings.resize(1);  // bin1
    s.recordings[0].depth_frames.resize(1);
    return s;
  }();
  static const Eigen::Isometry3d X_MapTray = perceive(base, 1).trays.at(0).X_MapTray;
  io::Session s = base;
  s.recordings[0].tag_images.clear();
  s.recordings[0].pose_stated = true;
  s.recordings[0].X_MapTray = X_MapTray;
  s.recordings[0].X_MapTray.translation().z() += dz;
  SessionPerceptionOptions o;
  o.threads = 1;
  o.pile_above_rim = pile_above_rim;
  o.bin_slack = bin_slack;
  SessionPerception p = perceiveSession(s, o);
  return p.trays.at(0);
}

// Heights (tray frame) of the grasps a capture kept.
std::vector<double> keptHeights(const TrayPerception& t, const io::CameraFrame& frame) {
  std::vector<double> z;
  const Eigen::Isometry3d X_TrayCamera = t.X_MapTray.inverse() * frame.X_MapCamera;
  for (const auto& g : t.grasp_views.at(0).result.grasps)
    z.push_back((X_TrayCamera * g.X_CameraGrasp.translation()).z());
  return z;
}

// The bin-volume check keeps exactly the grasps whose centre lies inside the bin, judged here from
// the grasps a permissive run (pile_above_rim 1 m, slack 0.2 m) keeps. bin1 (rim 0.09 m above its
// floor, its parts' grasps 0.02-0.06 m above it) is stated 0.15 m low, so its grasps appear 0.17 -
// 0.21 m above the stated floor; the top bound is put in the widest gap between their heights.
TEST(SessionPerception, GraspsOutsideTheBinAreDropped) {
  const io::Session s = io::loadSession(::baseplan::test::sourcePath("data/sessions/demo_random"));
  const io::CameraFrame& frame = s.recordings[0].depth_frames[0];
  const TrayPerception all = perceiveShiftedBin(-0.15, 1.0, 0.2);
  ASSERT_TRUE(all.ok) << all.message;
  EXPECT_EQ(all.grasps_outside_bin, std::vector<int>{0});
  std::vector<double> z = keptHeights(all, frame);
  ASSERT_GE(z.size(), 4u);
  std::vector<double> sorted = z;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_GT(sorted.front(), 0.15);
  size_t gap = 1;  // the widest gap among the middle half of the heights
  for (size_t i = sorted.size() / 4; i < 3 * sorted.size() / 4; ++i)
    if (i > 0 && sorted[i] - sorted[i - 1] > sorted[gap] - sorted[gap - 1]) gap = i;
  const double top = 0.5 * (sorted[gap] + sorted[gap - 1]);
  const double rim = 0.09, slack = 0.02;
  const TrayPerception bounded = perceiveShiftedBin(-0.15, top - rim - slack, slack);
  std::vector<double> expected;
  for (double h : z)
    if (h <= top) expected.push_back(h);
  ASSERT_GT(expected.size(), 0u);
  ASSERT_LT(expected.size(), z.size());
  EXPECT_EQ(keptHeights(bounded, frame), expected);
  EXPECT_EQ(bounded.grasps_per_capture, std::vector<int>{static_cast<int>(expected.size())});
  EXPECT_EQ(bounded.grasps_outside_bin,
            std::vector<int>{static_cast<int>(z.size() - expected.size())});
  EXPECT_NE(bounded.message.find("outside the bin dropped"), std::string::npos) << bounded.message;

  // Stated 0.15 m high, every grasp lies below the bin's floor: none is kept by default, and
  // all of them with a slack of 0.2 m.
  const TrayPerception high = perceiveShiftedBin(0.15, 0.1, 0.02);
  EXPECT_FALSE(high.ok);
  EXPECT_EQ(high.grasps_per_capture, std::vector<int>{0});
  EXPECT_GT(high.grasps_outside_bin.at(0), 0);
  EXPECT_NE(high.message.find("no grasp found"), std::string::npos) << high.message;
  const TrayPerception high_slack = perceiveShiftedBin(0.15, 0.1, 0.2);
  EXPECT_EQ(high_slack.grasps_outside_bin, std::vector<int>{0});
  EXPECT_EQ(high_slack.grasps_per_capture.at(0), high.grasps_outside_bin.at(0));
}

// A depth frame of uniform random values (0-65 m, as a broken sensor might give) yields no target:
// the grasps graspability finds in it lie far outside the bin.
TEST(SessionPerception, NoiseDepthGivesNoTarget) {
  io::Session s = io::loadSession(::baseplan::test::sourcePath("data/sessions/demo_random"));
  s.recordings.resize(1);  // bin1
  s.recordings[0].depth_frames.resize(1);
  cv::Mat noise(480, 640, CV_16UC1);
  cv::RNG rng(1);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 65536);
  const std::string path = ::baseplan::test::makeTempDir("baseplan_noise") + "/depth.png";
  ASSERT_TRUE(cv::imwrite(path, noise));
  s.recordings[0].depth_frames[0].image = path;
  SessionPerceptionOptions o;
  o.threads = 1;
  o.overlays = false;
  const TrayPerception t = perceiveSession(s, o).trays.at(0);
  EXPECT_FALSE(t.ok) << t.message;
  EXPECT_EQ(t.grasps_per_capture, std::vector<int>{0});
  EXPECT_GT(t.grasps_outside_bin.at(0), 0);
  // The check is what removes them: with the widest bounds (1 m above the rim) phantom grasps
  // remain.
  o.pile_above_rim = 1.0;
  o.bin_slack = 0.2;
  EXPECT_GT(perceiveSession(s, o).trays.at(0).grasps_per_capture.at(0), 0);
}

TEST(SessionPerception, NegativeThreadsAreRefused) {
  SessionPerceptionOptions o;
  o.threads = -1;
  EXPECT_NE(o.validate().find("threads"), std::string::npos);
}

TEST(SessionPerception, BinVolumeBoundsOutOfRangeAreRefused) {
  SessionPerceptionOptions o;
  EXPECT_EQ(o.validate(), "");
  o.pile_above_rim = -0.01;
  EXPECT_NE(o.validate().find("pile_above_rim"), std::string::npos);
  o.pile_above_rim = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(o.validate().find("pile_above_rim"), std::string::npos);
  o = {};
  o.bin_slack = 0.5;
  EXPECT_NE(o.validate().find("bin_slack"), std::string::npos);
}

}  // namespace
}  // namespace baseplan::session
