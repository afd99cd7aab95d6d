#pragma once
// Collision checking of the robot against a Scenario with FCL 0.7: the robot's primitive links
// (posed by robot::forwardKinematics and X_MapBase) against the trays, tables, shelves, obstacles,
// the objects other than the grasp's target, and the OctoMap (fcl::OcTree); and self collision
// between link pairs not in the allowed-collision list.
//
// Immutable once built and shared between threads; per-thread FCL objects live in the scratch
// (makeScratch()). The scene's primitives sit in a dynamic AABB tree (broadphase). Self collision
// is cached per database configuration id in a lazily filled table of 2 bits per configuration
// (atomic, shared by all threads); it uses the fingers at the model's held value. For the scene
// check the fingers are opened to the grasp's opening width (see
// CollisionOptions::closed_finger_gap).
//
// FCL types never appear in this header.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>
#include <string>

#include "baseplan/validity/configuration_checker.h"
#include "baseplan/robot/robot_model.h"
#include "baseplan/scene/allowed_collisions.h"
#include "baseplan/scene/scene.h"

namespace baseplan::scene {

struct CollisionOptions {
  /// Number of configuration ids to cache self collision for (ReachabilityDb::jointGrid().size());
  /// 0: no cache. Ids >= this are checked uncached.
  std::uint64_t config_id_count = 0;
  /// The gripper's finger joints by name (grasp::Gripper::finger_joints; makeCollisionScene takes
  /// the scenario's robot.gripper). nullopt: the prismatic joints whose parent is the tip link;
  /// empty: no finger moves. A finger joint moves its child link and the links fixed below it.
  std::optional<std::vector<std::string>> finger_joints;
  /// Gap between the finger pads when the finger joints are at 0 [m] (Fetch: 2 x 0.015425). A
  /// grasp's opening width w sets each of the n finger joints to clamp((w - closed_finger_gap) / n,
  /// lower, upper).
  double closed_finger_gap = 0.03085;
  bool check_self_collision = true;
  /// Collision margin [m] between the robot and the scene (not within the robot): every robot
  /// primitive is grown by `padding` on each side for the scene test (a box's edges by 2 padding, a
  /// cylinder's radius by padding and its length by 2 padding, a sphere's radius by padding), so a
  /// configuration is rejected when the robot comes closer than padding to the scene (a box's
  /// corners up to sqrt(3) padding). 0: the robot's own shapes (the behaviour before the margin).
  /// Self collision always uses the robot's own shapes.
  double padding = 0.0;
  std::string validate() const;
};

class CollisionScene final : public validity::ConfigurationChecker {
 public:
  /// Builds the FCL geometry of `scenario` (reads its OctoMap, if any). Throws InputError when the
  /// OctoMap cannot be read, the options are invalid or a finger joint is not one
  /// (scene/finger_joints.h).
  CollisionScene(std::shared_ptr<const robot::RobotModel> model, const Scenario& scenario,
                 AllowedCollisions allowed, const CollisionOptions& options = {});
  ~CollisionScene() override;

  std::unique_ptr<validity::CheckerScratch> makeScratch() const override;
  bool isBaseCollisionFree(const Eigen::Isometry3d& X_MapBase,
                           validity::CheckerScratch& scratch) const override;
  bool isArmCollisionFree(const Eigen::Isometry3d& X_MapBase, const Eigen::VectorXd& q,
                          std::uint32_t config_id, const validity::GraspContext& grasp,
                          validity::CheckerScratch& scratch) const override;
  bool isTipCollisionFree(const Eigen::Isometry3d& X_MapBase, const Eigen::Isometry3d& X_BaseTip,
                          const validity::GraspContext& grasp,
                          validity::CheckerScratch& scratch) const override;
  const CollisionOptions& options() const;

  /// Self collision only (cached when config_id is below config_id_count).
  bool isSelfCollisionFree(const Eigen::VectorXd& q, std::uint32_t config_id,
                           validity::CheckerScratch& scratch) const override;
  bool separatesSelfCollision() const override { return true; }
  /// Hits are indices into collisionPrimitives(scenario) (collision_primitives.h); a hit of the
  /// OctoMap is recorded as primitiveCount() - 1 when there is one. Free answers record the boxes
  /// of the robot shapes grown by the margin.
  void setRecord(validity::CheckerScratch& scratch, validity::QueryRecord* record) const override;
  bool canRecord() const override { return true; }
  /// The robot link and the primitive (CollisionPrimitive::id, "octomap" for the OctoMap) of the
  /// last rejected query, or the two links of a self collision (names empty when the answer came
  /// from the self-collision cache: ask again with ik::kNoConfigId to name them).
  std::optional<validity::CollisionContact> lastCollision(
      const validity::CheckerScratch& scratch) const override;
  /// Number of scene primitives (boxes, cylinders, the octree counts as one, last).
  int primitiveCount() const;
  /// Self-collision cache statistics: lookups that hit the cache, and entries filled.
  std::uint64_t selfCacheHits() const;
  std::uint64_t selfCacheFills() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The scenario's robot: its URDF with the torso held at robot.torso_height (the database must be
/// built for the same value; the model hash differs otherwise). Throws InputError.
std::shared_ptr<const robot::RobotModel> loadScenarioRobot(const Scenario& scenario);

/// A CollisionScene for the scenario with its allowed-collision list (none when the scenario names
/// none), a self-collision cache for `config_id_count` configuration ids and the collision margin
/// `padding` [m] (< 0: the scenario's robot.padding).
std::shared_ptr<const CollisionScene> makeCollisionScene(
    std::shared_ptr<const robot::RobotModel> model, const Scenario& scenario,
    std::uint64_t config_id_count = 0, double padding = -1.0);

}  // namespace baseplan::scene
