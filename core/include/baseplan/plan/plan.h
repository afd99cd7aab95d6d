#pragma once
// The whole sequencing stage on plain data: tray regions -> intersections -> robust stops ->
// minimum-stop, shortest-route plan (paper sections V-C .. V-E). Nothing here recomputes regions.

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
  Eigen::Vector2d position{0, 0};  ///< inscribed circle centre, Map [m]
  Eigen::Vector2d naive_position{
      0, 0};               ///< intersection centroid, snapped to the nearest member cell if outside
  std::vector<int> trays;  ///< tray ids served here (ascending)
  std::vector<double> yaws;               ///< base yaw per tray in `trays` [rad]
  std::vector<std::vector<int>> objects;  ///< objects per tray in `trays`
  double inscribed_radius = 0.0;          ///< [m]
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
  double select_s = 0;   ///< exact cover search
  double route_s = 0;    ///< distance matrix + ordering + polyline
};

struct Plan {
  enum class Status { kOk, kPartial, kNoPlan };  ///< kPartial: some trays uncoverable (see trays)
  Status status = Status::kOk;
  std::string message;
  Eigen::Vector2d start{0, 0}, goal{0, 0};  ///< Map [m]
  std::vector<PlanStop> stops;              ///< in visiting order
  double route_length = 0.0;                ///< start -> stops -> goal [m]
  bool route_exact = false;
  std::vector<Eigen::Vector2d> polyline;  ///< the travelled path, Map [m]
  std::vector<TrayStatus> trays;          ///< one per input tray, input order
  int min_stops = 0;
  int covers_evaluated = 0;
  IntersectionResult intersections;
  StageTimings timings;

  /// Mean inscribed radius of the stops [m] (0 without stops).
  double meanInscribedRadius() const;
};

/// Plans the stops. Throws InputError on invalid options or inputs (see the stage functions).
Plan planSequence(const grid::BaseGrid& grid, const std::vector<TrayMask>& trays,
                  const Eigen::Vector2d& start_Map, const Eigen::Vector2d& goal_Map,
                  const DistanceModel& distance, const PlanOptions& options = {});

const char* toString(Plan::Status s);
const char* toString(TrayStatus::Status s);

}  // namespace baseplan::plan
