#pragma once
// Stop selection: which intersections (candidates) to stop at, so that every target tray is served
// exactly once (the paper's 0-1 program, section V-E), and in which order to visit them.
//
// Objectives (StopSelectionOptions::objective):
//  - kShortestRoute (default, the paper's): the fewest stops, then the shortest route (the paper
//    takes any minimum-stop choice);
//  - kMostRobust: the highest mean inscribed radius of the stops among the covers within the stop
//    budget (CoverOptions::max_stops), then the fewest stops, then the shortest route. The update
//    schemes use it to spend larger regions on robustness (update_schemes.h, kStaticCount);
//  - kExpectedTime: the lowest expected time (expected_time.h: travel + overhead per stop +
//    (1 - P) x recovery per stop) among *all* exact covers (any number of stops; up to the budget
//    when one is set) and their visiting orders.
// Whole-plan target (plan_p_min > 0, needs the candidates' P): only covers whose product of the
// stops' P is >= plan_p_min compete; with kShortestRoute and no budget the stop count grows past
// the minimum until some cover meets the target. When no cover meets it, the selection is made
// without the target and says so (StopSelection::target_met = false, message).
//
// Search: exact cover by depth-first branch and bound (Algorithm X style): branch on the uncovered
// tray with the fewest usable candidates, try each candidate containing it that is disjoint from
// the trays already covered. Phase 1 finds the minimum stop count m (bound: count +
// ceil(uncovered / largest candidate)); phase 2 enumerates covers for the objective, each routed
// (route.h: Held-Karp up to RouteOptions::exact_max_stops stops, else a heuristic) on the
// pluggable distance (distance.h). kExpectedTime also prunes a partial cover when its stops' time
// plus, for every uncovered tray, the cheapest per-tray share of a candidate holding it is already
// above the best complete plan (a valid bound: exact). Route lengths are taken as >= 0 only, so
// no triangle inequality is assumed of the distance model.
//
// Bounded search: at most CoverOptions::max_covers covers are collected (kShortestRoute,
// kMostRobust) or routed (kExpectedTime); when that limit cuts the search, StopSelection::truncated
// is set and the choice is the best among the covers seen. Without truncation (and with exact
// routes, Route::exact) the choice is optimal for the objective.
//
// Independence of numbering (selectStops): the search runs in a canonical order -- candidates by
// position (Map x, then y), then size (larger first), then P (higher first), then radius (larger
// first); trays by the sorted ranks of the candidates holding them -- and ties between covers
// (objective values within 1e-9) go to the cover first in that order (covers compared as the
// sorted lists of their candidates' ranks). So the chosen stops do not depend on how trays or
// candidates are numbered, also when the search is truncated; only candidates identical in all of
// these keys fall back to their index. minimumExactCovers() alone searches in index order.

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "baseplan/plan/distance.h"
#include "baseplan/plan/expected_time.h"
#include "baseplan/plan/route.h"

namespace baseplan::plan {

struct CoverOptions {
  /// Search bound: at most this many covers collected (kShortestRoute, kMostRobust) or routed
  /// (kExpectedTime); beyond, the search stops (truncated).
  int max_covers = 100000;
  /// Stop budget: also consider covers with up to this many stops. <= the minimum (default 0):
  /// kShortestRoute and kMostRobust take only the minimum-stop covers, kExpectedTime every cover.
  int max_stops = 0;

