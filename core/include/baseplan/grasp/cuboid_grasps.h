#pragma once
// Model-based grasps for box-shaped objects and Fetch's parallel gripper, so that regularly placed
// boxes need no perception (the paper, section V-A: model-based grasp planning).
//
// Object frame: the box centre, axes along the box edges; size = full edge lengths (x, y, z) [m].
// Gripper frame: Fetch's gripper_link (see grasp_set.h): x = approach, y = closing axis, origin
// between the fingertips.
//
// Top-down grasps: approach along -z of the object (gripper x = -z_Object); the fingers close
// across a horizontal pair of faces (x or y) whose width w fits the gripper: w >= min_opening and
// w + 2 * clearance <= max_opening (a scenario takes both from its robot's gripper, see
// grasp/gripper.h and scene::modelBasedGrasps). The
// fingertips sit `depth` below the top face (clamped to half the box height). For each fitting
// closing axis, `yaw_count` gripper yaws are generated: 0 and pi about the approach axis (the two
// hand orientations giving the same finger placement) when yaw_count = 2, one when 1. Side grasps
// (optional): approach horizontally along +-x or +-y of the object at its centre height, closing
// across the other horizontal side if it fits. Order: narrower closing width first (more clearance
// for the fingers), top-down before side.

#include <Eigen/Core>
#include <string>

#include "baseplan/grasp/grasp_set.h"

namespace baseplan::grasp {

struct CuboidGraspOptions {
  double max_opening = 0.1;  ///< the gripper's largest finger gap [m] (Fetch's by default)
  /// The narrowest width [m] the fingers can hold: narrower sides are not grasped (default 0).
  double min_opening = 0.0;
  double clearance = 0.01;   ///< extra gap on each side of the object before closing [m]
  double depth = 0.02;       ///< fingertips below the top face (top-down) [m]
  bool top_down = true;
  int yaw_count = 1;   ///< 1 or 2 gripper yaws per closing axis (see above)
  bool side = false;   ///< also generate side grasps
  int max_grasps = 0;  ///< keep at most this many (0: all), after ordering

  /// Empty when valid.
  std::string validate() const;
};

/// Grasps for a box of `size` (full edge lengths, object frame at its centre). Empty when no side
/// fits the opening. Throws InputError when the options or the size are invalid.
GraspSet cuboidGrasps(const std::string& object_id, const Eigen::Vector3d& size,
                      const CuboidGraspOptions& options = {});

}  // namespace baseplan::grasp
