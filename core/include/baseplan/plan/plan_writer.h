#pragma once
// Output of the sequencing stage: plan.json and a top-view PNG. Files are written atomically
// (common/atomic_file.h), so a reader never sees a partial file. plan.json holds no wall-clock time:
// identical inputs give byte-identical files; the stage timings are written apart (timings.json
// beside plan.json, the layout "timings" below).
//
// JSON layout (units: m, rad, s; probabilities in [0, 1]; null where not evaluated). The versioned
// schema of the files the tools write is docs/schema/plan.schema.json ($defs/plan is this layout):
//  plan:   {"status", "message", "start": [x, y], "goal": [x, y], "route_length" (= the polyline's
//           length), "route_exact", "polyline": [[x, y], ...], "min_stops",
//           "stops": [{"x", "y" (where the base stops, frame frame_id), "yaw" (base heading at
//                      the first tray served, = tray_yaws[0]), "frame_id" ("map"),
//                      "position": [x, y] (= [x, y]), "naive_position": [x, y]
//                      (centroid), "inscribed_centre": [x, y], "max_probability_position": [x, y],
//                      "trays": [tray index...], "tray_yaws": [rad per tray],
//                      "objects": [[object index...] per tray],
//                      "inscribed_radius", "clearance" (to the nearest non-member square),
//                      "cell_count", "p_success" (P at position), "p_inscribed_centre",
//                      "p_centroid", "p_max"}...],
//           "trays": [{"id", "status", "message"}...],
//           "intersections": {"visited", "empty", "thin" (refused), "robust" (accepted),
//                             "max_order", "rule",
//                             "refused": [{"trays", "inscribed_radius", "p_max", "reason"}...]},
//           "success": {"rule", "placement", "sigma", "p_min" (probability rule), "plan_p_min",
//                       "plan_target_met", "plan_probability" (product of p_success),
//                       "mean_stop_probability"},
//           "objective": {"name", "value", "expected_time_s", "travel_s", "stops_s",
//                         "recovery_s", "base_speed", "stop_overhead", "recovery_time"},
//           "cover_search": {"covers_evaluated", "max_covers", "truncated", "exact"}}
//  scheme: {"scheme", "status", "message", "static", "average_robustness", "average_success"
//           (mean over rounds of the stops' mean P), "average_plan_success" (mean over rounds of
//           the plan's P), "rounds": [{"round", "robustness", "success", "plan_success",
//           "plan": <plan>}...]}
//  timings of a plan [s]: {"explore_intersections", "robust_positions", "success_probability",
//           "stop_selection", "shortest_path"}; of a scheme: {"rounds": [{"round", <the plan's
//           timings>}...]}

#include <string>
#include <vector>

#include "baseplan/plan/intersections.h"
#include "baseplan/plan/plan.h"
#include "baseplan/plan/update_schemes.h"
#include "baseplan/grid/base_grid.h"

namespace baseplan::plan {

/// The frame every position of a plan is expressed in (REP 105 "map"; the scenario's Map frame).
inline constexpr const char* kPlanFrameId = "map";

/// The plan as JSON text (layout above); indent < 0 gives one line.
std::string planToJson(const Plan& plan, int indent = 2);
std::string schemeToJson(const SchemeResult& scheme, int indent = 2);
/// The stage timings (layout "timings" above), kept out of plan.json.
std::string planTimingsToJson(const Plan& plan, int indent = 2);
std::string schemeTimingsToJson(const SchemeResult& scheme, int indent = 2);

void writePlanJson(const std::string& path, const Plan& plan);
void writeSchemeJson(const std::string& path, const SchemeResult& scheme);

struct TopViewOptions {
  int pixels_per_cell = 3;
  std::string validate() const;
};

/// Top view (Map x to the right, Map y up) of the grid: each tray's region in its own colour
/// (blended where they overlap), the stops' intersections outlined, their inscribed circles, the
/// route polyline, start (green) and goal (red). Encodes a PNG; throws InputError on mask/grid
/// mismatch or when writing fails.
std::string renderTopViewPng(const grid::BaseGrid& grid, const std::vector<TrayMask>& trays,
                             const Plan& plan, const TopViewOptions& options = {});
void writeTopViewPng(const std::string& path, const grid::BaseGrid& grid,
                     const std::vector<TrayMask>& trays, const Plan& plan,
                     const TopViewOptions& options = {});

}  // namespace baseplan::plan
