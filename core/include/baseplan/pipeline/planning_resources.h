#pragma once
// The robot model and reachability database that planning needs, loaded (or built) once and shared
// by every stage: a database file is loaded and checked against the robot; a missing cache file is
// built and saved there (atomically) when asked to; without a path a database is built in memory.
//
// Concurrent runs on one cache: the builder holds an exclusive flock on the cache folder while it
// checks for the file, builds and saves it; the others wait for the lock and then load the file, so
// a database is built once. Stale temporary files of killed builders are removed first.
//
// Units: m, rad. The database is in the arm's root frame (base_link).

#include <functional>
#include <memory>
#include <string>

#include "baseplan/reach/reachability_db.h"
#include "baseplan/robot/robot_model.h"
#include "baseplan/scene/scene.h"

namespace baseplan::pipeline {

struct DatabaseOptions {
  /// False: no database is loaded or built (PlanningResources::db stays null) — for a region IK that
  /// asks none (regionIkNeedsDatabase false: the analytic IK), which saves the 0.3–0.5 s load of
  /// the paper-resolution file. The stated parameters below are then not checked.
  bool needed = true;
  /// Reachability database file. Empty: a database is built in memory with the parameters below.
  std::string path;
  /// `path` is the tool's default (the cache file), not one the user named (databaseNamed).
  bool path_is_default = false;
  /// When `path` does not exist: build it with the parameters below and save it there for the next
  /// runs (a cache); false: a missing file is an InputError.
  bool build_if_missing = false;
  double joint_step = 0.6;      ///< built database: joint step [rad]
  double xyz_resolution = 0.2;  ///< built database: voxel size [m]
  double rpy_resolution = 0.5;  ///< built database: voxel angle [rad]
  int threads = 0;              ///< build threads (0: all cores)
  /// Build progress (fraction done, stage name); may be empty.
  std::function<void(double fraction, const char* stage)> progress;
  /// Told what happens before it starts ("loading …", "building …"); may be empty.
  std::function<void(const std::string&)> notice;
  /// Parameters that must match an existing file, each compared when its flag is set (a session or
  /// the command line stated it): the joint grid of `joint_step` for the robot, and the voxel
  /// sizes. `stated_by` names who stated them in the message ("session.yaml database").
  bool check_joint_step = false, check_xyz_resolution = false, check_rpy_resolution = false;
  std::string stated_by;

  /// Empty when valid (positive finite parameters, threads >= 0).
  std::string validate() const;
};

/// Whether the user named a database: a path that is not the tool's default, or a stated
/// parameter. A named database is loaded and checked whatever the region IK (a bad file is never
/// ignored silently); otherwise the tools load one only when the IK asks for it.
bool databaseNamed(const DatabaseOptions& options);

struct PlanningResources {
  std::shared_ptr<const robot::RobotModel> model;
  std::shared_ptr<const reach::ReachabilityDb> db;  ///< null when DatabaseOptions::needed was false
  bool db_built = false;         ///< the database was built now (in memory or into the cache)
  reach::DbBuildSummary build;   ///< of that build
  double db_seconds = 0.0;       ///< load or build (+ save) [s]
};

/// The database for `model` per `options`. Throws InputError (bad options, a file that is corrupt,
/// truncated, built for another robot or with other stated parameters — never silently rebuilt —,
/// a cache folder that cannot be created or locked).
PlanningResources loadPlanningResources(std::shared_ptr<const robot::RobotModel> model,
                                        const DatabaseOptions& options);

/// The scenario's robot (scene::loadScenarioRobot: its URDF and held joints) and its database.
PlanningResources loadPlanningResources(const scene::Scenario& scenario,
                                        const DatabaseOptions& options);

}  // namespace baseplan::pipeline
