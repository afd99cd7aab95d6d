#pragma once
// The whole sequencing stage on plain data: tray regions -> intersections (each with its stop
// position and success probability) -> stops accepted by the rule -> the cover and route chosen by
// the objective (paper sections V-C .. V-E). Nothing here recomputes regions.
//
// Success probability: every stop's P (success_probability.h: the probability that the base,
// arriving with the Gaussian positioning error of sigma, lies in the stop's region) at the chosen
// position, at the inscribed centre, at the centroid stop and at the argmax; the plan's P is their
// product (the stops' errors are independent). Plan::route_length is the length of
// Plan::polyline, the path actually travelled.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "baseplan/plan/distance.h"
#include "baseplan/plan/intersections.h"
#include "baseplan/plan/stop_selection.h"
#include "baseplan/grid/base_grid.h"

namespace baseplan::plan {

struct PlanOptions {
  IntersectionOptions intersections;  ///< sigma lives here (intersections.sigma) [m]
  StopSelectionOptions selection;

  std::string validate() const;
};

struct PlanStop {
  Eigen::Vector2d position{0, 0};  ///< where the base stops (IntersectionOptions::placement), Map [m]
  Eigen::Vector2d centre{0, 0};    ///< inscribed circle centre, Map [m]
  Eigen::Vector2d naive_position{
      0, 0};  ///< intersection centroid, snapped to the nearest member cell if outside
  Eigen::Vector2d max_position{0, 0};  ///< member cell of highest P, Map [m]
  std::vector<int> trays;              ///< tray ids served here (ascending)
  std::vector<double> yaws;               ///< base yaw per tray in `trays` [rad]
  std::vector<std::vector<int>> objects;  ///< objects per tray in `trays`
  double inscribed_radius = 0.0;          ///< [m] (inscribed_circle.h convention)
  double clearance = 0.0;  ///< distance from position to the nearest non-member square [m]
  double p_success = 0.0;  ///< P at position
  double p_centre = 0.0;   ///< P at the inscribed centre
  double p_naive = 0.0;    ///< P at naive_position (the centroid stop)
  double p_max = 0.0;      ///< P at max_position
  int cell_count = 0;
  int intersection = -1;  ///< index into Plan::intersections.intersections
};

struct TrayStatus {
  enum class Status { kCovered, kEmptyRegion, kThinRegion, kUnreachable };
  int tray_id = 0;
  Status status = Status::kCovered;
  std::string message;
};

struct StageTimings {
  double explore_s = 0;  ///< forming the ANDs of the intersections
  double robust_s = 0;   ///< inscribed circles (distance transforms)
  double success_s = 0;  ///< success maps (P of every evaluated intersection)
  double select_s = 0;   ///< exact cover search (without routing)
  double route_s = 0;    ///< distance matrix + ordering + polyline
};

struct Plan {
  enum class Status { kOk, kPartial, kNoPlan };  ///< kPartial: some trays uncoverable (see trays)
  Status status = Status::kOk;
  std::string message;
  Eigen::Vector2d start{0, 0}, goal{0, 0};  ///< Map [m]
  std::vector<PlanStop> stops;              ///< in visiting order
  double route_length = 0.0;  ///< start -> stops -> goal [m]: the length of `polyline`
  bool route_exact = false;   ///< the visiting order is optimal (Held-Karp)
  std::vector<Eigen::Vector2d> polyline;  ///< the travelled path, Map [m]
  std::vector<TrayStatus> trays;          ///< one per input tray, input order
  int min_stops = 0;
  int covers_evaluated = 0;  ///< covers routed by the selection
  /// The cover search hit CoverOptions::max_covers: the choice is the best among the covers seen.
  bool covers_truncated = false;
  int max_covers = 0;  ///< the search bound in force
  AcceptanceRule rule = AcceptanceRule::kRadius;
  StopPlacement placement = StopPlacement::kInscribedCentre;
  double placement_margin = 0.0;  ///< IntersectionOptions::placement_margin used
  StopObjective objective = StopObjective::kShortestRoute;
  double sigma = 0.0;         ///< [m]
  double p_min = 0.0;         ///< kProbability's per-stop threshold
  double plan_p_min = 0.0;    ///< whole-plan target (0: none)
  bool plan_target_met = true;
  double success = 0.0;       ///< product of the stops' p_success (1 without stops)
  ExpectedTime expected_time;  ///< with StopSelectionOptions::time, whatever the objective
  ExpectedTimeOptions time;    ///< the parameters it was computed with
  IntersectionResult intersections;
  StageTimings timings;

  /// Mean inscribed radius of the stops [m] (0 without stops).
  double meanInscribedRadius() const;
  /// Mean p_success of the stops (0 without stops).
  double meanSuccess() const;
  /// The value of the objective: kShortestRoute the route length [m], kMostRobust the mean
  /// inscribed radius [m], kExpectedTime the expected time [s].
  double objectiveValue() const;
};

/// Plans the stops. Throws InputError on invalid options or inputs (see the stage functions).
Plan planSequence(const grid::BaseGrid& grid, const std::vector<TrayMask>& trays,
                  const Eigen::Vector2d& start_Map, const Eigen::Vector2d& goal_Map,
                  const DistanceModel& distance, const PlanOptions& options = {});

const char* toString(Plan::Status s);
const char* toString(TrayStatus::Status s);

}  // namespace baseplan::plan
