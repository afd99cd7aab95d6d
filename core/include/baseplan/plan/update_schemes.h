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
// Average robustness = mean over rounds of (mean inscribed radius of that round's stops), the
// paper's Table II figure; average success = mean over rounds of (mean success probability of
// that round's stops, success_probability.h), and average plan success = mean over rounds of the
// round plan's P (the product over its stops).
//
// What an update scheme spends its larger regions on (UpdateStops):
//  - kFewest (default): every round re-planned for the fewest stops, then the shortest route.
//    Larger regions make larger intersections usable, so rounds may need fewer stops than the
//    static plan, each with an inscribed radius just above sigma: more efficient, not necessarily
//    more robust (measured on paper_row9: updateT 3 stops per round against ALL's 5).
//  - kStaticCount: every round keeps at most the static plan's stop count (Reg/ALL's, or
//    Rand/ALL's) and takes the most robust cover (StopObjective::kMostRobust: highest mean
//    inscribed radius, then fewest stops, then shortest route; a static plan without any stop
//    leaves the rounds planned as with kFewest). A round's masks contain the static
//    ones (updateR's AND runs over a subset of the objects; updateT's mask is one of them), and the
//    inscribed radius grows with the mask, so ALL's cover is still a candidate with radii at least
//    as large: every round is at least as robust as ALL, and updateT's rounds at least as robust as
//    updateR's: for regular placement the paper's Table II ordering ALL <= updateR <= updateT holds
//    by construction. (Rand/updateR's fill-level masks need not contain Rand/ALL's, so there the
//    budget applies without that guarantee.)

#include <Eigen/Core>
#include <string>
#include <vector>

#include "baseplan/plan/plan.h"

namespace baseplan::plan {

/// A regularly filled tray: one base-region mask per object (regular placement).
struct TrayObjectMasks {
  int tray_id = 0;
  double yaw = 0.0;                              ///< base yaw facing the tray, Map [rad]
  std::vector<grid::RegionMask> object_masks;  ///< object j's base region, on the scenario grid
  std::vector<int> pick_order;  ///< object indices, first picked first; empty = 0, 1, 2, ...
};

/// A randomly filled tray: masks per fill level.
struct TrayLevelMasks {
  int tray_id = 0;
  double yaw = 0.0;
  grid::RegionMask all_mask;      ///< Rand/ALL region (union of grasps over captures)
  std::vector<double> fill_levels;  ///< fractions in (0, 1], e.g. {1.0, 0.75, 0.5, 0.25}
  std::vector<grid::RegionMask> level_masks;  ///< one per fill level
  int objects = 12;                             ///< objects in a full tray = rounds of Rand/updateR
};

enum class Scheme { kRegAll, kRegUpdateR, kRegUpdateT, kRandAll, kRandUpdateR };
const char* toString(Scheme s);

enum class UpdateStops { kFewest, kStaticCount };  ///< see the top of this header
const char* toString(UpdateStops u);
/// Parses "fewest" or "static" (case-insensitive). Throws InputError otherwise.
UpdateStops parseUpdateStops(const std::string& text);
/// Parses a regular-placement scheme: "all", "updateR", "updateT" (case-insensitive). Throws
/// InputError otherwise.
Scheme parseRegularScheme(const std::string& name);

struct SchemeRound {
  int round = 0;
  Plan plan;
  double robustness = 0.0;    ///< mean inscribed radius of the round's stops [m]
  double success = 0.0;       ///< mean P of the round's stops
  double plan_success = 0.0;  ///< P of the round's plan (product over its stops)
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
  double average_robustness = 0.0;    ///< mean over rounds of SchemeRound::robustness [m]
  double average_success = 0.0;       ///< mean over rounds of SchemeRound::success
  double average_plan_success = 0.0;  ///< mean over rounds of SchemeRound::plan_success
  UpdateStops update_stops = UpdateStops::kFewest;
  int stop_budget = 0;  ///< kStaticCount: the static plan's stop count every round kept within
};
/// The status as a snake_case word (for JSON and logs).
const char* toString(SchemeResult::Status status);

/// Plans every round of a regular-placement scheme (kRegAll, kRegUpdateR, kRegUpdateT). A static
/// scheme is planned once and reported with one round per pick round (same plan, same robustness).
/// update_stops applies to the update schemes (kStaticCount plans Reg/ALL first for its count).
/// Throws InputError on a bad pick order (index out of range or repeated) or a random scheme.
SchemeResult runRegularScheme(Scheme scheme, const grid::BaseGrid& grid,
                              const std::vector<TrayObjectMasks>& trays,
                              const Eigen::Vector2d& start_Map, const Eigen::Vector2d& goal_Map,
                              const DistanceModel& distance, const PlanOptions& options = {},
                              UpdateStops update_stops = UpdateStops::kFewest);

/// Plans a random-placement scheme (kRandAll, kRandUpdateR); update_stops as above (kStaticCount
/// plans Rand/ALL first for its count). Throws InputError on mismatched fill levels/masks or a
/// regular scheme.
SchemeResult runRandomScheme(Scheme scheme, const grid::BaseGrid& grid,
                             const std::vector<TrayLevelMasks>& trays, const Eigen::Vector2d& start_Map,
                             const Eigen::Vector2d& goal_Map, const DistanceModel& distance,
                             const PlanOptions& options = {},
                             UpdateStops update_stops = UpdateStops::kFewest);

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
