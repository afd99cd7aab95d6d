#include "baseplan/scene/robot_description.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>

#include "../common/yaml_reader.h"
#include "baseplan/common/error.h"
#include "baseplan/common/input_file.h"
#include "baseplan/robot/collision_mesh.h"
#include "baseplan/scene/finger_joints.h"
#include "robot_description_yaml.h"

namespace baseplan::scene {
namespace robot_yaml {
namespace {

using Reader = baseplan::detail::YamlReader;
namespace fs = std::filesystem;

constexpr std::size_t kMaxJoints = 1000;

std::map<std::string, double> jointMap(const Reader& r, const YAML::Node& n,
                                       const std::string& field) {
  if (!n.IsMap()) r.fail(field, "a mapping {joint name: value}", baseplan::detail::showYaml(n));
  if (n.size() > kMaxJoints) r.fail(field, "at most 1000 joints", std::to_string(n.size()));
  std::map<std::string, double> out;
  for (const auto& kv : n) {
    const std::string name = r.string(kv.first, field + " key");
    out[name] = r.number(kv.second, field + "." + name);
  }
  return out;
}

}  // namespace

std::string urdfFile(const Reader& r, const YAML::Node& n, const std::string& field) {
  const std::string value = r.string(n, field);
  if (value.rfind("package://", 0) != 0) return r.file(n, field);
  std::vector<std::string> searched;
  const std::string path = robot::resolveMeshPath(value, r.baseDir(), &searched);
  std::string places;
  for (const std::string& p : searched) places += (places.empty() ? "" : ", ") + p;
  if (path.empty())
    r.fail(field,
           "a URDF file (package:// is searched for in the folders above this file, "
           "$BASEPLAN_PACKAGE_PATH and $ROS_PACKAGE_PATH)",
           "'" + value + "', which is not there (searched: " +
               (places.empty() ? std::string("nowhere: no such package folder") : places) + ")");
  return fs::path(path).lexically_normal().string();
}

std::set<std::string> robotDescriptionKeys() {
  return {"urdf",         "root_link",   "tip_link",           "arm_joints", "held_joints",
          "joint_values", "torso_joint", "allowed_collisions", "base_height",
          "ignored_collision_links", "srdf", "gripper", "footprint"};
}

namespace {

// An axis of the tool frame: x, y, z, -x, -y, -z or three numbers.
Eigen::Vector3d axis(const Reader& r, const YAML::Node& n, const std::string& field) {
  if (n.IsScalar()) {
    const std::string v = n.as<std::string>();
    const std::vector<std::string> names = {"x", "y", "z", "-x", "-y", "-z"};
    for (size_t i = 0; i < names.size(); ++i)
      if (v == names[i]) {
        Eigen::Vector3d a = Eigen::Vector3d::Zero();
        a[static_cast<int>(i % 3)] = i < 3 ? 1.0 : -1.0;
        return a;
      }
    r.fail(field, "x, y, z, -x, -y, -z or [ax, ay, az]", "'" + v + "'");
  }
  const std::vector<double> v = r.numbers(n, field, 3, "a unit axis [ax, ay, az]");
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

void readGripper(const Reader& r, const YAML::Node& n, const std::string& field,
                 RobotSettings& s) {
  auto f = [&](const std::string& key) { return Reader::join(field, key); };
  if (!n.IsMap()) r.fail(field, "a mapping of gripper keys", baseplan::detail::showYaml(n));
  r.checkKeys(n, field,
              {"finger_joints", "closed_gap", "min_opening", "max_opening", "approach_axis",
               "closing_axis"});
  grasp::Gripper& g = s.gripper;
  if (n["finger_joints"]) {
    r.sequence(n["finger_joints"], f("finger_joints"));
    if (n["finger_joints"].size() > kMaxJoints)
      r.fail(f("finger_joints"), "at most 1000 joints", std::to_string(n["finger_joints"].size()));
    g.finger_joints = r.strings(n["finger_joints"], f("finger_joints"));
  }
  if (n["closed_gap"]) g.closed_gap = r.nonNegative(n["closed_gap"], f("closed_gap"));
  if (n["min_opening"]) g.min_opening = r.nonNegative(n["min_opening"], f("min_opening"));
  if (n["max_opening"]) g.max_opening = r.positive(n["max_opening"], f("max_opening"));
  if (n["approach_axis"]) g.approach_axis = axis(r, n["approach_axis"], f("approach_axis"));
  if (n["closing_axis"]) g.closing_axis = axis(r, n["closing_axis"], f("closing_axis"));
  // The merged block (a scenario's keys over its robot.yaml's) must hold together.
  if (const std::string e = g.validate(); !e.empty()) throw InputError(r.source() + ": " + Reader::join(field, e));
  s.gripper_source = r.source();
}

void readFootprint(const Reader& r, const YAML::Node& n, const std::string& field,
                   RobotSettings& s) {
  auto f = [&](const std::string& key) { return Reader::join(field, key); };
  if (!n.IsMap()) r.fail(field, "a mapping of footprint keys", baseplan::detail::showYaml(n));
  r.checkKeys(n, field, {"radius", "base_top", "upper_body_radius", "height"});
  BaseFootprint& b = s.footprint;
  if (n["radius"]) b.radius = r.positive(n["radius"], f("radius"));
  if (n["base_top"]) b.base_top = r.nonNegative(n["base_top"], f("base_top"));
  if (n["upper_body_radius"])
    b.upper_body_radius = r.nonNegative(n["upper_body_radius"], f("upper_body_radius"));
  if (n["height"]) b.height = r.positive(n["height"], f("height"));
  if (const std::string e = b.validate(); !e.empty())
    throw InputError(r.source() + ": " + Reader::join(field, e));
}

}  // namespace

void readRobotKeys(const Reader& r, const YAML::Node& n, const std::string& field,
                   RobotSettings& s) {
  auto f = [&](const std::string& key) { return Reader::join(field, key); };
  if (n["urdf"]) s.urdf = urdfFile(r, n["urdf"], f("urdf"));
  if (n["root_link"]) s.root_link = r.string(n["root_link"], f("root_link"));
  if (n["tip_link"]) s.tip_link = r.string(n["tip_link"], f("tip_link"));
  if (n["arm_joints"]) {
    r.sequence(n["arm_joints"], f("arm_joints"));
    if (n["arm_joints"].size() > kMaxJoints)
      r.fail(f("arm_joints"), "at most 1000 joints", std::to_string(n["arm_joints"].size()));
    if (n["arm_joints"].size() == 0)  // not "the default": that is the key left out
      r.fail(f("arm_joints"), "the arm's joint names (leave the key out for the default arm)",
             "an empty list");
    s.arm_joints = r.strings(n["arm_joints"], f("arm_joints"));
  }
  if (n["ignored_collision_links"]) {
    r.sequence(n["ignored_collision_links"], f("ignored_collision_links"));
    if (n["ignored_collision_links"].size() > kMaxJoints)
      r.fail(f("ignored_collision_links"), "at most 1000 links",
             std::to_string(n["ignored_collision_links"].size()));
    s.ignored_collision_links =
        r.strings(n["ignored_collision_links"], f("ignored_collision_links"));
  }
  if (n["held_joints"])
    for (const auto& [k, v] : jointMap(r, n["held_joints"], f("held_joints"))) s.held_joints[k] = v;
  if (n["joint_values"])
    for (const auto& [k, v] : jointMap(r, n["joint_values"], f("joint_values")))
      s.joint_values[k] = v;
  if (const YAML::Node t = n["torso_joint"])  // '' says the robot has no torso joint
    s.torso_joint = t.IsScalar() && t.as<std::string>().empty() ? "" : r.string(t, f("torso_joint"));
  if (n["allowed_collisions"])
    s.allowed_collisions = r.file(n["allowed_collisions"], f("allowed_collisions"));
  if (n["srdf"]) s.srdf = r.file(n["srdf"], f("srdf"));
  if (n["base_height"]) s.base_height = r.nonNegative(n["base_height"], f("base_height"));
  if (n["gripper"]) readGripper(r, n["gripper"], f("gripper"), s);
  if (n["footprint"]) readFootprint(r, n["footprint"], f("footprint"), s);
}

}  // namespace robot_yaml

void readRobotDescription(const std::string& path, RobotSettings& settings) {
  namespace fs = std::filesystem;
  const std::string text = readRegularFile(path, "robot description file", kMaxTextFileBytes);
  const std::string dir = fs::absolute(fs::path(path)).parent_path().string();
  const baseplan::detail::YamlReader r(path, dir);
  const YAML::Node root = baseplan::detail::parseStrictYaml(text, path);
  try {
    if (!root.IsMap()) r.fail("(top level)", "a mapping", baseplan::detail::showYaml(root));
    r.checkKeys(root, "", robot_yaml::robotDescriptionKeys());
    robot_yaml::readRobotKeys(r, root, "", settings);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": malformed YAML: " + e.what());
  }
  settings.description = fs::absolute(fs::path(path)).lexically_normal().string();
  if (settings.gripper_source == path) settings.gripper_source = settings.description;
  if (settings.torso_joint.size() && settings.held_joints.count(settings.torso_joint))
    settings.torso_height = settings.held_joints.at(settings.torso_joint);
}

robot::RobotModelOptions robotModelOptions(const RobotSettings& s) {
  robot::RobotModelOptions o;
  o.root_link = s.root_link;
  o.tip_link = s.tip_link;
  o.arm_joints = s.arm_joints;
  o.ignored_collision_links = s.ignored_collision_links;
  o.fixed_joint_values = s.joint_values;
  o.fixed_chain_joints.clear();
  std::map<std::string, double> held = s.held_joints;
  if (!s.torso_joint.empty()) held[s.torso_joint] = s.torso_height;
  for (const auto& [name, value] : held) {
    o.fixed_chain_joints.push_back(name);
    o.fixed_joint_values[name] = value;
  }
  return o;
}

std::shared_ptr<const robot::RobotModel> loadRobot(const RobotSettings& settings,
                                                   const std::string& source) {
  const std::string src = source.empty() ? std::string("<scenario>") : source;
  // Settings made in code with only a URDF (no tip link, no description read): the defaults of
  // the robot.yaml beside it, as a scenario file naming that URDF gets; the torso height stays.
  RobotSettings s = settings;
  if (s.tip_link.empty() && s.description.empty() && !s.urdf.empty()) {
    namespace fs = std::filesystem;
    const fs::path beside = fs::path(s.urdf).parent_path() / kRobotDescriptionFile;
    std::error_code ec;
    if (fs::is_regular_file(beside, ec)) {
      readRobotDescription(beside.string(), s);
      s.urdf = settings.urdf;  // the URDF given, not the description's urdf: key
      s.torso_height = settings.torso_height;
    }
  }
  if (s.urdf.empty()) throw InputError::field(src, "robot.urdf", "a URDF file", "none");
  if (s.tip_link.empty())
    throw InputError::field(src, "robot.tip_link",
                            "the tool frame's link (in the scenario or the robot's " +
                                std::string(kRobotDescriptionFile) + ")",
                            "none");
  for (const auto& [name, value] : s.joint_values)
    if (s.held_joints.count(name) || name == s.torso_joint)
      throw InputError::field(src, "robot.joint_values." + name,
                              "a joint not also in held_joints or torso_joint", "both");
  std::shared_ptr<const robot::RobotModel> model;
  try {
    model = robot::RobotModel::fromUrdfFile(s.urdf, robotModelOptions(s));
  } catch (const InputError& e) {
    // The model names the URDF and its option; say which robot.* key that option came from.
    std::string what = e.what();
    for (const auto& [option, key] :
         {std::pair<std::string, std::string>{"fixed_chain_joints", "held_joints"},
          {"fixed_joint_values", "held_joints/joint_values"}}) {
      const auto at = what.find(": " + option);
      if (at != std::string::npos)
        what.replace(at, option.size() + 2,
                     ": robot." + key + (option == "fixed_joint_values" ? "" : " (" + option + ")"));
    }
    for (const char* key : {"root_link", "tip_link", "arm_joints", "ignored_collision_links"}) {
      const auto at = what.find(std::string(": ") + key);
      if (at != std::string::npos) what.insert(at + 2, "robot.");
    }
    throw InputError(src + ": " + what);
  }
  std::string names;
  for (const std::string& n : model->armJointNames()) names += (names.empty() ? "" : ", ") + n;
  if (model->armDof() < 6 || model->armDof() > 7)
    throw InputError::field(src, "robot.arm_joints",
                            "6 or 7 arm joints between robot.root_link and robot.tip_link (the "
                            "reachability database and the IK need them)",
                            std::to_string(model->armDof()) + " (" + names + ")");
  for (int j : model->armJoints())
    if (model->joints()[j].type == robot::JointType::kPrismatic)
      throw InputError::field(src, "robot.arm_joints",
                              "revolute or continuous arm joints (hold a prismatic joint in "
                              "robot.held_joints)",
                              "the prismatic joint '" + model->joints()[j].name + "'");
  try {
    resolveFingerJoints(*model, s.gripper.finger_joints);
  } catch (const InputError& e) {
    // Name the file whose gripper block set the finger joints: the robot.yaml or the scenario.
    if (!s.gripper_source.empty() && s.gripper_source == s.description)
      throw InputError(s.gripper_source + ": gripper." + e.what() + " (the robot of " + src + ")");
    throw InputError(src + ": robot.gripper." + e.what());
  }
  return model;
}

}  // namespace baseplan::scene
