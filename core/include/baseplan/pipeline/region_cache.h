#pragma once
// Base regions kept on disk per tray, keyed by a hash of everything a tray's regions depend on, so
// that a re-plan recomputes only the trays whose key changed.
//
// The key of tray t (128 bits, two FNV-1a streams) covers:
//   - the robot: RobotModel::hash() (URDF text, root/tip, held joints such as the torso), the
//     allowed-collision list's text, the collision margin (RobotSettings::padding) and the base
//     height (RobotSettings::base_height);
//   - the IK: the RegionIk method and its options; for every method but `analytic`, which never
//     asks the database, the database too (its robot hash, joint grid size, pose and voxel counts,
//     voxel resolution);
//   - the region options that change masks: grid step, sampling radius, growing;
//   - the tray: id, pose, footprint, base yaw, targets, and per object its id, pose, grasps
//     (X_ObjectGrasp, opening width) and whether it is solid;
//   - the scene geometry near it: every collision primitive of the scenario (tray parts, solid
//     objects, tables, shelves, boxes, cylinders) whose horizontal bounding box comes within
//     2 * reach radius + kRobotMargin of one of the tray's grasps (a base cell lies within the reach
//     radius of a grasp, and the robot within the reach radius + kRobotMargin of its cell), and the
//     OctoMap file's bytes when there is one.
// Masks are stored on the grid lattice (cell centres at multiples of the step), so a tray's entry
// stays valid when other trays change the grid's extent.
//
// Entries: <dir>/regions/<32 hex digits>.bpreg, written atomically (common/atomic_file.h). Regions
// kept with witnesses (RegionOptions::keep_witnesses) are not cached (computed every time).
//
// Frames: Map. Units m, rad.

#include <string>

#include "baseplan/pipeline/scenario_regions.h"
#include "baseplan/region/region_builder.h"

namespace baseplan::pipeline {

/// The robot's horizontal extent beyond the tip's reach bound, for the geometry part of the key
/// (the gripper and fingers beyond gripper_link's origin, the base cylinder's radius) [m].
inline constexpr double kRobotMargin = 0.35;

/// $BASEPLAN_CACHE_DIR, else $XDG_CACHE_HOME/baseplan, else ~/.cache/baseplan (beside the default
/// database, io::defaultDatabasePath).
std::string defaultCacheDir();

struct RegionCacheOptions {
  bool enabled = true;
  std::string dir;  ///< empty: defaultCacheDir()
};

struct RegionCacheReport {
  int trays_from_cache = 0;
  int trays_computed = 0;
  std::string dir;  ///< the cache folder used (empty when disabled)
  double seconds = 0.0;
};

/// Tray `tray`'s key (32 hex digits) for these options (reach_radius resolved as compute() does).
std::string trayRegionKey(const ScenarioRegionContext& context, region::RegionOptions options,
                          int tray);

/// context.compute(options), with every requested tray whose entry exists read from the cache and
/// the others computed (in one computeRegions call) and stored. The result equals a cold
/// context.compute(options) in masks, statuses and messages; counts and seconds cover the trays
/// computed now. Throws InputError as compute(); an unreadable entry is recomputed and replaced.
region::RegionSet computeRegionsCached(const ScenarioRegionContext& context,
                                       region::RegionOptions options,
                                       const RegionCacheOptions& cache = {},
                                       RegionCacheReport* report = nullptr);

}  // namespace baseplan::pipeline
