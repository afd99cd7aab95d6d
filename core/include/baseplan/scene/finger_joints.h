#pragma once
// The finger joints of a gripper (grasp/gripper.h) resolved against a robot model: the joints a
// grasp's opening width moves in the collision check (scene/collision_scene.h).

#include <optional>
#include <string>
#include <vector>

#include "baseplan/robot/robot_model.h"

namespace baseplan::scene {

/// The highest link joined to `link` by fixed joints only: links with the same anchor move as one
/// rigid body (a finger joint moves every link whose anchor is its child link).
int rigidAnchor(const robot::RobotModel& model, int link);

/// Joint indices of `names` in `model`. nullopt: every prismatic joint whose parent link is the
/// tip link (Fetch's two fingers). Each named joint must be a prismatic joint of the URDF that is
/// neither an arm joint nor on the root→tip path, and whose parent link is rigid with the tip link
/// (joined to it by fixed joints only). Throws InputError "finger_joints[i]: expected ..., got ..." (the caller
/// prefixes the source and the block).
std::vector<int> resolveFingerJoints(const robot::RobotModel& model,
                                     const std::optional<std::vector<std::string>>& names);

}  // namespace baseplan::scene
