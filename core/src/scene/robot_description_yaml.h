#pragma once
// Reading the robot keys shared by a description file (robot.yaml) and a scenario's robot:
// section (scene/robot_description.h). Internal to baseplan::scene.

#include <yaml-cpp/yaml.h>

#include <string>
#include <set>

#include "../common/yaml_reader.h"
#include "baseplan/scene/scene.h"

namespace baseplan::scene::robot_yaml {

/// The keys a description file may hold.
std::set<std::string> robotDescriptionKeys();

/// The URDF file a robot.urdf value names: a path (relative to the YAML file's folder), or
/// "package://NAME/REST", looked for as robot/collision_mesh.h's mesh files are (ancestor folders
/// named NAME of the YAML file, then $BASEPLAN_PACKAGE_PATH, then $ROS_PACKAGE_PATH), so that a
/// robot installed elsewhere (e.g. TIAGo from the example-robot-data wheel) can be named. Throws
/// InputError naming the field and the places searched.
std::string urdfFile(const baseplan::detail::YamlReader& r, const YAML::Node& n,
                     const std::string& field);

/// Reads the robot keys present in `n` (a mapping whose keys were checked by the caller) into
/// `settings`; `field` prefixes the field names in errors ("robot" in a scenario, "" in a
/// description file). held_joints and joint_values are merged per joint.
void readRobotKeys(const baseplan::detail::YamlReader& r, const YAML::Node& n,
                   const std::string& field, RobotSettings& settings);

}  // namespace baseplan::scene::robot_yaml
