// The gripper as configuration (robot.gripper; grasp/gripper.h): Fetch's block in its robot.yaml
// matches its URDF, the configured finger joints are the ones a grasp's opening moves (each an
// equal share), the opening range decides which sides of a box are grasped, and every bad gripper
// configuration is an InputError naming the file and the field.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <functional>

#include "baseplan/common/error.h"
#include "baseplan/robot/kinematics.h"
#include "baseplan/scene/collision_scene.h"
#include "baseplan/scene/robot_description.h"
#include "baseplan/scene/scenario_loader.h"
#include "test_utils/test_paths.h"

namespace baseplan::scene {
namespace {

using ::testing::HasSubstr;

std::string fetchDir() { return test::sourcePath("data/robots/fetch"); }

// One tray with a 0.04 x 0.06 x 0.05 m box; `robot_keys` and `grasp_keys` go into robot: and
// grasps:.
std::string scenarioWith(const std::string& robot_section, const std::string& grasp_keys = "") {
  return "name: t\nrobot: {" + robot_section + "}\n" +
         (grasp_keys.empty() ? "" : "grasps: {" + grasp_keys + "}\n") +
         "trays:\n  - id: tray1\n    pose: [0.62, 0, 0.56]\n"
         "    objects: [{id: o1, pose: [0, 0, 0.025], size: [0.04, 0.06, 0.05]}]\n";
}

std::string scenarioText(const std::string& robot_keys, const std::string& grasp_keys = "") {
  return scenarioWith("urdf: " + fetchDir() + "/fetch.urdf" + robot_keys, grasp_keys);
}

TEST(Gripper, FetchsBlockMatchesItsUrdf) {
  RobotSettings s;
  readRobotDescription(fetchDir() + "/robot.yaml", s);
  ASSERT_TRUE(s.gripper.finger_joints.has_value());
  EXPECT_EQ(*s.gripper.finger_joints,
            (std::vector<std::string>{"l_gripper_finger_joint", "r_gripper_finger_joint"}));
  EXPECT_THAT(s.gripper_source, HasSubstr("data/robots/fetch/robot.yaml"));
  // The closed gap from the URDF: the two finger joints' origins, each pad's inner face on its
  // link's origin, with the joints at 0 (no other collision shape on the finger links).
  s.urdf = fetchDir() + "/fetch.urdf";
  const auto model = loadRobot(s, "t.yaml");
  robot::RobotData data(*model);
  robot::forwardKinematics(*model, data, Eigen::VectorXd::Zero(model->armDof()));
  const auto& l = data.X_RootLink[model->linkIndex("l_gripper_finger_link")];
  const auto& r = data.X_RootLink[model->linkIndex("r_gripper_finger_link")];
  EXPECT_NEAR((l.translation() - r.translation()).norm(), s.gripper.closed_gap, 1e-12);
  // The tool frame is the grasp frame (x approach, y closing): the fingers close along its y.
  EXPECT_TRUE(s.gripper.X_GraspTip().isApprox(Eigen::Isometry3d::Identity(), 0));
  const Eigen::Vector3d closing =
      data.X_RootLink[model->tipLink()].linear().transpose() * (l.translation() - r.translation());
  EXPECT_NEAR(std::abs(closing.normalized().y()), 1.0, 1e-12);
}

// A 1 cm box beside Fetch's fingertips (gripper frame x in [-0.025, -0.015], z in +-0.005, y in
// [ylo, yhi]; the pads span x in [-0.06, 0], |z| <= 0.01315, the palm ends at x = -0.032), the arm
// at q = 0, no self-collision test: whether the fingers opened to 0.1 m reach it.
bool fingersFree(const std::optional<std::vector<std::string>>& fingers, double ylo, double yhi) {
  RobotSettings rs;
  readRobotDescription(fetchDir() + "/robot.yaml", rs);
  rs.urdf = fetchDir() + "/fetch.urdf";
  const auto model = loadRobot(rs, "t.yaml");
  robot::RobotData data(*model);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(model->armDof());
  robot::forwardKinematics(*model, data, q);
  const Eigen::Isometry3d X_BaseTip = data.X_RootLink[model->tipLink()];
  Scenario scenario;
  BoxShape box;
  box.id = "post";
  box.size = {0.01, yhi - ylo, 0.01};
  box.X_MapBox = X_BaseTip * Eigen::Translation3d(-0.02, 0.5 * (ylo + yhi), 0);
  scenario.boxes.push_back(box);
  CollisionOptions o;
  o.check_self_collision = false;
  o.finger_joints = fingers;
  o.closed_finger_gap = rs.gripper.closed_gap;
  const CollisionScene scene(model, scenario, AllowedCollisions{}, o);
  auto scratch = scene.makeScratch();
  validity::GraspContext grasp;
  grasp.opening_width = 0.1;
  return scene.isArmCollisionFree(Eigen::Isometry3d::Identity(), q, 0, grasp, *scratch);
}

TEST(Gripper, TheConfiguredFingerJointsOpenEachByAnEqualShare) {
  // Opening 0.1 m, closed gap 0.03085 m. l_gripper_finger_link moves along gripper -y.
  // Both fingers: each 0.03458 m, the left pad's faces at y = -0.05 and -0.0643.
  // The left finger alone: all of 0.06915 m clamped to its upper limit 0.05: faces at -0.065425
  // and -0.079725. No finger: the pads stay at the held value 0 (faces at -0.015425, -0.029725).
  const std::vector<std::string> both = {"l_gripper_finger_joint", "r_gripper_finger_joint"};
  const std::vector<std::string> left = {"l_gripper_finger_joint"};
  const std::vector<std::string> none = {};
  // A post at y in [-0.060, -0.055]: inside the left pad when both open, in the gap when the left
  // finger opens alone, beside the closed pads.
  EXPECT_FALSE(fingersFree(both, -0.060, -0.055));
  EXPECT_FALSE(fingersFree(std::nullopt, -0.060, -0.055));  // the tip's prismatic joints: both
  EXPECT_TRUE(fingersFree(left, -0.060, -0.055));
  EXPECT_TRUE(fingersFree(none, -0.060, -0.055));
  // A post at y in [-0.075, -0.070]: only the one finger that takes the whole travel reaches it.
  EXPECT_TRUE(fingersFree(both, -0.075, -0.070));
  EXPECT_FALSE(fingersFree(left, -0.075, -0.070));
  EXPECT_TRUE(fingersFree(none, -0.075, -0.070));
  // A post at y in [-0.028, -0.020]: inside the gap once open, hit by the pads held closed.
  EXPECT_TRUE(fingersFree(both, -0.028, -0.020));
  EXPECT_FALSE(fingersFree(none, -0.028, -0.020));
}

int graspCount(const std::string& robot_keys, const std::string& grasp_keys = "") {
  const Scenario s = loadScenarioFromString(scenarioText(robot_keys, grasp_keys), "/tmp", "g.yaml");
  const std::vector<grasp::GraspSet> g = modelBasedGrasps(s);
  return static_cast<int>(g.at(0).grasps.size());
}

TEST(Gripper, TheOpeningRangeDecidesWhichSidesAreGrasped) {
  // The box's horizontal widths are 0.04 and 0.06 m; with the clearance 0.01 m on each side the
  // openings are 0.06 and 0.08 m; yaw_count 1: one top-down grasp per fitting side.
  EXPECT_EQ(graspCount(""), 2);                                    // Fetch: [0, 0.1]
  EXPECT_EQ(graspCount(", gripper: {max_opening: 0.07}"), 1);      // only the 0.04 m side
  EXPECT_EQ(graspCount(", gripper: {max_opening: 0.055}"), 0);     // neither
  EXPECT_EQ(graspCount(", gripper: {min_opening: 0.05}"), 1);      // only the 0.06 m side
  EXPECT_EQ(graspCount(", gripper: {min_opening: 0.065}"), 0);     // neither
  // A scenario may ask for less than the gripper opens.
  EXPECT_EQ(graspCount("", "max_opening: 0.07"), 1);
  // In code: the tighter of the scenario's options and the robot's gripper.
  Scenario s = loadScenarioFromString(scenarioText(""), "/tmp", "g.yaml");
  s.robot.gripper.max_opening = 0.07;
  EXPECT_EQ(modelBasedGrasps(s).at(0).grasps.size(), 1u);
  s.robot.gripper.min_opening = 0.05;  // 0.04 too narrow, 0.06 + 0.02 too wide
  EXPECT_EQ(modelBasedGrasps(s).at(0).grasps.size(), 0u);
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Gripper, BadConfigurationNamesTheFileAndField) {
  const std::string dir = test::makeTempDir("baseplan_gripper");
  std::string fetch_keys;
  {
    std::ifstream in(fetchDir() + "/robot.yaml");
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind("gripper:", 0) == 0) break;  // Fetch's keys without its gripper block
      if (line.rfind("allowed_collisions:", 0) == 0 || line.rfind("urdf:", 0) == 0)
        continue;  // relative paths: given below
      fetch_keys += line + "\n";
    }
  }
  struct Case {
    std::string gripper;   // the block, in flow style
    std::string expected;  // the message after "<file>: "
  };
  const std::vector<Case> cases = {
      {"{finger_joints: [l_gripper_finger_joint, nope]}",
       "gripper.finger_joints[1]: expected a joint of the URDF, got 'nope'"},
      {"{finger_joints: [gripper_axis]}",
       "gripper.finger_joints[0]: expected a prismatic (movable, sliding) joint, got "
       "'gripper_axis', a fixed joint"},
      {"{finger_joints: [head_pan_joint]}",
       "gripper.finger_joints[0]: expected a prismatic (movable, sliding) joint, got "
       "'head_pan_joint', a revolute or continuous joint"},
      {"{finger_joints: [torso_lift_joint]}",
       "gripper.finger_joints[0]: expected a joint off the root->tip chain"},
      {"{finger_joints: [l_gripper_finger_joint, l_gripper_finger_joint]}",
       "gripper.finger_joints[1]: expected each joint once"},
      {"{min_opening: 0.2, max_opening: 0.1}",
       "gripper.min_opening: expected at most max_opening (0.1), got 0.2"},
      {"{max_opening: 0}", "gripper.max_opening: expected"},
      {"{closed_gap: -0.01}", "gripper.closed_gap: expected"},
      {"{approach_axis: x, closing_axis: -x}",
       "gripper.closing_axis: expected an axis orthogonal to approach_axis [1, 0, 0], got [-1, 0, 0]"},
      {"{approach_axis: [1, 1, 0]}", "gripper.approach_axis: expected a unit vector, got [1, 1, 0]"},
      {"{approach_axis: w}", "gripper.approach_axis: expected x, y, z, -x, -y, -z or [ax, ay, az], got 'w'"},
      {"{approach_axis: [0, 1]}", "gripper.approach_axis: expected"},
      {"{opening: 0.1}", "gripper.opening: expected one of the keys {"},
      {"[x]", "gripper: expected a mapping of gripper keys"},
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    SCOPED_TRACE(cases[i].gripper);
    // In a robot.yaml: the error names that file and its gripper.* field.
    const std::string yaml = dir + "/robot" + std::to_string(i) + ".yaml";
    std::ofstream(yaml) << "urdf: " << fetchDir() << "/fetch.urdf\n"
                        << "allowed_collisions: " << fetchDir() << "/allowed_collisions.yaml\n"
                        << fetch_keys << "gripper: " << cases[i].gripper << "\n";
    const std::string from_file = errorOf([&] {
      const Scenario s =
          loadScenarioFromString(scenarioWith("description: " + yaml), "/tmp", "s.yaml");
      loadScenarioRobot(s);
    });
    EXPECT_THAT(from_file, HasSubstr(yaml + ": " + cases[i].expected));
    // In a scenario's robot: section: the scenario and robot.gripper.*.
    const std::string from_scenario = errorOf([&] {
      const Scenario s = loadScenarioFromString(scenarioText(", gripper: " + cases[i].gripper),
                                                "/tmp", "s.yaml");
      loadScenarioRobot(s);
    });
    EXPECT_THAT(from_scenario, HasSubstr("s.yaml: robot." + cases[i].expected));
  }
  // A scenario's grasps.max_opening above the gripper's is refused, naming both.
  EXPECT_THAT(errorOf([&] {
                loadScenarioFromString(scenarioText(", gripper: {max_opening: 0.08}", "max_opening: 0.1"),
                                       "/tmp", "s.yaml");
              }),
              HasSubstr("s.yaml: grasps.max_opening: expected at most the gripper's max_opening "
                        "0.08 m (robot.gripper in s.yaml), got 0.1"));
}

}  // namespace
}  // namespace baseplan::scene
