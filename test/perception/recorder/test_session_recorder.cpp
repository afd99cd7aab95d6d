// Synthetic session recording: the folder loads with io::loadSession; the rendered tags give the
// true tray poses through the tag detector and tray localiser; the regular trays' depth frames
// give the true boxes through cuboid fitting; random bins get one new pile per capture; the
// output is deterministic, atomic, and the bundled sessions are what record_session writes.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

#include "baseplan/common/error.h"
#include "baseplan/io/session.h"
#include "baseplan/perception/cuboid_fit.h"
#include "baseplan/perception/depth_io.h"
#include "baseplan/perception/session_recorder.h"
#include "baseplan/perception/tag_detector.h"
#include "baseplan/perception/tray_localizer.h"
#include "baseplan/scene/scenario_loader.h"
#include "test_utils/test_paths.h"

namespace baseplan::perception {
namespace {

namespace fs = std::filesystem;

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

double angleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

/// paper_exp1 recorded once with the default options (as data/sessions/demo_regular).
const fs::path& exp1Session() {
  static const fs::path dir = [] {
    const fs::path d = fs::path(test::makeTempDir("rec")) / "demo_regular";
    recordSession(scene::loadScenario(test::sourcePath("data/scenarios/paper_exp1.yaml")),
                  d.string());
    return d;
  }();
  return dir;
}

TEST(SessionRecorder, OutputLoadsWithLoadSession) {
  const scene::Scenario truth =
      scene::loadScenario(test::sourcePath("data/scenarios/paper_exp1.yaml"));
  const io::Session s = io::loadSession(exp1Session().string());
  EXPECT_EQ(s.name, "demo_regular");
  ASSERT_EQ(s.recordings.size(), 4u);
  ASSERT_EQ(s.scenario.trays.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    const io::TrayRecording& r = s.recordings[i];
    EXPECT_EQ(r.tray_id, truth.trays[i].id);
    EXPECT_EQ(r.placement, io::Placement::kRegular);
    ASSERT_EQ(r.tag_images.size(), 1u);
    ASSERT_EQ(r.depth_frames.size(), 1u);
    // The scenario copy: same trays and objects, a tag added on each tray.
    const scene::Tray& t = s.scenario.trays[i];
    EXPECT_TRUE(t.X_MapTray.isApprox(truth.trays[i].X_MapTray, 1e-12));
    EXPECT_EQ(t.objects.size(), 12u);
    EXPECT_EQ(t.tag_id, static_cast<int>(i) + 1);
    // The tag sits on the outer face of the front (-y) wall, facing the robot (tag z = -y_tray).
    const Eigen::Isometry3d X_TrayTag = t.X_TagTray.inverse();
    EXPECT_NEAR(X_TrayTag.translation().y(), -0.5 * t.size.y() - 0.0005, 1e-9);
    EXPECT_TRUE(X_TrayTag.linear().col(2).isApprox(-Eigen::Vector3d::UnitY(), 1e-9));
    // Tag camera 1.05 m high, 0.7 m in front of the tray (robot faces Map +x); depth camera
    // 1.45 m high, 0.5 m in front; optical axes through the tray centre.
    const Eigen::Vector3d c = t.X_MapTray.translation();
    for (const auto& [X_MC, height, distance] :
         {std::tuple{r.tag_images[0].X_MapCamera, 1.05, 0.7},
          std::tuple{r.depth_frames[0].X_MapCamera, 1.45, 0.5}}) {
      EXPECT_NEAR(X_MC.translation().z(), height, 1e-8);
      EXPECT_NEAR(X_MC.translation().x(), c.x() - distance, 1e-8);
      EXPECT_NEAR(X_MC.translation().y(), c.y(), 1e-8);
      const Eigen::Vector3d axis = X_MC.linear().col(2);
      EXPECT_LT((X_MC.translation() + axis * axis.dot(c - X_MC.translation()) - c).norm(), 1e-8);
    }
  }
  // The robot URDF by a relative path (resolved by loadScenario).
  EXPECT_TRUE(
      fs::equivalent(s.scenario.robot.urdf, test::sourcePath("data/robots/fetch/fetch.urdf")));
  EXPECT_NE(readAll(exp1Session() / "scenario.yaml").find("urdf: ../"), std::string::npos);
  // Intrinsics file: the Primesense-like camera.
  const CameraIntrinsics K = loadCameraIntrinsics(s.recordings[0].tag_images[0].intrinsics);
  EXPECT_EQ(K.width, 640);
  EXPECT_EQ(K.height, 480);
  EXPECT_DOUBLE_EQ(K.fx, 525.0);
}

TEST(SessionRecorder, TagsGiveTheTrueTrayPoses) {
  const scene::Scenario truth =
      scene::loadScenario(test::sourcePath("data/scenarios/paper_exp1.yaml"));
  const io::Session s = io::loadSession(exp1Session().string());
  const TagDetector detector;
  for (size_t i = 0; i < s.recordings.size(); ++i) {
    const io::CameraFrame& f = s.recordings[i].tag_images[0];
    const scene::Tray& t = s.scenario.trays[i];
    const cv::Mat image = cv::imread(f.image, cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(image.empty());
    const auto detections = detector.detect(image);
    ASSERT_EQ(detections.size(), 1u) << t.id;
    EXPECT_EQ(detections[0].id, t.tag_id);
    const TrayLocalizer localizer({{t.tag_id, TrayTag{t.tag_size, t.X_TagTray}}});
    const TrayLocalization loc =
        localizer.localize(detections, loadCameraIntrinsics(f.intrinsics), f.X_MapCamera,
                           Eigen::Isometry3d::Identity(), image);
    ASSERT_TRUE(loc.ok()) << loc.message;
    const Eigen::Isometry3d& X_true = truth.trays[i].X_MapTray;
    const double dp = (loc.X_BaseTray.translation() - X_true.translation()).norm();
    const double da = angleBetween(loc.X_BaseTray.linear(), X_true.linear());
    EXPECT_LT(dp, 0.005) << t.id;
    EXPECT_LT(da, 0.5 * M_PI / 180) << t.id;
    std::printf("%s: tray from tag: %.2f mm, %.3f deg\n", t.id.c_str(), dp * 1e3, da * 180 / M_PI);
  }
}

TEST(SessionRecorder, RegularDepthGivesTheTrueBoxes) {
  const io::Session s = io::loadSession(exp1Session().string());
  for (size_t i = 0; i < s.recordings.size(); ++i) {
    const scene::Tray& t = s.scenario.trays[i];  // objects in the copy = the true boxes
    const io::CameraFrame& f = s.recordings[i].depth_frames[0];
    const CameraIntrinsics K = loadCameraIntrinsics(f.intrinsics);
    const cv::Mat depth = loadDepth(f.image, K);
    const Eigen::Isometry3d X_TrayCamera = t.X_MapTray.inverse() * f.X_MapCamera;
    const Eigen::Vector2d inner(t.size.x() - 2 * t.wall_thickness,
                                t.size.y() - 2 * t.wall_thickness);
    const CuboidFitResult r = fitCuboids(depth, K, X_TrayCamera, inner);
    ASSERT_EQ(r.status, CuboidFitStatus::kOk) << r.message;
    EXPECT_EQ(r.cuboids.size(), t.objects.size());
    int matched = 0;
    for (const scene::TrayObject& o : t.objects) {
      const FittedCuboid* best = nullptr;
      for (const FittedCuboid& c : r.cuboids)
        if (!best || (c.X_TrayBox.translation() - o.X_TrayObject.translation()).norm() <
                         (best->X_TrayBox.translation() - o.X_TrayObject.translation()).norm())
          best = &c;
      ASSERT_NE(best, nullptr);
      const Eigen::Vector3d d = best->X_TrayBox.translation() - o.X_TrayObject.translation();
      // Footprint: fitted length >= width; the true box is 0.04 (x) x 0.06 (y) x 0.05.
      const Eigen::Vector3d size_true(std::max(o.size.x(), o.size.y()),
                                      std::min(o.size.x(), o.size.y()), o.size.z());
      if (d.head<2>().norm() < 0.005 && (best->size - size_true).cwiseAbs().maxCoeff() < 0.006)
        ++matched;
      else
        ADD_FAILURE() << t.id << "/" << o.id << ": centre off by " << d.transpose() << ", size "
                      << best->size.transpose();
    }
    EXPECT_EQ(matched, static_cast<int>(t.objects.size()));
  }
}

TEST(SessionRecorder, RandomBinsGetANewPilePerCapture) {
  const scene::Scenario sc =
      scene::loadScenario(test::sourcePath("data/scenarios/demo_random.yaml"));
  SessionRecorderOptions o;
  o.random_trays = {"bin1", "bin2"};
  o.captures = 2;
  o.pile.part_count = 8;
  const fs::path dir = fs::path(test::makeTempDir("rec_random")) / "rnd";
  const SessionRecordResult res = recordSession(sc, dir.string(), o);
  EXPECT_EQ(res.tag_images, 3);
  EXPECT_EQ(res.depth_frames, 2 * 2 + 1);
  EXPECT_GT(res.pile_parts, 2 * 2 * 4);
  const io::Session s = io::loadSession(dir.string());
  ASSERT_EQ(s.recordings.size(), 3u);
  EXPECT_EQ(s.recordings[0].placement, io::Placement::kRandom);
  EXPECT_EQ(s.recordings[2].placement, io::Placement::kRegular);
  ASSERT_EQ(s.recordings[0].depth_frames.size(), 2u);
  // Overhead camera: 0.8 m above the bin floor, looking straight down.
  const Eigen::Isometry3d& X_MC = s.recordings[0].depth_frames[0].X_MapCamera;
  const Eigen::Vector3d c = sc.trays[0].X_MapTray.translation();
  EXPECT_TRUE(X_MC.translation().isApprox(c + Eigen::Vector3d(0, 0, 0.8), 1e-8));
  EXPECT_TRUE(X_MC.linear().col(2).isApprox(-Eigen::Vector3d::UnitZ(), 1e-8));
  // Two captures of one bin see different piles: the bin's interior differs by far more than the
  // 1 mm noise; an empty bin (bin3 is regular and empty) sees its floor.
  const CameraIntrinsics K = loadCameraIntrinsics(s.recordings[0].depth_frames[0].intrinsics);
  const cv::Mat d0 = loadDepth(s.recordings[0].depth_frames[0].image, K);
  const cv::Mat d1 = loadDepth(s.recordings[0].depth_frames[1].image, K);
  int differ = 0, pile = 0;
  const cv::Rect centre(320 - 60, 240 - 60, 120, 120);  // inside the bin (0.8 m: 1.5 mm/px)
  for (int v = centre.y; v < centre.y + centre.height; ++v)
    for (int u = centre.x; u < centre.x + centre.width; ++u) {
      const float a = d0.at<float>(v, u), b = d1.at<float>(v, u);
      if (std::isfinite(a) && std::isfinite(b) && std::abs(a - b) > 0.01) ++differ;
      if (std::isfinite(a) && a < 0.8 - 0.01) ++pile;  // above the bin floor
    }
  EXPECT_GT(differ, 1000);
  EXPECT_GT(pile, 1000);
  // Random bins list no objects in the scenario copy; the piles are in the ground truth.
  EXPECT_TRUE(s.scenario.trays[0].objects.empty());
  EXPECT_NE(readAll(dir / "ground_truth.json").find("\"captures\""), std::string::npos);
}

TEST(SessionRecorder, DeterministicAndAtomic) {
  const scene::Scenario sc =
      scene::loadScenario(test::sourcePath("data/scenarios/demo_random.yaml"));
  SessionRecorderOptions o;
  o.random_trays = {"bin2"};
  o.captures = 1;
  o.pile.part_count = 6;
  o.name = "det";
  const fs::path root = test::makeTempDir("rec_det");
  recordSession(sc, (root / "a").string(), o);
  recordSession(sc, (root / "b").string(), o);
  o.seed = 2;
  recordSession(sc, (root / "c").string(), o);
  for (const char* f : {"session.yaml", "scenario.yaml", "camera.yaml", "ground_truth.json",
                        "bin1/tags.png", "bin2/depth_0.png", "bin3/depth_0.png"})
    EXPECT_EQ(readAll(root / "a" / f), readAll(root / "b" / f)) << f;
  EXPECT_NE(readAll(root / "a" / "bin2/depth_0.png"), readAll(root / "c" / "bin2/depth_0.png"));
  // A previous recording (its marker lists everything in it) is replaced whole: "b" becomes
  // what seed 2 records, as "c".
  recordSession(sc, (root / "b").string(), o);
  EXPECT_EQ(readAll(root / "b" / "bin2/depth_0.png"), readAll(root / "c" / "bin2/depth_0.png"));
  // A folder holding a file the recorder did not write is refused and left as it was.
  { std::ofstream(root / "a" / "notes.txt") << "mine"; }
  const std::string before = readAll(root / "a" / "session.yaml");
  EXPECT_THROW(recordSession(sc, (root / "a").string(), o), InputError);
  EXPECT_EQ(readAll(root / "a" / "session.yaml"), before);
  // Bad input (an unknown random tray) leaves no folder behind; nothing temporary remains.
  o.random_trays = {"bin9"};
  EXPECT_THROW(recordSession(sc, (root / "d").string(), o), InputError);
  int entries = 0;
  for (const auto& e : fs::directory_iterator(root)) {
    ++entries;
    EXPECT_EQ(e.path().filename().string().find(".baseplan-tmp-"), std::string::npos) << e.path();
  }
  EXPECT_EQ(entries, 3);  // a, b, c
  // With overwrite the recording is written into "a" anyway, and notes.txt is kept.
  o.random_trays = {"bin2"};
  o.overwrite = true;
  recordSession(sc, (root / "a").string(), o);
  EXPECT_EQ(readAll(root / "a" / "bin2/depth_0.png"), readAll(root / "c" / "bin2/depth_0.png"));
  EXPECT_EQ(readAll(root / "a" / "notes.txt"), "mine");
}

TEST(SessionRecorder, BundledDemoRegularIsWhatRecordSessionWrites) {
  const fs::path bundled = test::sourcePath("data/sessions/demo_regular");
  ASSERT_TRUE(fs::exists(bundled / "session.yaml"));
  const io::Session s = io::loadSession(bundled.string());
  EXPECT_EQ(s.recordings.size(), 4u);
  EXPECT_EQ(s.scenario.targetTrayIndices(), (std::vector<int>{0, 1, 3}));
  EXPECT_TRUE(s.scenario.has_start && s.scenario.has_goal);
  EXPECT_TRUE(
      fs::equivalent(s.scenario.robot.urdf, test::sourcePath("data/robots/fetch/fetch.urdf")));
  // Regenerated with the same (default) options: identical session file and images.
  for (const char* f : {"session.yaml", "camera.yaml", "ground_truth.json"})
    EXPECT_EQ(readAll(exp1Session() / f), readAll(bundled / f)) << f;
  for (const io::TrayRecording& r : s.recordings)
    for (const auto* frames : {&r.tag_images, &r.depth_frames})
      for (const io::CameraFrame& f : *frames) {
        const fs::path rel = fs::path(f.image).lexically_relative(bundled);
        // Decoded pixels compared (PNG bytes may differ with another zlib).
        const cv::Mat a = cv::imread((exp1Session() / rel).string(), cv::IMREAD_UNCHANGED);
        const cv::Mat b = cv::imread(f.image, cv::IMREAD_UNCHANGED);
        ASSERT_FALSE(a.empty() || b.empty()) << rel;
        ASSERT_EQ(a.type(), b.type()) << rel;
        ASSERT_EQ(a.size(), b.size()) << rel;
        EXPECT_EQ(cv::countNonZero(a.reshape(1) != b.reshape(1)), 0) << rel;
      }
}

TEST(SessionRecorder, BundledDemoRandomLoads) {
  const io::Session s = io::loadSession(test::sourcePath("data/sessions/demo_random"));
  ASSERT_EQ(s.recordings.size(), 3u);
  for (const io::TrayRecording& r : s.recordings) {
    EXPECT_EQ(r.placement, io::Placement::kRandom);
    EXPECT_EQ(r.depth_frames.size(), 4u);  // Rand/ALL from four captures per bin
  }
}

}  // namespace
}  // namespace baseplan::perception