  std::string validate() const;
};

struct CoverResult {
  enum class Status { kOk, kNothingToCover };
  Status status = Status::kOk;
  std::string message;
  std::vector<int>
      uncoverable_trays;  ///< targets in no candidate (ascending ids); the covers skip them
  int min_stops = 0;
  /// Every exact cover of the coverable targets with min_stops (..max_stops) candidates: candidate
  /// indices ascending; covers in lexicographic order.
  std::vector<std::vector<int>> covers;
  bool truncated = false;  ///< more covers exist than max_covers
  long nodes = 0;          ///< search nodes expanded (both phases)
};
/// The status as a snake_case word (for JSON and logs).
const char* toString(CoverResult::Status status);

/// candidate_trays[i]: the tray ids intersection i reaches. Candidates holding a tray that is not a
/// target are not used. Searches in candidate index order (see the top of this header). Throws
/// InputError on duplicate target ids or more than kMaxPlanTrays (intersections.h) targets.
CoverResult minimumExactCovers(const std::vector<std::vector<int>>& candidate_trays,
                               const std::vector<int>& target_trays,
                               const CoverOptions& options = {});

enum class StopObjective { kShortestRoute, kMostRobust, kExpectedTime };
const char* toString(StopObjective o);  ///< "fewest_stops", "most_robust", "expected_time"
/// Parses the names of toString (case-insensitive). Throws InputError otherwise.
StopObjective parseStopObjective(const std::string& text);

struct StopSelectionOptions {
  CoverOptions cover;
  RouteOptions route;
  StopObjective objective = StopObjective::kShortestRoute;  ///< see the top of this header
  ExpectedTimeOptions time;  ///< kExpectedTime's parameters (and the reported expected time)
  double plan_p_min = 0.0;   ///< whole-plan target: product of the stops' P >= this; 0: none

  std::string validate() const;
};

/// The candidates of one selection, all vectors one entry per candidate.
struct StopCandidates {
  std::vector<std::vector<int>> trays;     ///< tray ids each candidate serves
  std::vector<Eigen::Vector2d> positions;  ///< its stop position, Map [m]
  std::vector<double> radii;      ///< inscribed radius [m]; needed by kMostRobust, else may be empty
  std::vector<double> p_success;  ///< P at the position; needed by kExpectedTime and plan_p_min,
                                  ///< else may be empty (then no success or recovery is reported)
};

struct StopSelection {
  enum class Status { kOk, kNothingToCover, kUnreachable };
  Status status = Status::kOk;
  std::string message;
  std::vector<int> stops;  ///< candidate indices in visiting order
  double mean_radius = 0;  ///< kMostRobust: mean of the chosen stops' radii [m]; else 0
  Route route;             ///< order indexes the chosen cover; length [m]
  int min_stops = 0;
  int covers_evaluated = 0;  ///< covers routed
  bool truncated = false;    ///< max_covers cut the search (the choice is the best seen)
  std::vector<int> uncoverable_trays;
  long nodes = 0;
  /// Product of the chosen stops' P (NaN without p_success).
  double success = std::numeric_limits<double>::quiet_NaN();
  ExpectedTime expected_time;  ///< of the chosen plan (recovery 0 without p_success)
  bool target_met = true;      ///< plan_p_min met (true when no target)
  double cover_s = 0;          ///< wall time of the cover search without routing [s]
  double route_s = 0;          ///< wall time of the distance matrix and the routing [s]
};
/// The status as a snake_case word (for JSON and logs).
const char* toString(StopSelection::Status status);

/// Selects and orders the stops (see the top of this header). The distance model is queried
/// once, for start, goal and the candidates that may appear in a cover. Throws InputError on
/// invalid options, vectors whose sizes do not match, kMostRobust without radii, or
/// kExpectedTime / plan_p_min without p_success.
StopSelection selectStops(const StopCandidates& candidates, const std::vector<int>& target_trays,
                          const Eigen::Vector2d& start_Map, const Eigen::Vector2d& goal_Map,
                          const DistanceModel& distance, const StopSelectionOptions& options = {});

/// The same with the candidates given as separate vectors (no P).
StopSelection selectStops(const std::vector<std::vector<int>>& candidate_trays,
                          const std::vector<Eigen::Vector2d>& candidate_positions,
                          const std::vector<int>& target_trays, const Eigen::Vector2d& start_Map,
                          const Eigen::Vector2d& goal_Map, const DistanceModel& distance,
                          const StopSelectionOptions& options = {},
                          const std::vector<double>& candidate_radii = {});

/// Ranks and routes covers already computed by minimumExactCovers (kShortestRoute or kMostRobust;
/// ties to the earlier cover of the list).
StopSelection selectStopsFromCovers(const CoverResult& covers,
                                    const std::vector<Eigen::Vector2d>& candidate_positions,
                                    const Eigen::Vector2d& start_Map,
                                    const Eigen::Vector2d& goal_Map, const DistanceModel& distance,
                                    const RouteOptions& options = {},
                                    StopObjective objective = StopObjective::kShortestRoute,
                                    const std::vector<double>& candidate_radii = {});

}  // namespace baseplan::plan
