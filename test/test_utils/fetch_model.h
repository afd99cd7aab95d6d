#pragma once
// The project's Fetch model for tests, with the torso held at a given height (header only: tests
// that include it link baseplan::robot).

#include <memory>

#include "baseplan/robot/robot_model.h"
#include "test_utils/test_paths.h"

namespace baseplan::test {

/// data/robots/fetch/fetch.urdf with torso_lift_joint held at `torso` [m].
inline std::shared_ptr<const robot::RobotModel> fetchWithTorso(double torso = 0.0) {
  robot::RobotModelOptions options;
  options.fixed_joint_values["torso_lift_joint"] = torso;
  return robot::RobotModel::fromUrdfFile(sourcePath("data/robots/fetch/fetch.urdf"), options);
}

}  // namespace baseplan::test
