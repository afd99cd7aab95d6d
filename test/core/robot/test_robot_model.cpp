// Our Fetch URDF against the reference joint table, and the loader's errors on bad URDFs.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "baseplan/common/error.h"
#include "baseplan/robot/robot_model.h"
#include "test_utils/test_paths.h"

namespace baseplan::robot {
namespace {

using ::testing::HasSubstr;

std::shared_ptr<const RobotModel> loadFetch() {
  return RobotModel::fromUrdfFile(test::sourcePath("data/robots/fetch/fetch.urdf"));
}

std::vector<double> numbers(const std::string& text) {
  std::vector<double> v;
  std::istringstream in(text);
  for (double x; in >> x;) v.push_back(x);
  return v;
}

// One row of the table in ../shared/reference/fetch_kinematics.md.
struct ReferenceJoint {
  std::string type, parent, child;
  std::vector<double> origin, axis;
  std::string limits;
  double velocity = 0;
};

std::map<std::string, ReferenceJoint> readReferenceTable(const std::string& path) {
  std::map<std::string, ReferenceJoint> table;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| ", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line.substr(1));
    for (std::string cell; std::getline(ss, cell, '|');) {
      const auto b = cell.find_first_not_of(' '), e = cell.find_last_not_of(' ');
      cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
    }
    if (cells.size() < 7 || cells[0] == "joint" || cells[1] == "type" || cells[0].find("---") == 0)
      continue;
    if (cells[1] != "revolute" && cells[1] != "continuous" && cells[1] != "prismatic" &&
        cells[1] != "fixed")
      continue;
    ReferenceJoint j;
    j.type = cells[1];
    const auto arrow = cells[2].find(" → ");
    j.parent = cells[2].substr(0, arrow);
    j.child = cells[2].substr(arrow + std::string(" → ").size());
    j.origin = numbers(cells[3]);
    j.axis = numbers(cells[4]);
    j.limits = cells[5];
    j.velocity = cells.size() > 6 ? std::atof(cells[6].c_str()) : 0.0;
    table[cells[0]] = j;
  }
  return table;
}

TEST(RobotModel, JointTableMatchesTheReferenceFacts) {
  BASEPLAN_REQUIRE_SHARED_DATA(path, "../reference/fetch_kinematics.md");
  const auto table = readReferenceTable(path);
  ASSERT_GE(table.size(), 13u) << "could not read the joint table of " << path;
  const auto model = loadFetch();
  for (const auto& [name, ref] : table) {
    SCOPED_TRACE(name);
    const int j = model->jointIndex(name);
    ASSERT_GE(j, 0) << "joint missing from our URDF";
    const Joint& joint = model->joints()[j];
    EXPECT_EQ(model->links()[joint.parent_link].name, ref.parent);
    EXPECT_EQ(model->links()[joint.child_link].name, ref.child);
    ASSERT_EQ(ref.origin.size(), 3u);
    EXPECT_TRUE(joint.X_ParentJoint.translation().isApprox(
        Eigen::Vector3d(ref.origin[0], ref.origin[1], ref.origin[2]), 1e-6))
        << joint.X_ParentJoint.translation().transpose();
    EXPECT_TRUE(joint.X_ParentJoint.linear().isIdentity(1e-9)) << "the table lists rpy 0 0 0";
    const std::map<std::string, JointType> types = {{"revolute", JointType::kRevolute},
                                                    {"continuous", JointType::kContinuous},
                                                    {"prismatic", JointType::kPrismatic},
                                                    {"fixed", JointType::kFixed}};
    EXPECT_EQ(joint.type, types.at(ref.type));
    if (ref.type == "fixed") continue;
    ASSERT_EQ(ref.axis.size(), 3u);
    EXPECT_TRUE(joint.axis.isApprox(Eigen::Vector3d(ref.axis[0], ref.axis[1], ref.axis[2]), 1e-12));
    EXPECT_NEAR(joint.velocity, ref.velocity, 1e-9);
    if (ref.type == "continuous") {
      EXPECT_EQ(joint.lower, -M_PI);
      EXPECT_EQ(joint.upper, M_PI);
    } else {
      const auto slash = ref.limits.find('/');
      ASSERT_NE(slash, std::string::npos);
      EXPECT_NEAR(joint.lower, std::atof(ref.limits.substr(0, slash).c_str()), 1e-9);
      EXPECT_NEAR(joint.upper, std::atof(ref.limits.substr(slash + 1).c_str()), 1e-9);
    }
  }
}

TEST(RobotModel, ArmChainIsTheSevenArmJoints) {
  const auto model = loadFetch();
  const std::vector<std::string> expected = {
      "shoulder_pan_joint", "shoulder_lift_joint", "upperarm_roll_joint", "elbow_flex_joint",
      "forearm_roll_joint", "wrist_flex_joint",    "wrist_roll_joint"};
  EXPECT_EQ(model->armJointNames(), expected);
  EXPECT_TRUE(model->armJointIsContinuous(2));
  EXPECT_FALSE(model->armJointIsContinuous(3));
  EXPECT_EQ(model->links()[model->tipLink()].name, "gripper_link");
  // Links that do not move with the arm have no arm joint above them; the others their nearest
  // (an index into the arm's joints, whatever the URDF's joint order).
  EXPECT_EQ(model->armJointAbove(model->linkIndex("head_tilt_link")), -1);
  EXPECT_EQ(model->armJointAbove(model->linkIndex("torso_lift_link")), -1);
  EXPECT_EQ(model->armJointAbove(model->linkIndex("shoulder_pan_link")), 0);
  EXPECT_EQ(model->armJointAbove(model->linkIndex("elbow_flex_link")), 3);
  EXPECT_EQ(model->armJointAbove(model->linkIndex("wrist_flex_link")), 5);
  for (const char* rigid_with_tip :
       {"wrist_roll_link", "gripper_link", "l_gripper_finger_link", "r_gripper_finger_link"})
    EXPECT_EQ(model->armJointAbove(model->linkIndex(rigid_with_tip)), 6) << rigid_with_tip;
}

TEST(RobotModel, EveryLinkWithAMeshFreeShapeHasPrimitiveCollision) {
  const auto model = loadFetch();
  for (const char* name :
       {"base_link", "torso_lift_link", "shoulder_pan_link", "upperarm_roll_link",
        "wrist_roll_link", "gripper_link", "r_gripper_finger_link"}) {
    const int link = model->linkIndex(name);
    ASSERT_GE(link, 0) << name;
    EXPECT_FALSE(model->links()[link].collision.empty()) << name;
  }
}

TEST(RobotModel, HashChangesWithTorsoHeight) {
  RobotModelOptions raised;
  raised.fixed_joint_values["torso_lift_joint"] = 0.2;
  const auto a = loadFetch();
  const auto b = RobotModel::fromUrdfFile(test::sourcePath("data/robots/fetch/fetch.urdf"), raised);
  EXPECT_NE(a->hash(), b->hash());
  EXPECT_EQ(a->hash(), loadFetch()->hash());
}

TEST(RobotModel, BadUrdfsGiveClearErrors) {
  auto expectError = [](const std::function<void()>& f, const std::string& fragment) {
    try {
      f();
      ADD_FAILURE() << "expected an InputError mentioning '" << fragment << "'";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr(fragment));
    }
  };
  expectError([] { RobotModel::fromUrdfFile("/nonexistent/robot.urdf"); },
              "/nonexistent/robot.urdf: file: expected a regular URDF file, got no such file");
  expectError(
      [] { RobotModel::fromUrdfString("<robot name='r'><link name='a'>", {}, "broken.urdf"); },
      "broken.urdf: malformed URDF");
  expectError([] { RobotModel::fromUrdfString("not xml at all", {}, "text.urdf"); }, "<robot>");
  RobotModelOptions no_tip;
  no_tip.tip_link = "hand_link";
  expectError(
      [&] { RobotModel::fromUrdfFile(test::sourcePath("data/robots/fetch/fetch.urdf"), no_tip); },
      "tip_link: expected a link of the URDF, got 'hand_link'");
  RobotModelOptions torso_too_high;
  torso_too_high.fixed_joint_values["torso_lift_joint"] = 0.5;
  expectError(
      [&] {
        RobotModel::fromUrdfFile(test::sourcePath("data/robots/fetch/fetch.urdf"), torso_too_high);
      },
      "fixed_joint_values[torso_lift_joint]");
  // A link that is not below the root: urdfdom refuses two roots.
  const std::string two_roots =
      "<robot name='r'><link name='base_link'/><link name='other'/><link name='tip'/>"
      "<joint name='j' type='revolute'><parent link='other'/><child link='tip'/>"
      "<axis xyz='0 0 1'/><limit lower='-1' upper='1' effort='1' velocity='1'/></joint></robot>";
  RobotModelOptions tip;
  tip.tip_link = "tip";
  tip.fixed_joint_values.clear();
  tip.fixed_chain_joints.clear();
  expectError([&] { RobotModel::fromUrdfString(two_roots, tip, "two_roots.urdf"); },
              "two_roots.urdf");
  // No movable joint between root and tip.
  const std::string rigid =
      "<robot name='r'><link name='base_link'/><link name='tip'/>"
      "<joint name='j' type='fixed'><parent link='base_link'/><child link='tip'/></joint></robot>";
  expectError([&] { RobotModel::fromUrdfString(rigid, tip, "rigid.urdf"); },
              "no movable arm joint");
  // Meshes are not supported: only primitives.
  const std::string mesh =
      "<robot name='r'><link name='base_link'><collision><geometry><mesh "
      "filename='a.stl'/></geometry>"
      "</collision></link></robot>";
  // Meshes are read (robot/collision_mesh.h); a mesh that is not there is named.
  expectError([&] { RobotModel::fromUrdfString(mesh, tip, "mesh.urdf"); },
              "link 'base_link' collision mesh: expected a readable mesh file");
}

}  // namespace
}  // namespace baseplan::robot
