#pragma once
// Base regions kept on disk per tray, so that a re-plan recomputes only the trays whose regions
// can have changed.
//
// An entry is found by the tray's key (128 bits, two FNV-1a streams) over everything but the
// surrounding geometry:
//   - the robot: RobotModel::hash() (URDF text, root/tip, held joints such as the torso), the
//     allowed-collision list's text, the collision margin (RobotSettings::padding), the finger
//     gap, self collision on/off, and the base height (RobotSettings::base_height);
//   - the IK: the RegionIk method and its options; for every method but `analytic`, which never
//     asks the database, the database too (its robot hash, joint grid size, pose and voxel counts,
//     voxel resolution);
//   - the region options that change masks: grid step, sampling radius, growing;
//   - the tray: id, pose, footprint, base yaw, targets, and per object its id, pose, grasps
//     (X_ObjectGrasp, opening width) and whether it is solid;
//   - the OctoMap file's bytes when there is one.
// The surrounding geometry is checked exactly instead (validity/query_record.h): when a tray is
// computed, the collision scene records what its answers depended on — the primitives that
// queries hit, and the volume examined by the queries that found no collision (a 2.5D column map
// of the tested robot shapes' boxes, 5 cm bins). The entry stores, as primitive descriptors (kind,
// pose, size, and whether it is one of the tray's own objects), the primitives hit and every
// primitive that met that volume. An entry is used only while its hit primitives all still exist
// unchanged and the primitives meeting its volume are exactly the stored ones: then every
// collision answer the computation got would be the same, and so would the masks. Moving one
// tray therefore recomputes that tray and those whose examined volume met the tray's old or new
// geometry (or whose queries hit it), and no other. A query whose shape touches both a tray part
// and fixed geometry (a bench top, an obstacle, the OctoMap) records the fixed primitive
// (scene/collision_primitives.h), and the examined volume keeps the base and the arm apart in z
// (validity/query_record.h): on paper_row9, paper_exp1 and factory40, moving one tray by a few
// centimetres recomputes that tray alone.
// Masks are stored on the grid lattice (cell centres at multiples of the step), so a tray's entry
// stays valid when other trays change the grid's extent.
//
// Entries: <dir>/regions/<32 hex digits>.bpreg, written atomically (common/atomic_file.h); every
// run first removes the staging files of runs that were killed while writing one. Regions
// kept with witnesses (RegionOptions::keep_witnesses) are not cached (computed every time), nor
// are regions of a checker that cannot record (ConfigurationChecker::canRecord).
//
// Frames: Map. Units m, rad.

#include <string>
#include <vector>

#include "baseplan/pipeline/scenario_regions.h"
#include "baseplan/region/region_builder.h"

namespace baseplan::pipeline {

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
  /// Per tray computed now, why: "<tray>: no entry", or "<tray>: the scene changed within what its
  /// regions depended on (<primitive ids>)", or "<tray>: unreadable entry".
  std::vector<std::string> recomputed;
  std::string dir;  ///< the cache folder used (empty when disabled)
  /// Why trays computed now could not be stored (the folder cannot be made, an entry's path is a
  /// folder, the disk is full...): one line per failure. The regions returned are unaffected; the
  /// tools print these as warnings, and the next run computes those trays again.
  std::vector<std::string> store_failures;
  double seconds = 0.0;
};

/// What the tools log: "N trays from the region cache (<dir>), M computed" ("(not used)" when the
/// cache is off), then one line per tray computed now with its reason ("  computed tray5: no
/// entry", "  computed tray4: the scene changed within what its regions depended on (...)").
std::vector<std::string> regionCacheLog(const RegionCacheReport& report);

/// Tray `tray`'s key (32 hex digits) for these options (reach_radius resolved as compute() does);
/// the geometry around the tray is not part of it (see above).
std::string trayRegionKey(const ScenarioRegionContext& context, region::RegionOptions options,
                          int tray);

/// context.compute(options), with every requested tray whose entry exists read from the cache and
/// the others computed (in one computeRegions call) and stored. The result equals a cold
/// context.compute(options) in masks, statuses and messages; counts and seconds cover the trays
/// computed now. Throws InputError as compute(); an unreadable entry (or one that is not a regular
/// file) is recomputed and replaced; a cache that cannot be written is reported in
/// report->store_failures, not thrown.
region::RegionSet computeRegionsCached(const ScenarioRegionContext& context,
                                       region::RegionOptions options,
                                       const RegionCacheOptions& cache = {},
                                       RegionCacheReport* report = nullptr);

}  // namespace baseplan::pipeline
