// perceiveSession over the bundled sessions with the trays perceived one after the other
// (SessionPerceptionOptions::threads = 1, the reference) and side by side (2 and 4 threads): every
// tray's outcome, pose, boxes, grasps and the perceived scenario's objects are identical, bit for
// bit; and a session naming a tray the scenario lacks is refused with the same message whatever
// the threads. A tray whose pose the session states (no tag images) takes that pose as it is and is
// perceived in it exactly as a tag-localised tray at the same pose.
#include <gtest/gtest.h>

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

TEST(SessionPerception, NegativeThreadsAreRefused) {
  SessionPerceptionOptions o;
  o.threads = -1;
  EXPECT_NE(o.validate().find("threads"), std::string::npos);
}

}  // namespace
}  // namespace baseplan::session
