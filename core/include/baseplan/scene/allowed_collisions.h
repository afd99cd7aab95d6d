#pragma once
// Link pairs of the robot exempt from the self-collision check, generated once
// MoveIt-setup-assistant style and committed as robot data
// (data/robots/fetch/allowed_collisions.yaml):
//  - "adjacent": links joined by one joint (parent and child in the tree, after skipping links
//  without
//    collision geometry);
//  - "default": links in collision at the default configuration (arm at 0 clamped into its limits,
//    other joints at their held values);
//  - "always": links in collision in every one of `samples` random arm configurations.
//
// File (YAML): {robot: <name>, pairs: [[link_a, link_b, reason], ...]}, names sorted within a pair.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "baseplan/robot/robot_model.h"

namespace baseplan::scene {

/// The most pairs an allowed-collision file (YAML or SRDF) may list: a robot of 100 links has
/// 4,950 pairs; a longer list is refused as bad input.
inline constexpr std::size_t kMaxAllowedCollisionPairs = 100000;

struct AllowedCollisionPair {
  std::string a, b;    ///< link names, a < b
  std::string reason;  ///< "adjacent", "default" or "always"
};

struct AllowedCollisions {
  std::vector<AllowedCollisionPair> pairs;  ///< sorted by (a, b)

  bool allowed(const std::string& a, const std::string& b) const;
  /// Throws InputError when unreadable (not a regular file), malformed (strict YAML: a duplicate
  /// key, a second document…), or a link is not in `model`, naming the file and the pair.
  static AllowedCollisions load(const std::string& path, const robot::RobotModel& model);
  /// Same from YAML text; `source` names it in errors.
  static AllowedCollisions parse(const std::string& yaml, const robot::RobotModel& model,
                                 const std::string& source);
  /// Writes the YAML file atomically (with a header comment naming the generator). Throws
  /// InputError on I/O failure.
  void save(const std::string& path, const std::string& robot_name) const;
  /// Whether `path` is a file save() wrote (its first line is the generator's header).
  static bool isGeneratedFile(const std::string& path);
};

struct AllowedCollisionOptions {
  int samples = 2000;      ///< random arm configurations for "always"
  std::uint64_t seed = 1;  ///< seed of the random configurations
  std::string validate() const;
};

/// Generates the list for `model` (uses FCL on the model's collision primitives).
AllowedCollisions generateAllowedCollisions(const robot::RobotModel& model,
                                            const AllowedCollisionOptions& options = {});

/// Link pairs (names, a < b) in collision for arm values q, ignoring allowed pairs when `allowed`
/// is given. Used to test the list and by the generator.
std::vector<std::pair<std::string, std::string>> selfCollidingPairs(
    const robot::RobotModel& model, const Eigen::VectorXd& q,
    const AllowedCollisions* allowed = nullptr);

/// The default configuration: 0 clamped into each arm joint's limits.
Eigen::VectorXd defaultConfiguration(const robot::RobotModel& model);

}  // namespace baseplan::scene
