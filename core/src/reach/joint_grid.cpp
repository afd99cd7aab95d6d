#include "baseplan/reach/joint_grid.h"

#include <cassert>
#include <cmath>
#include <limits>

#include "baseplan/common/error.h"

namespace baseplan::reach {

JointGrid JointGrid::forModel(const robot::RobotModel& model, double step) {
  if (!(step > 0) || !std::isfinite(step))
    throw InputError::field("reachability database", "joint_step", "a positive number of radians",
                            std::to_string(step));
  JointGrid grid;
  const Eigen::VectorXd lower = model.armLower(), upper = model.armUpper();
  for (int j = 0; j < model.armDof(); ++j) {
    if (model.armJointIsContinuous(j)) {
      const int n = static_cast<int>(std::floor(2.0 * M_PI / step + 1e-9)) + 1;
      grid.first.push_back(-M_PI);
      grid.step.push_back(2.0 * M_PI / n);
      grid.count.push_back(n);
    } else {
      const double range = upper[j] - lower[j];
      const int n = static_cast<int>(std::floor(range / step + 1e-9)) + 1;
      grid.first.push_back(lower[j] + 0.5 * (range - (n - 1) * step));
      grid.step.push_back(step);
      grid.count.push_back(n);
    }
  }
  if (grid.size() > std::numeric_limits<ConfigIndex>::max())
    throw InputError::field("reachability database", "joint_step",
                            "a step giving at most 2^32 configurations",
                            std::to_string(step) + " rad gives " + std::to_string(grid.size()));
  return grid;
}

std::uint64_t JointGrid::size() const {
  std::uint64_t n = 1;
  for (int c : count) n *= static_cast<std::uint64_t>(c);
  return n;
}

void JointGrid::decode(ConfigIndex index, Eigen::VectorXd& q) const {
  assert(q.size() == dof());
  for (int j = dof() - 1; j >= 0; --j) {
    q[j] = value(j, static_cast<int>(index % count[j]));
    index /= count[j];
  }
}

Eigen::VectorXd JointGrid::decode(ConfigIndex index) const {
  Eigen::VectorXd q(dof());
  decode(index, q);
  return q;
}

std::vector<int> JointGrid::samples(ConfigIndex index) const {
  std::vector<int> s(dof());
  for (int j = dof() - 1; j >= 0; --j) {
    s[j] = static_cast<int>(index % count[j]);
    index /= count[j];
  }
  return s;
}

ConfigIndex JointGrid::encode(const std::vector<int>& samples) const {
  assert(static_cast<int>(samples.size()) == dof());
  std::uint64_t index = 0;
  for (int j = 0; j < dof(); ++j) index = index * count[j] + samples[j];
  return static_cast<ConfigIndex>(index);
}

}  // namespace baseplan::reach
