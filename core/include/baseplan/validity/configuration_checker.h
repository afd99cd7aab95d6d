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
#include <optional>
#include <string>

#include "baseplan/validity/query_record.h"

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
  /// The caller has already found the links rigid with the tip free of collision at q's tip pose
  /// (isTipCollisionFree with the same base pose and context): isArmCollisionFree may skip them.
  bool tip_checked = false;
  /// The caller has already found q free of self collision (isSelfCollisionFree), and the checker
  /// separatesSelfCollision(): skip it.
  bool self_checked = false;
};

/// What a rejected query touched, for messages (ConfigurationChecker::lastCollision): a robot link
/// and a scene primitive (its id, e.g. "tray1/wall_+x", or "octomap"), or two robot links (self
/// collision). Names are empty when the checker does not know them (e.g. a self-collision answer
/// taken from a cache).
struct CollisionContact {
  std::string link;   ///< the robot link in contact
  std::string other;  ///< the scene primitive's id, or the other link when `self`
  bool self = false;  ///< a collision of the robot with itself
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

  /// Whether the robot at arm values q is free of self collision (does not depend on the base pose
  /// or the scene; config_id as in isArmCollisionFree). Part of isArmCollisionFree; callers that
  /// share it between base poses test it alone and, when separatesSelfCollision() is true, set
  /// GraspContext::self_checked. Default: true (no separate test; a necessary condition of
  /// isArmCollisionFree, which then keeps the whole check).
  virtual bool isSelfCollisionFree(const Eigen::VectorXd& q, std::uint32_t config_id,
                                   CheckerScratch& scratch) const {
    return true;
  }

  /// True when isSelfCollisionFree is the self-collision part of isArmCollisionFree, so that
  /// isArmCollisionFree may skip it for a context with self_checked set. Default: false — callers
  /// then never set self_checked, and a checker that does not override both need not look at it.
  virtual bool separatesSelfCollision() const { return false; }

  /// Whether the links rigidly attached to the tip (those below the last arm joint: for Fetch the
  /// wrist roll link, the gripper and its fingers opened per `grasp`) are free of collision with
  /// the scene (minus the grasp's target object) when the tip is at X_BaseTip (base frame). Their
  /// pose does not depend on which configuration reaches X_BaseTip, so one test serves every IK
  /// solution of a grasp: a necessary condition of isArmCollisionFree for any q whose tip is at
  /// X_BaseTip. Default: true (no such pre-test); a checker that keeps the default must check those
  /// links in isArmCollisionFree whatever GraspContext::tip_checked says.
  virtual bool isTipCollisionFree(const Eigen::Isometry3d& X_MapBase,
                                  const Eigen::Isometry3d& X_BaseTip, const GraspContext& grasp,
                                  CheckerScratch& scratch) const {
    return true;
  }

  /// Records into `record` what the scene-dependent answers given with `scratch` depend on
  /// (query_record.h), until called again; nullptr stops. Default: nothing is recorded and
  /// canRecord() is false.
  virtual void setRecord(CheckerScratch& scratch, QueryRecord* record) const {}
  virtual bool canRecord() const { return false; }

  /// What the last query made with `scratch` hit, when it answered "in collision" (any of the
  /// is*CollisionFree methods): for diagnostics, not for decisions. nullopt when the last answer
  /// was "free", no query was made, or the checker cannot tell (the default).
  virtual std::optional<CollisionContact> lastCollision(const CheckerScratch& scratch) const {
    return std::nullopt;
  }

  /// Both checks.
  bool isCollisionFree(const Eigen::Isometry3d& X_MapBase, const Eigen::VectorXd& q,
                       std::uint32_t config_id, const GraspContext& grasp,
                       CheckerScratch& scratch) const {
    return isBaseCollisionFree(X_MapBase, scratch) &&
           isArmCollisionFree(X_MapBase, q, config_id, grasp, scratch);
  }
};

}  // namespace baseplan::validity
