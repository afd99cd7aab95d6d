#pragma once
// Shared helpers of the ik tests: the Fetch model and random configurations within the joint
// limits.

#include <Eigen/Core>
#include <memory>
#include <random>

#include "baseplan/robot/robot_model.h"
#include "test_utils/test_paths.h"

namespace baseplan::ik::test {

inline std::shared_ptr<const robot::RobotModel> fetchModel() {
  static const auto model =
      robot::RobotModel::fromUrdfFile(::baseplan::test::sourcePath("data/robots/fetch/fetch.urdf"));
  return model;
}

/// Uniform within [lower, upper] per arm joint (continuous joints: [-pi, pi]).
inline Eigen::VectorXd randomConfiguration(const robot::RobotModel& model, std::mt19937_64& rng) {
  const Eigen::VectorXd lo = model.armLower(), hi = model.armUpper();
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::VectorXd q(model.armDof());
  for (int i = 0; i < model.armDof(); ++i) q[i] = lo[i] + (hi[i] - lo[i]) * unit(rng);
  return q;
}

}  // namespace baseplan::ik::test
