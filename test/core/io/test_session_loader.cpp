// Session loading: a hand-written session loads with the values written in it; each kind of bad
// session gives an InputError naming the file and the field.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>

#include "baseplan/common/error.h"
#include "baseplan/common/pose.h"
#include "baseplan/io/session.h"
#include "baseplan/robot/robot_model.h"
#include "test_utils/test_paths.h"

namespace baseplan::io {
namespace {

namespace fs = std::filesystem;

void writeFile(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

const char* kRecordings = R"(recordings:
  - tray: tray1
    placement: regular
    tag_images:
      - {image: tray1/tags.png, intrinsics: camera.yaml, camera_pose: [0.1, 0.2, 1.0, 0.3, -0.2, 0.5]}
    depth_frames:
      - {image: tray1/depth_0.png, intrinsics: camera.yaml, camera_pose: [0.1, 0.2, 1.0], scale: 0.0005}
  - tray: tray2
    placement: random
    tag_images:
      - {image: tray1/tags.png, intrinsics: camera.yaml, camera_pose: [0, 0, 1, 0, 0, 0]}
    depth_frames:
      - {image: tray1/depth_0.png, intrinsics: camera.yaml, camera_pose: [0, 0, 1, 0, 0, 0]}
      - {image: tray1/depth_0.png, intrinsics: camera.yaml, camera_pose: [0, 0, 1, 0, 0, 0]}
)";

/// A session folder with a two-tray scenario, a camera file and two image files (the loader only
/// checks that they exist), and session.yaml = `session`.
fs::path makeSession(const std::string& session, const std::string& scenario_extra = "") {
  const fs::path dir = fs::path(test::makeTempDir("session")) / "my_session";
  writeFile(dir / "scenario.yaml",
            "robot: {urdf: " + test::sourcePath("data/robots/fetch/fetch.urdf") +
                ", torso_height: 0.1}\n"
                "trays:\n"
                "  - {id: tray1, pose: [0.6, 0, 0.5], tag: {id: 3, pose: [0, 0.16, 0.05]}}\n"
                "  - {id: tray2, pose: [0.6, 0.6, 0.5]}\n"
                "sigma: 0.1\n" +
                scenario_extra);
  writeFile(dir / "camera.yaml", "image_width: 640\nimage_height: 480\n");
  writeFile(dir / "tray1" / "tags.png", "x");
  writeFile(dir / "tray1" / "depth_0.png", "x");
  writeFile(dir / "session.yaml", session);
  return dir;
}

std::string errorOf(const std::string& session) {
  const fs::path dir = makeSession(session);
  try {
    loadSession(dir.string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SessionLoader, ValidSessionHasTheWrittenValues) {
  const std::string text =
      std::string("name: demo\nscenario: scenario.yaml\n") +
      "database: {path: db/fetch.bpdb, joint_step: 0.5}\n" +
      "task: {scheme: updateR, update_stops: static, objects_per_round: 1, sigma: 0.05}\n" +
      kRecordings;
  const fs::path dir = makeSession(text);
  const Session s = loadSession(dir.string());
  EXPECT_EQ(s.name, "demo");
  EXPECT_EQ(fs::path(s.folder), dir);
  EXPECT_EQ(fs::path(s.source), dir / "session.yaml");
  ASSERT_EQ(s.scenario.trays.size(), 2u);
  EXPECT_EQ(s.scenario.trays[0].tag_id, 3);
  EXPECT_DOUBLE_EQ(s.scenario.sigma, 0.05);  // the task overrides the scenario's 0.1
  EXPECT_DOUBLE_EQ(s.scenario.robot.torso_height, 0.1);
  EXPECT_EQ(fs::path(s.database.path), dir / "db" / "fetch.bpdb");
  EXPECT_DOUBLE_EQ(s.database.joint_step, 0.5);
  EXPECT_DOUBLE_EQ(s.database.xyz_resolution, 0.1);  // default
  EXPECT_EQ(s.task.scheme, "updateR");
  EXPECT_EQ(s.task.update_stops, "static");
  EXPECT_EQ(s.task.objects_per_round, 1);

  ASSERT_EQ(s.recordings.size(), 2u);
  const TrayRecording* r1 = s.recording("tray1");
  const TrayRecording* r2 = s.recording("tray2");
  ASSERT_TRUE(r1 && r2);
  EXPECT_EQ(s.recording("tray3"), nullptr);
  EXPECT_EQ(r1->placement, Placement::kRegular);
  EXPECT_EQ(r2->placement, Placement::kRandom);
  EXPECT_STREQ(toString(r2->placement), "random");
  ASSERT_EQ(r1->tag_images.size(), 1u);
  ASSERT_EQ(r1->depth_frames.size(), 1u);
  EXPECT_EQ(r2->depth_frames.size(), 2u);
  EXPECT_EQ(fs::path(r1->tag_images[0].image), dir / "tray1" / "tags.png");
  EXPECT_EQ(fs::path(r1->tag_images[0].intrinsics), dir / "camera.yaml");
  // Pose: R = Rz(0.5) Ry(-0.2) Rx(0.3), built here from axis-angle products.
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  EXPECT_TRUE(r1->tag_images[0].X_MapCamera.linear().isApprox(R, 1e-12));
  EXPECT_TRUE(r1->tag_images[0].X_MapCamera.translation().isApprox(Eigen::Vector3d(0.1, 0.2, 1.0)));
  EXPECT_DOUBLE_EQ(r1->depth_frames[0].depth_scale, 0.0005);
  EXPECT_DOUBLE_EQ(r2->depth_frames[0].depth_scale, 0.001);  // default
  EXPECT_TRUE(r1->depth_frames[0].X_MapCamera.linear().isIdentity(1e-15));

  // The session file itself may be given instead of the folder.
  EXPECT_EQ(loadSession((dir / "session.yaml").string()).name, "demo");
}

TEST(SessionLoader, PlanningTaskMergesScenarioAndSession) {
  // The scenario's task, then the session's task field by field on top.
  const fs::path dir = makeSession(
      std::string("scenario: scenario.yaml\n") +
          "task: {scheme: all, p_min: 0.97, objective: expected_time, stop_overhead: 12}\n" +
          kRecordings,
      "task: {rule: probability, p_min: 0.9, recovery_time: 20, placement: max_probability}\n");
  const Session s = loadSession(dir.string());
  const scene::PlanningTask& t = s.scenario.task;
  EXPECT_EQ(t.rule, std::optional<std::string>("probability"));
  EXPECT_EQ(t.p_min, std::optional<double>(0.97));
  EXPECT_EQ(t.recovery_time, std::optional<double>(20));
  EXPECT_EQ(t.placement, std::optional<std::string>("max_probability"));
  EXPECT_EQ(t.objective, std::optional<std::string>("expected_time"));
  EXPECT_EQ(t.stop_overhead, std::optional<double>(12));
  EXPECT_FALSE(t.base_speed.has_value());
  EXPECT_FALSE(t.plan_p_min.has_value());
  // Bad values name the file and field.
  const std::string rule = errorOf(std::string("scenario: scenario.yaml\ntask: {rule: area}\n") +
                                   kRecordings);
  EXPECT_NE(rule.find("task.rule"), std::string::npos) << rule;
  const std::string p = errorOf(std::string("scenario: scenario.yaml\ntask: {p_min: 1.5}\n") +
                                kRecordings);
  EXPECT_NE(p.find("task.p_min: expected a probability in (0, 1]"), std::string::npos) << p;
  const std::string v =
      errorOf(std::string("scenario: scenario.yaml\ntask: {base_speed: 0}\n") + kRecordings);
  EXPECT_NE(v.find("task.base_speed"), std::string::npos) << v;
  const std::string scen = [&] {
    try {
      loadSession(makeSession(std::string("scenario: scenario.yaml\n") + kRecordings,
                              "task: {objective: cheapest}\n")
                      .string());
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  }();
  EXPECT_NE(scen.find("scenario.yaml: task.objective"), std::string::npos) << scen;
}

TEST(SessionLoader, DefaultsAndDefaultDatabasePath) {
  const std::string cache = test::makeTempDir("cache");
  setenv("BASEPLAN_CACHE_DIR", cache.c_str(), 1);
  const fs::path dir = makeSession(std::string("scenario: scenario.yaml\n") + kRecordings);
  const Session s = loadSession(dir.string());
  EXPECT_EQ(s.name, "my_session");  // the folder name
  EXPECT_EQ(s.task.scheme, "all");
  EXPECT_EQ(s.task.update_stops, "fewest");
  EXPECT_EQ(s.task.objects_per_round, 1);
  EXPECT_DOUBLE_EQ(s.scenario.sigma, 0.1);
  // The default database: in the cache dir, named by the parameters and the robot (torso 0.1).
  robot::RobotModelOptions o;
  o.fixed_joint_values["torso_lift_joint"] = 0.1;
  const auto model =
      robot::RobotModel::fromUrdfFile(test::sourcePath("data/robots/fetch/fetch.urdf"), o);
  EXPECT_EQ(model->name(), "fetch");  // <robot name="fetch"> of our URDF
  EXPECT_EQ(s.database.path, defaultDatabasePath(s.database, "fetch", model->hash()));
  EXPECT_EQ(fs::path(s.database.path).parent_path(), fs::path(cache));
  EXPECT_TRUE(std::regex_match(fs::path(s.database.path).filename().string(),
                               std::regex("fetch_[0-9a-f]{16}\\.bpdb")));
  // Another robot hash or another parameter: another file.
  DatabaseSettings d = s.database;
  EXPECT_NE(defaultDatabasePath(d, "fetch", model->hash() + 1), s.database.path);
  d.xyz_resolution = 0.05;
  EXPECT_NE(defaultDatabasePath(d, "fetch", model->hash()), s.database.path);
  // The file is named after the robot, the name made safe for a file name.
  const auto file = [&](const std::string& name) {
    return fs::path(defaultDatabasePath(s.database, name, model->hash())).filename().string();
  };
  const std::string hash = file("fetch").substr(5);  // "_<16 hex>.bpdb"
  EXPECT_EQ(file("UR5"), "ur5" + hash);
  EXPECT_EQ(file("my robot/../x"), "my_robot____x" + hash);
  EXPECT_EQ(file(""), "robot" + hash);
  EXPECT_EQ(file(std::string(60, 'a')), std::string(40, 'a') + hash);
  EXPECT_EQ(file("tiago-dual_v2"), "tiago-dual_v2" + hash);
  unsetenv("BASEPLAN_CACHE_DIR");
}

void expectError(const std::string& message, const std::vector<std::string>& parts) {
  EXPECT_NE(message.find("session.yaml: "), std::string::npos) << message;
  for (const std::string& p : parts) EXPECT_NE(message.find(p), std::string::npos) << message;
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const size_t i = s.find(from);
  EXPECT_NE(i, std::string::npos) << from;
  return s.replace(i, from.size(), to);
}

TEST(SessionLoader, MissingImageFile) {
  expectError(errorOf(std::string("scenario: scenario.yaml\n") +
                      replaced(kRecordings, "tray1/depth_0.png", "tray1/depth_9.png")),
              {"recordings[0].depth_frames[0].image", "a readable regular file", "depth_9.png",
               "no such file"});
}

TEST(SessionLoader, MissingScenarioFile) {
  expectError(errorOf(std::string("scenario: nowhere.yaml\n") + kRecordings),
              {"scenario: expected a readable regular file", "nowhere.yaml", "no such file"});
}

TEST(SessionLoader, UnknownTrayId) {
  expectError(errorOf(std::string("scenario: scenario.yaml\n") +
                      replaced(kRecordings, "tray: tray2", "tray: tray7")),
              {"recordings[1].tray", "a tray id of the scenario {tray1, tray2}", "\"tray7\""});
}

TEST(SessionLoader, DuplicateTray) {
  expectError(errorOf(std::string("scenario: scenario.yaml\n") +
                      replaced(kRecordings, "tray: tray2", "tray: tray1")),
              {"recordings[1].tray", "one recording per tray"});
}

TEST(SessionLoader, BadPlacement) {
  expectError(errorOf(std::string("scenario: scenario.yaml\n") +
                      replaced(kRecordings, "placement: random", "placement: heap")),
              {"recordings[1].placement", "expected regular | random", "got heap"});
}

TEST(SessionLoader, BadPose) {
  expectError(errorOf(std::string("scenario: scenario.yaml\n") +
                      replaced(kRecordings, "[0.1, 0.2, 1.0], scale", "[0.1, 0.2], scale")),
              {"recordings[0].depth_frames[0].camera_pose", "[x, y, z, roll, pitch, yaw]",
               "got [0.1, 0.2]"});
  expectError(errorOf(std::string("scenario: scenario.yaml\n") +
                      replaced(kRecordings, "[0.1, 0.2, 1.0], scale", "[0.1, a, 1], scale")),
              {"recordings[0].depth_frames[0].camera_pose"});
}

TEST(SessionLoader, BadNumbers) {
  expectError(errorOf(std::string("scenario: scenario.yaml\n") +
                      replaced(kRecordings, "scale: 0.0005", "scale: -1")),
              {"recordings[0].depth_frames[0].scale", "a positive number", "got -1"});
  expectError(
      errorOf(std::string("scenario: scenario.yaml\ntask: {objects_per_round: 2}\n") + kRecordings),
      {"task.objects_per_round", "1 (the update schemes pick one object per tray per round)",
       "got 2"});
  expectError(
      errorOf(std::string("scenario: scenario.yaml\ntask: {update_stops: most}\n") + kRecordings),
      {"task.update_stops", "fewest | static", "got most"});
  expectError(
      errorOf(std::string("scenario: scenario.yaml\ntask: {scheme: greedy}\n") + kRecordings),
      {"task.scheme", "all | updateR | updateT", "got greedy"});
}

TEST(SessionLoader, UnknownKeys) {
  expectError(errorOf(std::string("scenario: scenario.yaml\nrobots: x\n") + kRecordings),
              {"robots: expected one of the keys", "unknown key \"robots\""});
  expectError(errorOf(std::string("scenario: scenario.yaml\n") +
                      replaced(kRecordings, "scale: 0.0005", "scal: 0.0005")),
              {"recordings[0].depth_frames[0].scal", "unknown key \"scal\""});
  // A tag image has no depth scale.
  expectError(errorOf(std::string("scenario: scenario.yaml\n") +
                      replaced(kRecordings, "0.3, -0.2, 0.5]}", "0.3, -0.2, 0.5], scale: 1}")),
              {"recordings[0].tag_images[0].scale", "unknown key"});
}

TEST(SessionLoader, MissingOrEmptyRecordings) {
  expectError(errorOf("scenario: scenario.yaml\n"),
              {"recordings: expected a value, got a missing field"});
  expectError(errorOf("scenario: scenario.yaml\nrecordings: []\n"),
              {"recordings: expected at least one tray recording, got an empty list"});
  expectError(errorOf(std::string("scenario: scenario.yaml\n") +
                      replaced(kRecordings,
                               "    depth_frames:\n      - {image: tray1/depth_0.png, "
                               "intrinsics: camera.yaml, camera_pose: [0.1, 0.2, 1.0], scale: "
                               "0.0005}\n",
                               "    depth_frames: []\n")),
              {"recordings[0].depth_frames: expected at least one frame"});
}

// A tray seen by no tag image: the session states its pose instead (one of the two).
const char* kStatedPose = R"(recordings:
  - tray: tray2
    placement: random
    pose: [0.7, -0.3, 0.55, 0.1, -0.2, 1.2]
    depth_frames:
      - {image: tray1/depth_0.png, intrinsics: camera.yaml, camera_pose: [0, 0, 1, 0, 0, 0]}
)";

TEST(SessionLoader, StatedTrayPoseInsteadOfTagImages) {
  const fs::path dir = makeSession(std::string("scenario: scenario.yaml\n") + kStatedPose);
  const Session s = loadSession(dir.string());
  ASSERT_EQ(s.recordings.size(), 1u);
  const TrayRecording& r = s.recordings[0];
  EXPECT_TRUE(r.pose_stated);
  EXPECT_TRUE(r.tag_images.empty());
  // The written numbers, composed independently: R = Rz(yaw) Ry(pitch) Rx(roll).
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  EXPECT_LT((r.X_MapTray.linear() - R).norm(), 1e-12);
  EXPECT_LT((r.X_MapTray.translation() - Eigen::Vector3d(0.7, -0.3, 0.55)).norm(), 1e-15);
  // A recording with tag images states no pose.
  const Session t =
      loadSession(makeSession(std::string("scenario: scenario.yaml\n") + kRecordings).string());
  EXPECT_FALSE(t.recordings[0].pose_stated);
  EXPECT_EQ(t.recordings[0].tag_images.size(), 1u);
}

TEST(SessionLoader, StatedTrayPoseIsValidated) {
  const std::string head = "scenario: scenario.yaml\n";
  // Both, neither, a short pose, a non-number, a pose far outside any room.
  expectError(errorOf(head + replaced(kStatedPose, "    depth_frames:",
                                      "    tag_images:\n      - {image: tray1/tags.png, "
                                      "intrinsics: camera.yaml, camera_pose: [0, 0, 1]}\n"
                                      "    depth_frames:")),
              {"recordings[0]: expected either tag_images or pose", "got both"});
  expectError(errorOf(head + replaced(kStatedPose,
                                      "    pose: [0.7, -0.3, 0.55, 0.1, -0.2, 1.2]\n", "")),
              {"recordings[0].tag_images: expected tag images to localise the tray, or the "
               "tray's pose: [x, y, z, roll, pitch, yaw]",
               "got neither"});
  expectError(errorOf(head + replaced(kStatedPose, "[0.7, -0.3, 0.55, 0.1, -0.2, 1.2]",
                                      "[0.7, -0.3]")),
              {"recordings[0].pose: expected [x, y, z, roll, pitch, yaw]", "got [0.7, -0.3]"});
  expectError(errorOf(head + replaced(kStatedPose, "[0.7, -0.3, 0.55, 0.1, -0.2, 1.2]",
                                      "[0.7, north, 0.55, 0, 0, 0]")),
              {"recordings[0].pose"});
  expectError(errorOf(head + replaced(kStatedPose, "[0.7, -0.3, 0.55, 0.1, -0.2, 1.2]",
                                      "[5000, 0, 0.55, 0, 0, 0]")),
              {"recordings[0].pose", "|x|, |y|, |z| <= 1000 m"});
  expectError(errorOf(head + replaced(kStatedPose, "[0.7, -0.3, 0.55, 0.1, -0.2, 1.2]", "")),
              {"recordings[0].pose"});
}

TEST(SessionLoader, GraspabilitySettings) {
  const std::string head = "scenario: scenario.yaml\n";
  const Session none = loadSession(makeSession(head + kStatedPose).string());
  EXPECT_EQ(none.graspability.levels, 0);  // not stated: the perception options' values
  EXPECT_EQ(none.graspability.level_step, 0.0);
  const Session s = loadSession(
      makeSession(head + "graspability: {levels: 10, level_step: 0.015}\n" + kStatedPose).string());
  EXPECT_EQ(s.graspability.levels, 10);
  EXPECT_EQ(s.graspability.level_step, 0.015);
  expectError(errorOf(head + "graspability: {levels: 0}\n" + kStatedPose),
              {"graspability.levels", "got 0"});
  expectError(errorOf(head + "graspability: {levels: 2.5}\n" + kStatedPose),
              {"graspability.levels"});
  expectError(errorOf(head + "graspability: {level_step: 1}\n" + kStatedPose),
              {"graspability.level_step", "got 1"});
  EXPECT_LT(none.graspability.pile_above_rim, 0.0);  // not stated
  EXPECT_EQ(loadSession(
                makeSession(head + "graspability: {pile_above_rim: 0.25}\n" + kStatedPose).string())
                .graspability.pile_above_rim,
            0.25);
  expectError(errorOf(head + "graspability: {pile_above_rim: -0.1}\n" + kStatedPose),
              {"graspability.pile_above_rim", "got -0.1"});
  expectError(errorOf(head + "graspability: {pile_above_rim: 2}\n" + kStatedPose),
              {"graspability.pile_above_rim", "got 2"});
  expectError(errorOf(head + "graspability: {rotations: 8}\n" + kStatedPose),
              {"graspability.rotations", "unknown key \"rotations\""});
}

TEST(SessionLoader, MissingSessionFileAndMalformedYaml) {
  const std::string dir = test::makeTempDir("empty_session");
  try {
    loadSession(dir);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("session.yaml: file: expected a regular session YAML file, got no such file"),
              std::string::npos)
        << e.what();
  }
  expectError(errorOf("scenario: [unclosed\n"), {"malformed YAML"});
}

TEST(SessionLoader, BundledSessionsLoad) {
  const Session r = loadSession(test::sourcePath("data/sessions/demo_regular"));
  EXPECT_EQ(r.name, "demo_regular");
  EXPECT_EQ(r.recordings.size(), 4u);
  EXPECT_EQ(r.scenario.targetTrayIndices(), (std::vector<int>{0, 1, 3}));
  for (const TrayRecording& t : r.recordings) EXPECT_EQ(t.placement, Placement::kRegular);
  const Session d = loadSession(test::sourcePath("data/sessions/demo_random"));
  ASSERT_EQ(d.recordings.size(), 3u);
  for (const TrayRecording& t : d.recordings) {
    EXPECT_EQ(t.placement, Placement::kRandom);
    EXPECT_EQ(t.depth_frames.size(), 4u);
    EXPECT_TRUE(d.scenario.trays[d.scenario.trayIndex(t.tray_id)].objects.empty());
  }
}

}  // namespace
}  // namespace baseplan::io
