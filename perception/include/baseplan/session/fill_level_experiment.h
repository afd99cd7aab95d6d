#pragma once
// The random-placement rows of the paper's Table II (Rand/ALL, Rand/updateR) on a scenario whose
// target trays are filled with random piles instead of their listed objects.
//
// Per fill level f (fractions of `parts` parts per tray, the first 1): a synthetic session is
// recorded with every target tray a random bin (perception::recordSession: `captures` overhead
// depth captures, each a new seeded pile of round(f * parts) parts) into <out_dir>/level_<percent>,
// then planSession perceives it (AprilTag tray poses, graspability grasps united over the captures,
// grasp groups) and computes the bins' base regions (grasp groups reachable from no base position
// are left out of a bin's targets). The bins' regions of every level, resampled onto the full
// level's grid, feed plan::runRandomScheme: Rand/ALL plans once on the full level's regions;
// Rand/updateR plans round r of R (R = the scenario's objects per target tray) on the level nearest
// the remaining fraction.
//
// Frames: Map. Units m, rad, s.

#include <functional>
#include <string>
#include <vector>

#include "baseplan/pipeline/plan_document.h"
#include "baseplan/pipeline/planning_resources.h"
#include "baseplan/pipeline/region_ik.h"
#include "baseplan/plan/update_schemes.h"
#include "baseplan/scene/scene.h"

namespace baseplan::session {

struct FillLevelOptions {
  std::vector<double> levels{1.0, 0.75, 0.5, 0.25};  ///< fractions in (0, 1], the first 1
  int parts = 20;                                     ///< parts in a full bin (>= 1)
  int captures = 4;                                   ///< depth captures per bin and level (>= 1)
  unsigned seed = 1;                                  ///< piles and sensor noise
  double sigma = -1.0;                                ///< [m]; < 0: the scenario's
  double grid_step = 0.02;                            ///< base grid [m]
  int threads = 0;                                    ///< 0: all cores
  pipeline::RegionIkOptions ik;
  /// out_dir that is not a previous result is written anyway (common/atomic_file.h OutputOptions).
  bool force = false;
  /// Told after each level: (fill level, a line on what was found).
  std::function<void(double level, const std::string& line)> progress;

  std::string validate() const;
};

struct FillLevel {
  double fill = 0.0;
  int parts = 0;                   ///< pile parts recorded per bin
  std::vector<int> grasp_groups;   ///< targets per perceived bin
  double static_plan_robustness = 0.0;  ///< the level's own static plan [m]
  std::string note;                ///< planSession's message (e.g. dropped grasp groups)
  /// What planSession left out before planning (grasp groups reachable from no base position),
  /// tray_index into the scenario's trays.
  std::vector<pipeline::DroppedItem> dropped;
  std::string session_folder;
  double seconds = 0.0;
};

struct FillLevelExperiment {
  double sigma = 0.0;  ///< [m]
  std::vector<FillLevel> levels;
  plan::SchemeResult rand_all;      ///< Rand/ALL
  plan::SchemeResult rand_update;   ///< Rand/updateR
};

/// Runs the experiment, writing the recorded sessions under out_dir (staged and put in place at the
/// end by common/atomic_file.h StagedFolder; the scenario's files are never replaced). Throws
/// InputError on bad options, an out_dir that may not be written, a scenario whose target trays
/// list no objects, or a level that cannot be perceived.
FillLevelExperiment runFillLevelExperiment(const scene::Scenario& scenario,
                                           const pipeline::PlanningResources& resources,
                                           const std::string& out_dir,
                                           const FillLevelOptions& options = {});

/// One dropped item of a fill level.
struct FillLevelDrop {
  double fill = 0.0;
  pipeline::DroppedItem item;
};

/// The drops `scheme` (e.rand_all or e.rand_update) plans with: Rand/ALL plans on the full level
/// only, so its drops; Rand/updateR on every level, so all of them (in level order).
std::vector<FillLevelDrop> schemeDrops(const FillLevelExperiment& e,
                                       const plan::SchemeResult& scheme);

/// A scheme's status by plan_session's rule (pipeline::planDocumentStatus): "no_plan" when the
/// scheme found no plan, "partial" when a round is partial or schemeDrops is not empty, else
/// "planned".
std::string schemeStatus(const FillLevelExperiment& e, const plan::SchemeResult& scheme);

/// Parses "1,0.75,0.5" into fill levels: fractions in (0, 1], the first 1. Throws InputError
/// naming `field` otherwise.
std::vector<double> parseFillLevels(const std::string& text, const std::string& field);

}  // namespace baseplan::session
