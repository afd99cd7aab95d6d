#include "baseplan/reach/joint_grid.h"

#include <cassert>
#include <cmath>
#include <cstdio>
#include <limits>

#include "baseplan/common/error.h"

namespace baseplan::reach {
namespace {

// The samples of arm joint j at `step` (as a double: a tiny step gives huge counts); a continuous
// joint spans 2 pi.
double jointSamples(const robot::RobotModel& model, int j, double step) {
  const double range =
      model.armJointIsContinuous(j) ? 2.0 * M_PI : model.armUpper()[j] - model.armLower()[j];
  return std::floor(range / step + 1e-9) + 1;
}

// The number of configurations forModel samples at `step` (as a double: no overflow).
double configurationsAt(const robot::RobotModel& model, double step) {
  double n = 1;
  for (int j = 0; j < model.armDof(); ++j) n *= jointSamples(model, j, step);
  return n;
}

// The smallest step (to 0.01 rad, rounded up) whose grid fits in kMaxConfigurations.
double smallestFittingStep(const robot::RobotModel& model) {
  double lo = 0, hi = M_PI;  // configurationsAt(hi) fits: every joint sampled at most 3 times
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (configurationsAt(model, mid) <= static_cast<double>(kMaxConfigurations) ? hi : lo) = mid;
  }
  return std::ceil(hi * 100) / 100;
}

}  // namespace

JointGrid JointGrid::forModel(const robot::RobotModel& model, double step) {
  if (!(step > 0) || !(step <= M_PI))
    throw InputError::field("reachability database", "joint_step",
                            "a step in (0, pi] rad (a larger one samples a joint once)",
                            std::to_string(step));
  JointGrid grid;
  const Eigen::VectorXd lower = model.armLower(), upper = model.armUpper();
  for (int j = 0; j < model.armDof(); ++j) {
    if (model.armJointIsContinuous(j)) {
      const int n = static_cast<int>(jointSamples(model, j, step));
      grid.first.push_back(-M_PI);
      grid.step.push_back(2.0 * M_PI / n);
      grid.count.push_back(n);
    } else {
      const double range = upper[j] - lower[j];
      const double samples = jointSamples(model, j, step);
      if (!(samples >= 1 && samples <= static_cast<double>(kMaxConfigurations)))
        throw InputError::field("reachability database", "joint_step",
                                "a step giving at most " + std::to_string(kMaxConfigurations) +
                                    " samples of joint " + std::to_string(j),
                                std::to_string(step) + " rad over a range of " +
                                    std::to_string(range));
      const int n = static_cast<int>(samples);
      grid.first.push_back(lower[j] + 0.5 * (range - (n - 1) * step));
      grid.step.push_back(step);
      grid.count.push_back(n);
    }
  }
  // The product of the counts, without overflow (a tiny step gives huge counts).
  double configurations = 1;
  for (int c : grid.count) configurations *= c;
  if (configurations > static_cast<double>(kMaxConfigurations)) {
    char got[160];
    std::snprintf(got, sizeof got, "%g rad gives %.0f for this arm's %d joints (%.2f rad or more fits)",
                  step, configurations, model.armDof(), smallestFittingStep(model));
    throw InputError::field("reachability database", "joint_step",
                            "a step giving at most " + std::to_string(kMaxConfigurations) +
                                " configurations (building needs about 20 bytes per configuration)",
                            got);
  }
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
