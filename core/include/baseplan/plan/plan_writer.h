#pragma once
// Output of the sequencing stage: plan.json and a top-view PNG. Files are written atomically
// (common/atomic_file.h), so a reader never sees a partial file. plan.json holds no wall-clock time:
// identical inputs give byte-identical files; the stage timings are written apart (timings.json
// beside plan.json, the layout "timings" below).
//
// JSON layout (units: m, rad):
//  plan:   {"status", "message", "start": [x, y], "goal": [x, y], "route_length", "route_exact",
//           "polyline": [[x, y], ...], "min_stops",
//           "stops": [{"position": [x, y], "naive_position": [x, y], "trays": [id...],
//                      "yaw": [rad per tray], "objects": [[idx...] per tray], "inscribed_radius",
//                      "cell_count"}...],
//           "trays": [{"id", "status", "message"}...],
//           "intersections": {"visited", "empty", "thin", "robust", "max_order"}}
//  scheme: {"scheme", "status", "message", "static", "average_robustness",
//           "rounds": [{"round", "robustness", "plan": <plan>}...]}
//  timings of a plan [s]: {"explore_intersections", "robust_positions", "stop_selection",
//           "shortest_path"}; of a scheme: {"rounds": [{"round", <the plan's timings>}...]}

#include <string>
#include <vector>

#include "baseplan/plan/intersections.h"
#include "baseplan/plan/plan.h"
#include "baseplan/plan/update_schemes.h"
#include "baseplan/grid/base_grid.h"

namespace baseplan::plan {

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
