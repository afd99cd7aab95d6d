#pragma once
// The project's Fetch model for tests, with the torso held at a given height (header only: tests
// that include it link baseplan::robot).

#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <string>

#include "baseplan/robot/robot_model.h"
#include "test_utils/test_paths.h"

namespace baseplan::test {

/// data/robots/fetch/fetch.urdf with torso_lift_joint held at `torso` [m].
inline std::shared_ptr<const robot::RobotModel> fetchWithTorso(double torso = 0.0) {
  robot::RobotModelOptions options;
  options.fixed_joint_values["torso_lift_joint"] = torso;
  return robot::RobotModel::fromUrdfFile(sourcePath("data/robots/fetch/fetch.urdf"), options);
}

/// The text of data/robots/fetch/fetch.urdf.
inline std::string fetchUrdfText() {
  std::ifstream in(sourcePath("data/robots/fetch/fetch.urdf"));
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// fetch.urdf without the head camera's three frames and the bellows (links and joints): the same
/// arm, its first joint (shoulder_pan_joint) now the 7th joint of the URDF's tree (index 6, the
/// arm's last index) instead of the 11th. Empty when one of them is not found as written.
inline std::string fetchUrdfWithoutHeadFramesAndBellows() {
  std::string urdf = fetchUrdfText();
  for (const char* pattern :
       {R"(<link name="bellows_link">[\s\S]*?</link>)",
        R"(<joint name="bellows_joint"[\s\S]*?</joint>)", R"(<link name="head_camera_link"/>)",
        R"(<joint name="head_camera_joint"[\s\S]*?</joint>)",
        R"(<link name="head_camera_depth_frame"/>)",
        R"(<joint name="head_camera_depth_joint"[\s\S]*?</joint>)",
        R"(<link name="head_camera_depth_optical_frame"/>)",
        R"(<joint name="head_camera_depth_optical_joint"[\s\S]*?</joint>)"}) {
    const std::string cut =
        std::regex_replace(urdf, std::regex(pattern), "", std::regex_constants::format_first_only);
    if (cut == urdf) return {};
    urdf = cut;
  }
  return urdf;
}

/// fetch.urdf with wrist_roll_joint moved 1 cm off the forearm line (y 0 -> 0.01 m): the wrist is
/// no longer spherical, so the analytic IK does not apply. Empty when the URDF lacks the joint's
/// origin as written (the caller asserts it is not empty).
inline std::string fetchUrdfWithWristMoved() {
  const std::string urdf = fetchUrdfText();
  const std::string moved = std::regex_replace(
      urdf, std::regex(R"((<joint name="wrist_roll_joint"[\s\S]*?<origin xyz=")0\.1385 0 0)"),
      "$010.1385 0.01 0");
  return moved == urdf ? std::string() : moved;
}

}  // namespace baseplan::test
