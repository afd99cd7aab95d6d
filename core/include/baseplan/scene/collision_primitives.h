#pragma once
// The scenario's collision geometry as one list of primitives, in the order the collision scene
// indexes them (CollisionScene's primitive indices, validity::QueryRecord::hits): every tray's
// parts (floor, four walls) and then its solid objects, tray by tray; every table's parts; every
// shelf's parts; the free boxes; the cylinders. The OctoMap is not a primitive.
//
// Frames: Map. Units: m.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "baseplan/scene/scene.h"

namespace baseplan::scene {

struct CollisionPrimitive {
  enum class Kind { kBox, kCylinder };
  Kind kind = Kind::kBox;
  std::string id;  ///< e.g. "tray3/wall_+x", "tray3/o5", "bench/top", the box's or cylinder's id
  /// Box: centre and axes; cylinder: centre, axis along z.
  Eigen::Isometry3d X_MapPrimitive = Eigen::Isometry3d::Identity();
  /// Box: edge lengths; cylinder: (radius, radius, length) [m].
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  /// For a solid tray object: its tray and object indices (Scenario::trays, Tray::objects), so that
  /// a grasp's target can be left out; -1 for every other primitive.
  int tray = -1, object = -1;
  /// Part of a tray (its floor, a wall, a solid object): it moves with the tray. While recording,
  /// the collision scene names a fixed primitive (furniture, obstacle) as a query's hit when the
  /// colliding shape touches one too, so that moving a tray does not void the answer
  /// (validity/query_record.h).
  bool moves_with_tray = false;

  /// The Map-axis-aligned bounding box.
  void bounds(Eigen::Vector3d& lo, Eigen::Vector3d& hi) const;
};

std::vector<CollisionPrimitive> collisionPrimitives(const Scenario& scenario);

}  // namespace baseplan::scene
