#pragma once
// Update schemes of paper section VI: how each round's tray regions are combined from per-object
// (regular placement) or per-fill-level (random placement) masks, and the average robustness that
// the paper's Table II reports. Only masks are combined here; no region is recomputed.
//
// Rounds: one object is picked from every tray per round (the paper's setting); round r (0-based)
// of a tray with pick order o picks object o[r]. Rounds = the longest pick order; a tray whose
// order is exhausted takes no part in later rounds.
//  - ALL (regular): tray region = AND of all its objects' masks; one static plan, reused every
//  round.
//  - updateR: round r's tray region = AND over the objects still in the tray, o[r..end).
//  - updateT: round r's tray region = the mask of the round's target object o[r]; the pick order
//    comes from pairingPickOrder() (the paper's Fig. "pick order") or from the caller.
//  - Rand/ALL: one mask per tray (from the union of grasps over several captures); one static plan.
//  - Rand/updateR: one mask per fill level (e.g. 100/75/50/25 %); round r of R uses the level
//    whose fraction is nearest to the remaining fraction (R - r) / R (ties: the fuller level,
//    whose region is the conservative one).
// Average robustness = mean over rounds of (mean inscribed radius of that round's stops).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "baseplan/plan/plan.h"

namespace baseplan::plan {

/// A regularly filled tray: one base-region mask per object (regular placement).
struct RegularTray {
  int tray_id = 0;
  double yaw = 0.0;                              ///< base yaw facing the tray, Map [rad]
  std::vector<region::RegionMask> object_masks;  ///< object j's base region, on the scenario grid
  std::vector<int> pick_order;  ///< object indices, first picked first; empty = 0, 1, 2, ...
};

/// A randomly filled tray: masks per fill level.
struct RandomTray {
  int tray_id = 0;
  double yaw = 0.0;
  region::RegionMask all_mask;      ///< Rand/ALL region (union of grasps over captures)
  std::vector<double> fill_levels;  ///< fractions in (0, 1], e.g. {1.0, 0.75, 0.5, 0.25}
  std::vector<region::RegionMask> level_masks;  ///< one per fill level
  int objects = 12;                             ///< objects in a full tray = rounds of Rand/updateR
};

enum class Scheme { kRegAll, kRegUpdateR, kRegUpdateT, kRandAll, kRandUpdateR };
const char* toString(Scheme s);

struct SchemeRound {
  int round = 0;
  Plan plan;
  double robustness = 0.0;  ///< mean inscribed radius of the round's stops [m]
};

struct SchemeResult {
  enum class Status {
    kOk,
    kPartial,
    kNoPlan
  };  ///< kPartial: some round is partial; kNoPlan: some round has no plan
  Status status = Status::kOk;
  std::string message;
  Scheme scheme = Scheme::kRegAll;
  bool static_plan = false;  ///< ALL schemes: rounds[0].plan serves every round
  std::vector<SchemeRound> rounds;
  double average_robustness = 0.0;  ///< mean over rounds of SchemeRound::robustness [m]
};

/// Plans every round of a regular-placement scheme (kRegAll, kRegUpdateR, kRegUpdateT). A static
/// scheme is planned once and reported with one round per pick round (same plan, same robustness).
/// Throws InputError on a bad pick order (index out of range or repeated) or a random scheme.
SchemeResult runRegularScheme(Scheme scheme, const region::BaseGrid& grid,
                              const std::vector<RegularTray>& trays,
                              const Eigen::Vector2d& start_Map, const Eigen::Vector2d& goal_Map,
                              const DistanceModel& distance, const PlanOptions& options = {});

/// Plans a random-placement scheme (kRandAll, kRandUpdateR). Throws InputError on mismatched fill
/// levels/masks or a regular scheme.
SchemeResult runRandomScheme(Scheme scheme, const region::BaseGrid& grid,
                             const std::vector<RandomTray>& trays, const Eigen::Vector2d& start_Map,
                             const Eigen::Vector2d& goal_Map, const DistanceModel& distance,
                             const PlanOptions& options = {});

/// The paper's pairing heuristic (Fig. "pick order"): objects of neighbouring trays are paired so
/// that the distance between paired objects stays nearly constant, and pair i is picked in round
/// i. Objects are given by their positions in their own tray's frame (p_TrayObject, [m]); tray 0's
/// objects keep their index order, and every other tray's objects are matched to tray 0's by
/// greedy nearest local position (all pairs sorted by distance, ties by index), which for trays
/// with the same layout is the identity ("same object index in each tray's local grid"). Returns
/// one pick order per tray. Trays with more objects than tray 0 pick the unmatched ones last.
std::vector<std::vector<int>> pairingPickOrder(
    const std::vector<std::vector<Eigen::Vector2d>>& p_TrayObject);

/// Index of the fill level used when `remaining_fraction` of the objects remain (see above).
int fillLevelFor(const std::vector<double>& fill_levels, double remaining_fraction);

}  // namespace baseplan::plan
