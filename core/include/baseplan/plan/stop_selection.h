#pragma once
// Stop selection: the paper's 0-1 program (section V-E) — choose the fewest robust intersections
// such that every target tray is covered exactly once — solved exactly, and, among all
// minimum-stop choices, the one whose route start -> stops -> goal is shortest (the paper takes
// any).
//
// Exact cover by depth-first branch and bound (Algorithm X style): branch on the uncovered tray
// with the fewest usable candidates, try each candidate containing it that is disjoint from the
// trays already covered, bound by count + ceil(uncovered / largest candidate size). Phase 1 finds
// the minimum m, phase 2 enumerates every exact cover with m stops (or, with a stop budget
// CoverOptions::max_stops > m, with m..max_stops stops; up to max_covers), and each is routed
// (route.h) on the pluggable distance (distance.h).
//
// Objectives (StopSelectionOptions::objective):
//  - kShortestRoute (default, the paper's): the fewest stops, then the shortest route;
//  - kMostRobust: the highest mean inscribed radius of the stops (the paper's "robustness") among
//    the covers enumerated (so within the stop budget), then the fewest stops, then the shortest
//    route. The update schemes use it to spend their larger regions on robustness instead of on
//    fewer stops (update_schemes.h, UpdateStops::kStaticCount).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "baseplan/plan/distance.h"
#include "baseplan/plan/route.h"

namespace baseplan::plan {

struct CoverOptions {
  int max_covers = 100000;  ///< phase 2 stops after this many covers (result.truncated)
  /// Stop budget: also enumerate covers with up to this many stops. <= the minimum (default 0):
  /// only the minimum-stop covers.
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
  bool truncated = false;  ///< more minimum covers exist than max_covers
  long nodes = 0;          ///< search nodes expanded (both phases)
};
/// The status as a snake_case word (for JSON and logs).
const char* toString(CoverResult::Status status);

/// candidate_trays[i]: the tray ids intersection i reaches. Candidates holding a tray that is not a
/// target are not used. Throws InputError on duplicate target ids or more than 64 targets.
CoverResult minimumExactCovers(const std::vector<std::vector<int>>& candidate_trays,
                               const std::vector<int>& target_trays,
                               const CoverOptions& options = {});

enum class StopObjective { kShortestRoute, kMostRobust };

struct StopSelectionOptions {
  CoverOptions cover;
  RouteOptions route;
  StopObjective objective = StopObjective::kShortestRoute;  ///< see the top of this header

  std::string validate() const;
};

struct StopSelection {
  enum class Status { kOk, kNothingToCover, kUnreachable };
  Status status = Status::kOk;
  std::string message;
  std::vector<int> stops;  ///< candidate indices in visiting order
  double mean_radius = 0;  ///< kMostRobust: mean of the chosen stops' radii [m]; else 0
  Route route;             ///< order indexes `stops` as sorted ascending (cover order); length [m]
  int min_stops = 0;
  int covers_evaluated = 0;
  bool truncated = false;
  std::vector<int> uncoverable_trays;
  long nodes = 0;
};
/// The status as a snake_case word (for JSON and logs).
const char* toString(StopSelection::Status status);

/// Selects and orders the stops. candidate_positions[i] is intersection i's stop position (Map,
/// m); candidate_radii[i] its inscribed radius [m] (needed by kMostRobust only). The distance
/// model is queried once, for start, goal and the candidates that appear in some enumerated cover.
/// Ties (radius within 1e-9 m, route length within 1e-9 m) go to the lexicographically first
/// cover. Throws InputError on sizes that do not match or kMostRobust without radii.
StopSelection selectStops(const std::vector<std::vector<int>>& candidate_trays,
                          const std::vector<Eigen::Vector2d>& candidate_positions,
                          const std::vector<int>& target_trays, const Eigen::Vector2d& start_Map,
                          const Eigen::Vector2d& goal_Map, const DistanceModel& distance,
                          const StopSelectionOptions& options = {},
                          const std::vector<double>& candidate_radii = {});

/// Same, from covers already computed by minimumExactCovers (ranks and routes them only).
StopSelection selectStopsFromCovers(const CoverResult& covers,
                                    const std::vector<Eigen::Vector2d>& candidate_positions,
                                    const Eigen::Vector2d& start_Map,
                                    const Eigen::Vector2d& goal_Map, const DistanceModel& distance,
                                    const RouteOptions& options = {},
                                    StopObjective objective = StopObjective::kShortestRoute,
                                    const std::vector<double>& candidate_radii = {});

}  // namespace baseplan::plan
