#pragma once
// The top view of one round of a scenario plan: the scenario's furniture and obstacles, every tray
// (targets with the round's base region), the round's stops with their intersections, start, goal
// and route.

#include <string>

#include "baseplan/pipeline/scenario_plan.h"
#include "baseplan/region/region_builder.h"
#include "baseplan/report/top_view.h"
#include "baseplan/scene/scene.h"

namespace baseplan::report {

/// The furniture and obstacles of a scenario as filled footprints: table tops, shelf footprints,
/// boxes and cylinders (circles when upright, else their bounding rectangle).
std::vector<TopViewShape> scenarioShapes(const scene::Scenario& scenario);

/// The view of round `round` of `plan` (computed on `regions` of `scenario`). The title names the
/// scenario; the subtitle the scheme, the round, sigma, the stops, the route length and `status`:
/// plan.json's status ("planned", "partial", "no_plan", ...; pipeline/plan_document.h), which says
/// "partial" when grasp groups were dropped; empty: the scheme's own status ("ok"/"no_plan",
/// which knows nothing of what was dropped before planning). Throws InputError for a round the
/// plan does not have.
TopView topViewOf(const scene::Scenario& scenario, const region::RegionSet& regions,
                  const pipeline::ScenarioPlan& plan, int round, const std::string& status = "");

/// The base region of one tray (Scenario::trays index `tray`) as round `round` of `plan` plans it:
/// the scenario's furniture and every tray outlined, only this tray's region filled, no stops or
/// route. Throws InputError for a round the plan does not have or a tray out of range.
TopView trayRegionViewOf(const scene::Scenario& scenario, const region::RegionSet& regions,
                         const pipeline::ScenarioPlan& plan, int tray, int round = 0);

}  // namespace baseplan::report
