#pragma once
// The floor a scenario's base drives on, for routing between stops: the scenario's obstacles
// projected to the floor (tables, shelves, box and cylinder obstacles, tray footprints and the
// OctoMap's occupied voxels between octomap_min_z and robot_height), inflated by the base radius,
// and the start and goal of the route. The base's sizes are the scenario robot's footprint
// (scene::RobotSettings::footprint, YAML robot.footprint; Fetch's unless stated) unless the options
// give them.
//
// Frames: Map (x forward, y left, z up; the floor at z = 0). Units m, rad.

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "baseplan/grid/base_grid.h"
#include "baseplan/plan/floor_map.h"
#include "baseplan/scene/scene.h"

namespace baseplan::pipeline {

struct ScenarioFloorOptions {
  /// NaN in the four base sizes below: the scenario robot's footprint value.
  static constexpr double kFromRobot = std::numeric_limits<double>::quiet_NaN();

  /// Step and snap radius; its inflation_radius is replaced by base_radius.
  plan::FloorMapOptions map;
  /// Floor obstacles are inflated by it (default: robot.footprint.radius; Fetch 0.30 m) [m].
  double base_radius = kFromRobot;
  double octomap_min_z = 0.02;  ///< OctoMap voxels whose centre is above this height... [m]
  /// ...and below this one block the floor, so do boxes and cylinders spanning a height below it
  /// (default: robot.footprint.height; Fetch, torso down: 1.10 m) [m].
  double robot_height = kFromRobot;
  double margin = 1.0;          ///< the map covers the base grid, start, goal, obstacles + this
  bool include_trays = true;    ///< tray footprints are obstacles (they stand on furniture anyway)
  /// Kick space: a table on legs whose underside is higher than base_height lets the base under its
  /// top. Its top then blocks only the upper body: the top's rectangle is inflated by
  /// upper_body_radius instead of the base radius (FloorRect::inflation); its legs block as usual.
  /// The region computation has checked every stop's whole robot against the table in 3D; this
  /// only lets routes reach the stops it found under a top. Trays whose bottom is above
  /// base_height are inflated the same way.
  double base_height = kFromRobot;        ///< default: robot.footprint.base_top (Fetch 0.38) [m]
  double upper_body_radius = kFromRobot;  ///< default: robot.footprint.upper_body_radius [m]

  /// "" when valid (NaN allowed in the four base sizes), else what is wrong.
  std::string validate() const;
};

/// `options` with every base size left at kFromRobot taken from scenario.robot.footprint, and
/// map.inflation_radius = base_radius. Throws InputError when the result is invalid.
ScenarioFloorOptions resolveFloorOptions(const scene::Scenario& scenario,
                                         const ScenarioFloorOptions& options);

/// The scenario's obstacles projected to the floor: tables and shelves (their full top/footprint
/// rectangle; a table with kick space: its legs and its top shrunk as above), boxes (the footprint
/// of their rotated box, when the box spans any height in [octomap_min_z, robot_height]), cylinders
/// (a circle when the axis is vertical, else the footprint of their bounding box) and, optionally,
/// trays.
plan::FloorFootprint scenarioFootprint(const scene::Scenario& scenario,
                                       const ScenarioFloorOptions& options = {});

/// The scenario elements (as `tables[0] "bench"`) whose floor footprint, inflated as the floor map
/// inflates it, covers the point p_Map; empty when none does (the point is free of them; an
/// OctoMap may still block it).
std::vector<std::string> floorObstaclesAt(const scene::Scenario& scenario,
                                          const Eigen::Vector2d& p_Map,
                                          const ScenarioFloorOptions& options = {});

/// Occupied leaves of an OctoMap .bt file whose centre z is in [min_z, max_z], projected to xy
/// (one point per occupied xy column at the tree's resolution; pruned leaves cover several). Throws
/// InputError when the file cannot be read.
std::vector<Eigen::Vector2d> octomapFloorPoints(const std::string& path, double min_z,
                                                double max_z);

/// The floor map covering the grid, start/goal and the footprint, grown by options.margin.
std::shared_ptr<plan::FloorMap> scenarioFloorMap(const scene::Scenario& scenario,
                                                 const grid::BaseGrid& grid,
                                                 const ScenarioFloorOptions& options = {});

/// Start and goal of the scenario in the Map frame. When the scenario gives none: start = the
/// grid's (x_min, y_min) corner, goal = its (x_min, y_max) corner (the aisle side of a row of
/// trays faced along +x).
Eigen::Vector2d scenarioStart(const scene::Scenario& scenario, const grid::BaseGrid& grid);
Eigen::Vector2d scenarioGoal(const scene::Scenario& scenario, const grid::BaseGrid& grid);

}  // namespace baseplan::pipeline
