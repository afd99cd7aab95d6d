#pragma once
// A robot's allowed collisions from, and to, an SRDF file (MoveIt's Semantic Robot Description
// Format): the alternative to the allowed-collision YAML (scene/allowed_collisions.h) for robots
// that come with a MoveIt configuration.
//
// Read: every <disable_collisions link1="A" link2="B" reason="R"/> child of the top-level <robot>
// element becomes the pair (A, B, R) (names sorted within the pair; reason "srdf" when the
// attribute is absent; a pair given twice is kept once, with its first reason). Every other
// element (groups, end effectors, virtual joints, passive joints...) is ignored. Both links must
// be links of the robot model.
// Write: <robot name="..."> holding one <disable_collisions> per pair, with our reasons
// ("adjacent", "default", "always"), and a comment naming the generator.
// XML is parsed with TinyXML, the parser urdfdom (the URDF reader) uses.

#include <string>

#include "baseplan/robot/robot_model.h"
#include "baseplan/scene/allowed_collisions.h"

namespace baseplan::scene {

/// Reads the pairs of an SRDF file. Throws InputError naming the file and the field
/// ("disable_collisions[i].link1", ...) when the file is unreadable, is not well-formed XML (with
/// TinyXML's message and line), has no top-level <robot>, or a pair lacks a link or names a link
/// the model does not have.
AllowedCollisions loadSrdfAllowedCollisions(const std::string& path,
                                            const robot::RobotModel& model);
/// Same from SRDF text; `source` names it in errors.
AllowedCollisions parseSrdfAllowedCollisions(const std::string& xml,
                                             const robot::RobotModel& model,
                                             const std::string& source);

/// The SRDF text of `list` for the robot `robot_name`.
std::string srdfText(const AllowedCollisions& list, const std::string& robot_name);
/// Writes srdfText atomically. Throws InputError on I/O failure.
void saveSrdf(const std::string& path, const AllowedCollisions& list,
              const std::string& robot_name);
/// Whether `path` is a file saveSrdf wrote (it holds the generator's comment).
bool isGeneratedSrdf(const std::string& path);

}  // namespace baseplan::scene
