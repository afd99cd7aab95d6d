#pragma once
// The uniform grid over the arm joints that the reachability database samples (the paper: 0.35
// rad).
//
// Sample placement, per arm joint j with requested step s:
//  - bounded joint [lower, upper]: n = floor((upper - lower) / s) + 1 samples at exactly step s,
//    centred in the range: value(i) = lower + (range - (n - 1) s) / 2 + i s;
//  - continuous joint: n = floor(2 pi / s) + 1 samples spread evenly round the circle without
//  repeating
//    the ends: value(i) = -pi + i * 2 pi / n (the effective step 2 pi / n is <= s).
// For Fetch at s = 0.35 this gives 10, 8, 18, 13, 18, 13, 18 samples: 78,848,640 configurations.
//
// A configuration is stored as its index in mixed radix over the sample counts, the first arm joint
// most significant: index = (((i0 * n1 + i1) * n2 + i2) ...). It fits in 32 bits (checked at
// construction).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "baseplan/robot/robot_model.h"

namespace baseplan::reach {

using ConfigIndex = std::uint32_t;

/// Most configurations a grid may have (the build needs about 20 bytes each: 8 GB).
inline constexpr std::uint64_t kMaxConfigurations = 400000000;

struct JointGrid {
  std::vector<double> first;  ///< value of sample 0 per joint [rad or m]
  std::vector<double> step;   ///< spacing between samples per joint
  std::vector<int> count;     ///< number of samples per joint

  /// The grid for `model`'s arm at the requested step (see the placement rule above). Throws
  /// InputError when the step is not in (0, pi] rad or the grid would exceed kMaxConfigurations.
  static JointGrid forModel(const robot::RobotModel& model, double step);

  int dof() const { return static_cast<int>(count.size()); }
  /// Total number of configurations.(product of the counts).
  std::uint64_t size() const;
  double value(int joint, int sample) const { return first[joint] + step[joint] * sample; }
  /// Joint values of configuration `index` (q must have size dof()).
  void decode(ConfigIndex index, Eigen::VectorXd& q) const;
  Eigen::VectorXd decode(ConfigIndex index) const;
  /// Per-joint sample numbers of configuration `index`.
  std::vector<int> samples(ConfigIndex index) const;
  ConfigIndex encode(const std::vector<int>& samples) const;
};

}  // namespace baseplan::reach
