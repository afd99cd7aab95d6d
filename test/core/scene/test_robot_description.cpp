// The robot as configuration: Fetch's defaults come from data/robots/fetch/robot.yaml, a scenario's
// robot: keys override them, another root link re-expresses every pose, and bad configuration is
// an InputError naming the robot.* field.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "baseplan/common/error.h"
#include "baseplan/robot/kinematics.h"
#include "baseplan/scene/collision_scene.h"
#include "baseplan/scene/robot_description.h"
#include "baseplan/scene/scenario_loader.h"
#include "test_utils/test_paths.h"

namespace baseplan::scene {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string scenarioText(const std::string& urdf, const std::string& robot_keys) {
  return "name: t\nrobot: {urdf: " + urdf + robot_keys +
         "}\ntrays:\n  - id: tray1\n    pose: [0.62, 0, 0.56]\n"
         "    objects: [{id: o1, pose: [0, 0, 0.025], size: [0.04, 0.06, 0.05]}]\n";
}

std::string fetchUrdf() { return test::sourcePath("data/robots/fetch/fetch.urdf"); }

std::string loadError(const std::string& urdf, const std::string& keys) {
  try {
    const Scenario s = loadScenarioFromString(scenarioText(urdf, keys), "/tmp", "bad.yaml");
    loadScenarioRobot(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(RobotDescription, FetchScenarioTakesItsDefaultsFromRobotYaml) {
  const Scenario s = loadScenario(test::sourcePath("data/scenarios/paper_exp1.yaml"));
  EXPECT_THAT(s.robot.description, HasSubstr("data/robots/fetch/robot.yaml"));
  EXPECT_EQ(s.robot.root_link, "base_link");
  EXPECT_EQ(s.robot.tip_link, "gripper_link");
  EXPECT_EQ(s.robot.torso_joint, "torso_lift_joint");
  EXPECT_DOUBLE_EQ(s.robot.torso_height, 0.38);  // the scenario's shorthand over robot.yaml's 0
  const auto model = loadScenarioRobot(s);
  EXPECT_EQ(model->armJointNames(),
            (std::vector<std::string>{"shoulder_pan_joint", "shoulder_lift_joint",
                                      "upperarm_roll_joint", "elbow_flex_joint",
                                      "forearm_roll_joint", "wrist_flex_joint",
                                      "wrist_roll_joint"}));
  // The same robot as the hard-wired options of before (same hash: same databases, same caches).
  robot::RobotModelOptions before;
  before.fixed_joint_values["torso_lift_joint"] = 0.38;
  EXPECT_EQ(model->hash(), robot::RobotModel::fromUrdfFile(fetchUrdf(), before)->hash());
}

TEST(RobotDescription, ScenarioKeysOverrideAndExplicitArmJointsMatch) {
  const Scenario s = loadScenarioFromString(
      scenarioText(fetchUrdf(),
                   ", held_joints: {torso_lift_joint: 0.1}, joint_values: {head_tilt_joint: 0.3}, "
                   "arm_joints: [shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, "
                   "elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint]"),
      "/tmp", "over.yaml");
  EXPECT_DOUBLE_EQ(s.robot.torso_height, 0.1);
  const auto model = loadScenarioRobot(s);
  EXPECT_EQ(model->armDof(), 7);
  EXPECT_DOUBLE_EQ(model->heldJointValues()[model->jointIndex("torso_lift_joint")], 0.1);
  EXPECT_DOUBLE_EQ(model->heldJointValues()[model->jointIndex("head_tilt_joint")], 0.3);
}

TEST(RobotDescription, UrdfWithoutDescriptionNeedsItsTipLink) {
  const std::string dir = test::makeTempDir("baseplan_robot_description");
  fs::copy_file(fetchUrdf(), dir + "/robot.urdf");
  EXPECT_THAT(loadError(dir + "/robot.urdf", ""), HasSubstr("robot.tip_link: expected the tool"));
  // Given in the scenario instead, it is a 8-joint chain (torso not held) and refused as such.
  EXPECT_THAT(loadError(dir + "/robot.urdf", ", tip_link: gripper_link"),
              HasSubstr("robot.arm_joints: expected 6 or 7 arm joints"));
  // Holding the torso makes it Fetch's arm.
  const Scenario s = loadScenarioFromString(
      scenarioText(dir + "/robot.urdf",
                   ", tip_link: gripper_link, held_joints: {torso_lift_joint: 0.2}"),
      "/tmp", "own.yaml");
  EXPECT_EQ(loadScenarioRobot(s)->armDof(), 7);
  fs::remove_all(dir);
}

TEST(RobotDescription, BadConfigurationNamesTheField) {
  const std::string u = fetchUrdf();
  EXPECT_THAT(loadError(u, ", tip_link: nope"), HasSubstr("robot.tip_link: expected a link of"));
  EXPECT_THAT(loadError(u, ", root_link: nope"), HasSubstr("robot.root_link: expected a link of"));
  EXPECT_THAT(loadError(u, ", root_link: torso_fixed_link"),
              HasSubstr("robot.tip_link: expected a link below root_link 'torso_fixed_link'"));
  EXPECT_THAT(loadError(u, ", root_link: torso_lift_link"),
              HasSubstr("robot.root_link: expected a link joined to the URDF's root"));
  EXPECT_THAT(loadError(u, ", held_joints: {head_pan_joint: 0.0}"),
              HasSubstr("robot.held_joints (fixed_chain_joints): expected movable joints on the "
                        "path from 'base_link' to 'gripper_link', got 'head_pan_joint'"));
  EXPECT_THAT(loadError(u, ", held_joints: {shoulder_pan_joint: 0.0, wrist_roll_joint: 0.0}"),
              HasSubstr("robot.arm_joints: expected 6 or 7 arm joints"));
  EXPECT_THAT(loadError(u, ", tip_link: forearm_roll_link"),
              HasSubstr("robot.arm_joints: expected 6 or 7 arm joints between robot.root_link and "
                        "robot.tip_link (the reachability database and the IK need them), got 5"));
  EXPECT_THAT(loadError(u, ", arm_joints: [shoulder_pan_joint]"),
              HasSubstr("robot.arm_joints[1]: expected the movable joints"));
  EXPECT_THAT(loadError(u, ", arm_joints: []"),
              HasSubstr("robot.arm_joints: expected the arm's joint names (leave the key out for "
                        "the default arm), got an empty list"));
  EXPECT_THAT(loadError(u, ", joint_values: {nope_joint: 1}"),
              HasSubstr("robot.held_joints/joint_values[nope_joint]: expected a movable joint of the URDF"));
  EXPECT_THAT(loadError(u, ", held_joints: {torso_lift_joint: 0.9}"),
              HasSubstr("robot.held_joints/joint_values[torso_lift_joint]: expected a value in [0, "
                        "0.38615], got 0.9"));
  EXPECT_THAT(loadError(u, ", torso_joint: '', torso_height: 0.1"),
              HasSubstr("robot.torso_height: expected a robot with a torso_joint"));
  EXPECT_THAT(loadError(u, ", tip_lnk: gripper_link"), HasSubstr("tip_lnk"));
  EXPECT_THAT(loadError(u, ", footprint: {radius: 0}"),
              HasSubstr("robot.footprint.radius: expected a positive number"));
  EXPECT_THAT(loadError(u, ", footprint: {height: 11}"),
              HasSubstr("robot.footprint.height: expected a number in (0, 10] m, got 11"));
  EXPECT_THAT(loadError(u, ", footprint: {base_top: -1}"), HasSubstr("robot.footprint.base_top"));
  EXPECT_THAT(loadError(u, ", footprint: {radius: .nan}"), HasSubstr("robot.footprint.radius"));
  EXPECT_THAT(loadError(u, ", footprint: {radious: 0.2}"), HasSubstr("radious"));
  EXPECT_THAT(loadError(u, ", footprint: 0.3"),
              HasSubstr("robot.footprint: expected a mapping of footprint keys"));
}

TEST(RobotDescription, FootprintKeysMergeOverTheDescriptions) {
  // Fetch's robot.yaml states Fetch's footprint (the defaults); a scenario's keys replace the ones
  // they name and keep the others.
  const std::string u = fetchUrdf();
  const Scenario fetch = loadScenarioFromString(scenarioText(u, ""), "/tmp", "t.yaml");
  const BaseFootprint defaults;
  EXPECT_EQ(fetch.robot.footprint.radius, defaults.radius);
  EXPECT_EQ(fetch.robot.footprint.base_top, defaults.base_top);
  EXPECT_EQ(fetch.robot.footprint.upper_body_radius, defaults.upper_body_radius);
  EXPECT_EQ(fetch.robot.footprint.height, defaults.height);
  const Scenario s = loadScenarioFromString(
      scenarioText(u, ", footprint: {radius: 0.12, height: 1.6}"), "/tmp", "t.yaml");
  EXPECT_EQ(s.robot.footprint.radius, 0.12);
  EXPECT_EQ(s.robot.footprint.height, 1.6);
  EXPECT_EQ(s.robot.footprint.base_top, defaults.base_top);
  EXPECT_EQ(s.robot.footprint.upper_body_radius, defaults.upper_body_radius);
}

// A root link below the URDF's root: Fetch's URDF under a new root base_footprint (base_link fixed
// 5 cm above it, turned 0.3 rad) with root_link base_link gives every link the pose it has in the
// original URDF, and base_footprint the inverse of that offset.
TEST(RobotDescription, RootBelowTheUrdfRootReexpressesEveryPose) {
  std::ifstream in(fetchUrdf());
  std::string xml((std::istreambuf_iterator<char>(in)), {});
  const std::string footprint =
      "<link name=\"base_footprint\"/><joint name=\"footprint_joint\" type=\"fixed\">"
      "<parent link=\"base_footprint\"/><child link=\"base_link\"/>"
      "<origin xyz=\"0 0 0.05\" rpy=\"0 0 0.3\"/></joint>";
  const auto at = xml.find("<link ");
  ASSERT_NE(at, std::string::npos);
  xml.insert(at, footprint);
  robot::RobotModelOptions o;
  o.fixed_joint_values["torso_lift_joint"] = 0.2;
  const auto original = robot::RobotModel::fromUrdfFile(fetchUrdf(), o);
  const auto rerooted = robot::RobotModel::fromUrdfString(xml, o, "footprint.urdf");
  ASSERT_EQ(rerooted->links()[rerooted->rootLink()].name, "base_link");
  ASSERT_EQ(rerooted->armDof(), 7);
  robot::RobotData da(*original), db(*rerooted);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Eigen::VectorXd lo = original->armLower(), hi = original->armUpper();
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i) q[i] = lo[i] + u(rng) * (hi[i] - lo[i]);
    robot::forwardKinematics(*original, da, q);
    robot::forwardKinematics(*rerooted, db, q);
    for (size_t l = 0; l < original->links().size(); ++l) {
      const std::string& name = original->links()[l].name;
      EXPECT_TRUE(da.X_RootLink[l].isApprox(db.X_RootLink[rerooted->linkIndex(name)], 1e-12))
          << name;
    }
    EXPECT_TRUE(robot::tipPose(*original, q).isApprox(robot::tipPose(*rerooted, q), 1e-12));
  }
  Eigen::Isometry3d X_FootprintBase = Eigen::Isometry3d::Identity();
  X_FootprintBase.translation() = Eigen::Vector3d(0, 0, 0.05);
  X_FootprintBase.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_TRUE(db.X_RootLink[rerooted->linkIndex("base_footprint")].isApprox(
      X_FootprintBase.inverse(), 1e-12));
}

}  // namespace
}  // namespace baseplan::scene
