#pragma once
// The validity check the region builder asks for (OMPL style: the builder never sees the collision
// library). Implemented by scene::CollisionScene (FCL); tests may inject their own.
//
// Frames: X_MapBase is the pose of the robot's root link (base_link) in the Map frame; q are the
// arm joint values in RobotModel::armJoints() order [rad]. Implementations are immutable and
// thread-safe; per-thread state lives in a CheckerScratch made by makeScratch() (one per thread).

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>

namespace baseplan::validity {

/// Per-thread scratch of a checker (opaque to callers).
class CheckerScratch {
 public:
  virtual ~CheckerScratch() = default;
};

/// What the arm is doing: the object being grasped is excluded from the scene for this check, and
/// the fingers are opened to the grasp's width.
struct GraspContext {
  int target_object = -1;  ///< global object index (scene::Scenario::globalObjectIndex), -1: none
  double opening_width = -1;  ///< finger gap [m]; < 0: the fingers at the robot model's held value
};

class ConfigurationChecker {
 public:
  virtual ~ConfigurationChecker() = default;

  virtual std::unique_ptr<CheckerScratch> makeScratch() const = 0;

  /// Whether the links that do not move with the arm (base, torso, head) are free of collision with
  /// the scene at X_MapBase. Does not depend on q: callers check it once per base pose.
  virtual bool isBaseCollisionFree(const Eigen::Isometry3d& X_MapBase,
                                   CheckerScratch& scratch) const = 0;

  /// Whether the links that move with the arm are free of collision with the scene (minus the
  /// grasp's target object) and the robot is free of self collision, for arm values q at X_MapBase.
  /// config_id identifies q (the database ConfigIndex) so that self collision, which does not
  /// depend on the base pose, can be cached; ik::kNoConfigId when q is not a database
  /// configuration.
  virtual bool isArmCollisionFree(const Eigen::Isometry3d& X_MapBase, const Eigen::VectorXd& q,
                                  std::uint32_t config_id, const GraspContext& grasp,
                                  CheckerScratch& scratch) const = 0;

  /// Both checks.
  bool isCollisionFree(const Eigen::Isometry3d& X_MapBase, const Eigen::VectorXd& q,
                       std::uint32_t config_id, const GraspContext& grasp,
                       CheckerScratch& scratch) const {
    return isBaseCollisionFree(X_MapBase, scratch) &&
           isArmCollisionFree(X_MapBase, q, config_id, grasp, scratch);
  }
};

}  // namespace baseplan::validity
