#pragma once
// The robot as configuration: a robot's description file (robot.yaml) and the scenario's robot:
// section, turned into a RobotModel.
//
// A description file states a robot's defaults once, beside its URDF (data/robots/fetch/robot.yaml
// is Fetch's). Keys (all optional; relative paths are resolved against the file's folder; lengths
// m, angles rad):
//
//   urdf: fetch.urdf                      # used when the scenario names no URDF
//   root_link: base_link                  # the arm's base frame; default the URDF's root link
//   tip_link: gripper_link                # the tool frame's link (here or in the scenario)
//   arm_joints: [shoulder_pan_joint, ...] # default: the movable root→tip joints not held
//   held_joints: {torso_lift_joint: 0.0}  # joints on the root→tip path held at a value
//   joint_values: {head_tilt_joint: 0.0}  # other movable joints (default 0, clamped to limits)
//   torso_joint: torso_lift_joint         # the held joint that robot.torso_height sets
//   allowed_collisions: allowed_collisions.yaml
//   srdf: robot.srdf                      # MoveIt SRDF: its disable_collisions pairs are allowed
//   base_height: 0.004975                 # root link above the floor [m]
//   ignored_collision_links: [hand_safety_box]  # links whose <collision> is not used
//   gripper: {finger_joints: [...], closed_gap: 0.03085, min_opening: 0, max_opening: 0.1,
//             approach_axis: x, closing_axis: y}   # grasp/gripper.h; keys merged one by one
//   footprint: {radius: 0.30, base_top: 0.38, upper_body_radius: 0.10, height: 1.10}
//                                         # the base on the floor, for routes (scene.h
//                                         # BaseFootprint); keys merged one by one
//
// A scenario's (or session scenario's) robot: section takes the same keys plus `description`,
// `torso_height` and `padding`; its keys override the description's (held_joints and joint_values
// per joint). The description read is robot.description when given, else robot.yaml in the URDF's
// folder when that exists, else none. So a scenario that names data/robots/fetch/fetch.urdf gets
// Fetch's chain without saying so, and another robot needs a robot.yaml beside its URDF or the keys
// in its scenario.

#include <memory>
#include <string>

#include "baseplan/robot/robot_model.h"
#include "baseplan/scene/scene.h"

namespace baseplan::scene {

/// Name of the description file looked for beside a URDF.
inline constexpr const char* kRobotDescriptionFile = "robot.yaml";

/// Reads a description file into `settings` (keys it gives replace the values there). Throws
/// InputError naming the file and field (unknown key, wrong type, unreadable referenced file).
void readRobotDescription(const std::string& path, RobotSettings& settings);

/// The RobotModelOptions for the settings: root/tip links, the arm joints, the held chain joints
/// (held_joints, with torso_joint at torso_height) and every other joint value.
robot::RobotModelOptions robotModelOptions(const RobotSettings& settings);

/// The robot the settings describe (settings made in code with a URDF and no tip link take the
/// robot.yaml beside the URDF, keeping their torso_height), checked as a planning arm: the URDF
/// loads (robot/
/// robot_model.h's checks), the arm has 6 or 7 revolute or continuous joints, the gripper's finger
/// joints are finger joints (scene/finger_joints.h). Every failure is an InputError
/// "<source>: robot.<field>: expected ..., got ...", `source` naming the scenario file (a finger
/// joint error of a robot.yaml's gripper block names that file and its gripper.* field).
std::shared_ptr<const robot::RobotModel> loadRobot(const RobotSettings& settings,
                                                   const std::string& source);

}  // namespace baseplan::scene
