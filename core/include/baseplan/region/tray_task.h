#pragma once
// What the region computation is asked, per tray, as plain data: where the tray is, which way the
// base faces while working at it, and per object its pose, its grasps and the number the collision
// checker knows it by. The region module never sees a scenario file or the scene's geometry; the
// pipeline (pipeline/scenario_regions.h) fills these from a scene::Scenario, tests fill them by
// hand.
//
// Frames: Map (x forward, y left, z up; the floor at z = 0), Tray (the tray's own frame, see
// scene/scene.h), Object (the object's centre), Grasp (the gripper's tool frame). Units m, rad.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "baseplan/grasp/grasp_set.h"

namespace baseplan::region {

/// One object of a tray that the robot may have to pick.
struct ObjectTask {
  std::string id;
  Eigen::Isometry3d X_TrayObject = Eigen::Isometry3d::Identity();
  /// The object's number in the collision checker's scene (validity::GraspContext::target_object):
  /// the object is left out of the scene while it is being grasped. -1: not in the scene.
  int global_index = -1;
  grasp::GraspSet grasps;  ///< candidate grasps, X_ObjectGrasp
};

/// One tray and its objects.
struct TrayTask {
  std::string id;
  Eigen::Isometry3d X_MapTray = Eigen::Isometry3d::Identity();
  /// Outer length (Tray x) and width (Tray y) [m]; half the diagonal widens the sampling area.
  Eigen::Vector2d footprint{0.4, 0.3};
  double base_yaw = 0.0;  ///< Map yaw of the base while working at this tray [rad]
  std::vector<ObjectTask> objects;
  std::vector<int> target_objects;  ///< indices into objects whose regions the tray's region ANDs

  /// Empty when consistent (finite pose and yaw, positive footprint, targets in range and unique).
  std::string validate() const;
};

}  // namespace baseplan::region
