#pragma once
// Internal: FCL geometry of a RobotModel's collision primitives (shared by the allowed-collision
// generator and CollisionScene). Not installed, not public.

#include <fcl/geometry/collision_geometry.h>
#include <fcl/narrowphase/collision_object.h>

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "baseplan/robot/robot_model.h"

namespace baseplan::scene::detail {

struct RobotShape {
  int link = -1;
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  Eigen::Isometry3d X_LinkShape = Eigen::Isometry3d::Identity();
};

struct RobotGeometry {
  std::vector<RobotShape> shapes;
  std::vector<std::vector<int>> link_shapes;  ///< per link, indices into shapes

  explicit RobotGeometry(const robot::RobotModel& model);
};

/// FCL geometry of a shape, centred on the shape frame. A mesh becomes a BVH (fcl::BVHModel of
/// OBBRSS) of its own triangles, not a convex hull: links are often not convex (a gripper's palm
/// between its fingers, a U-shaped bracket), and a hull would fill exactly the space a grasp
/// reaches into, refusing grasps the real robot makes. FCL tests BVHs against its primitives, other
/// BVHs and OctoMaps, and measures distances to them (used for the padding, collision_scene.cpp).
/// The BVH is a surface: a mesh wholly inside another shape, touching no triangle, is not in
/// contact; robot links are closed surfaces around space the scene cannot be inside of while
/// another link shape is not also hit, so this does not arise in practice for the scene test.
std::shared_ptr<fcl::CollisionGeometryd> makeGeometry(const robot::CollisionShape& shape);

/// Whether two links collide given their poses (any pair of their shapes), in the same frame.
bool linksCollide(const RobotGeometry& geometry, int a, const Eigen::Isometry3d& X_WA, int b,
                  const Eigen::Isometry3d& X_WB);

/// Links connected by one joint, skipping links without collision geometry (a link's nearest
/// ancestor with geometry counts as its parent).
std::vector<std::pair<int, int>> adjacentLinkPairs(const robot::RobotModel& model,
                                                   const RobotGeometry& geometry);

}  // namespace baseplan::scene::detail
