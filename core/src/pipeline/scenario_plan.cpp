#include "baseplan/pipeline/scenario_plan.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "baseplan/common/error.h"
#include "baseplan/plan/distance.h"
#include "baseplan/plan/inscribed_circle.h"
#include "baseplan/plan/intersections.h"

namespace baseplan::pipeline {

using namespace plan;

namespace {
double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

std::vector<TrayObjectMasks> trayObjectMasks(const scene::Scenario& scenario,
                                      const region::RegionSet& regions,
                                      std::vector<std::vector<int>>* object_index) {
  const std::vector<int> targets = scenario.targetTrayIndices();
  std::vector<TrayObjectMasks> out;
  if (object_index) object_index->clear();
  for (const auto& tr : regions.trays) {
    if (std::find(targets.begin(), targets.end(), tr.tray) == targets.end()) continue;
    if (tr.target_objects.empty()) continue;
    TrayObjectMasks rt;
    rt.tray_id = tr.tray;
    rt.yaw = tr.yaw;
    std::vector<int> idx;
    for (int j : tr.target_objects) {
      const region::ObjectRegion* o = nullptr;
      for (const auto& cand : regions.objects)
        if (cand.tray == tr.tray && cand.object == j) o = &cand;
      if (!o)
        throw InputError::field("trayObjectMasks", "regions.objects",
                                "a region for every target object", "none for " + tr.tray_id);
      rt.object_masks.push_back(o->mask);
      idx.push_back(j);
    }
    out.push_back(std::move(rt));
    if (object_index) object_index->push_back(std::move(idx));
  }
  return out;
}

std::vector<std::vector<int>> scenarioPairingOrder(
    const scene::Scenario& scenario, const std::vector<TrayObjectMasks>& trays,
    const std::vector<std::vector<int>>& object_index) {
  if (object_index.size() != trays.size())
    throw InputError::field("scenarioPairingOrder", "object_index", "one list per tray",
                            std::to_string(object_index.size()));
  std::vector<std::vector<Eigen::Vector2d>> p;
  for (std::size_t t = 0; t < trays.size(); ++t) {
    const auto& tray = scenario.trays.at(trays[t].tray_id);
    std::vector<Eigen::Vector2d> pts;
    for (int j : object_index[t])
      pts.push_back(tray.objects.at(j).X_TrayObject.translation().head<2>());
    p.push_back(std::move(pts));
  }
  return pairingPickOrder(p);
}

void applyPlanningTask(const scene::PlanningTask& t, PlanOptions& o) {
  if (t.rule) o.intersections.rule = parseAcceptanceRule(*t.rule);
  if (t.p_min) o.intersections.p_min = *t.p_min;
  if (t.placement) o.intersections.placement = parseStopPlacement(*t.placement);
  if (t.placement_margin) o.intersections.placement_margin = *t.placement_margin;
  if (t.objective) o.selection.objective = parseStopObjective(*t.objective);
  if (t.plan_p_min) o.selection.plan_p_min = *t.plan_p_min;
  if (t.base_speed) o.selection.time.base_speed = *t.base_speed;
  if (t.stop_overhead) o.selection.time.stop_overhead = *t.stop_overhead;
  if (t.recovery_time) o.selection.time.recovery_time = *t.recovery_time;
}

std::string ScenarioPlanOptions::validate() const {
  if (scheme != Scheme::kRegAll && scheme != Scheme::kRegUpdateR && scheme != Scheme::kRegUpdateT)
    return "scheme must be a regular scheme (all, updateR, updateT)";
  if (std::isnan(sigma)) return "sigma must be a number";
  if (!straight_line) {
    const std::string f = floor.validate();
    if (!f.empty()) return f;
  }
  return "";
}

namespace {

// A start or goal the scenario states must be a place the base can stand on: otherwise every route
// fails, and the stop selection could only say "a stop, the start or the goal unreachable".
void requireStandingRoom(const scene::Scenario& scenario, const FloorMap& floor,
                         const ScenarioFloorOptions& options, const Eigen::Vector2d& p,
                         const char* field) {
  if (floor.shortestPath(p, p).status != FloorPath::Status::kStartBlocked) return;
  const ScenarioFloorOptions resolved = resolveFloorOptions(scenario, options);
  std::ostringstream expected, got;
  expected << "a floor position the base can stand on (its centre at least " << resolved.base_radius
           << " m from every floor obstacle, or within " << resolved.map.snap_radius
           << " m of such a position)";
  got << "(" << p.x() << ", " << p.y() << ")";
  const std::vector<std::string> near = floorObstaclesAt(scenario, p, options);
  for (std::size_t i = 0; i < near.size(); ++i)
    got << (i == 0 ? ", too close to " : ", ") << near[i];
  if (near.empty()) got << ", blocked on the floor map (the OctoMap, or outside the map)";
  throw InputError::field(scenario.sourceName(), field, expected.str(), got.str());
}

}  // namespace

void requirePlannableTargets(const scene::Scenario& scenario) {
  const std::size_t targets = scenario.targetTrayIndices().size();
  if (targets <= static_cast<std::size_t>(plan::kMaxPlanTrays)) return;
  throw InputError::field(
      scenario.sourceName(), "target_trays",
      "at most " + std::to_string(plan::kMaxPlanTrays) +
          " trays in one plan (the planner holds a set of trays in one 64-bit word; list the "
          "trays of each plan in target_trays)",
      std::to_string(targets) +
          (scenario.target_trays.empty() ? " (none listed: every tray of the scenario)" : ""));
}

ScenarioPlan planScenario(const scene::Scenario& scenario, const region::RegionSet& regions,
                          const ScenarioPlanOptions& options) {
  const std::string err = options.validate();
  if (!err.empty()) throw InputError("ScenarioPlanOptions: " + err);
  requirePlannableTargets(scenario);
  ScenarioPlan sp;
  sp.sigma = options.sigma >= 0 ? options.sigma : scenario.sigma;
  sp.trays = trayObjectMasks(scenario, regions, &sp.object_index);
  if (sp.trays.empty())
    throw InputError::field("planScenario", "regions", "at least one target tray", "none");
  if (options.scheme == Scheme::kRegUpdateT) {
    const auto order = scenarioPairingOrder(scenario, sp.trays, sp.object_index);
    for (std::size_t t = 0; t < sp.trays.size(); ++t) sp.trays[t].pick_order = order[t];
  }
  sp.start = scenarioStart(scenario, regions.grid);
  sp.goal = scenarioGoal(scenario, regions.grid);
  std::unique_ptr<DistanceModel> distance;
  if (options.straight_line) {
    distance = std::make_unique<StraightLineDistance>();
  } else {
    const auto t0 = std::chrono::steady_clock::now();
    sp.floor = scenarioFloorMap(scenario, regions.grid, options.floor);
    sp.floor_s = seconds(t0);
    if (scenario.has_start)
      requireStandingRoom(scenario, *sp.floor, options.floor, sp.start, "start");
    if (scenario.has_goal) requireStandingRoom(scenario, *sp.floor, options.floor, sp.goal, "goal");
    distance = std::make_unique<FloorMapDistance>(sp.floor);
  }
  PlanOptions po = options.plan;
  po.intersections.sigma = sp.sigma;
  applyPlanningTask(scenario.task, po);
  applyPlanningTask(options.task, po);
  if (const std::string e = po.validate(); !e.empty())
    throw InputError("planScenario: plan options (scenario task and overrides): " + e);
  static_cast<SchemeResult&>(sp) = runRegularScheme(options.scheme, regions.grid, sp.trays,
                                                    sp.start, sp.goal, *distance, po,
                                                    options.update_stops);
  return sp;
}

Plan withScenarioObjectIndices(const Plan& plan, const std::vector<TrayObjectMasks>& trays,
                               const std::vector<std::vector<int>>& object_index) {
  Plan out = plan;
  for (auto& stop : out.stops)
    for (std::size_t k = 0; k < stop.trays.size(); ++k) {
      std::size_t t = 0;
      while (t < trays.size() && trays[t].tray_id != stop.trays[k]) ++t;
      if (t == trays.size() || k >= stop.objects.size()) continue;
      for (int& j : stop.objects[k]) j = object_index.at(t).at(j);
    }
  return out;
}

std::vector<TrayMask> roundTrayMasks(const ScenarioPlan& plan, int round) {
  if (round < 0) throw InputError::field("roundTrayMasks", "round", ">= 0", std::to_string(round));
  std::vector<TrayMask> out;
  for (const auto& t : plan.trays) {
    std::vector<int> order = t.pick_order;
    if (order.empty())
      for (int j = 0; j < static_cast<int>(t.object_masks.size()); ++j) order.push_back(j);
    std::vector<int> objs;
    switch (plan.scheme) {
      case Scheme::kRegUpdateR:
        objs.assign(order.begin() + std::min<std::size_t>(round, order.size()), order.end());
        break;
      case Scheme::kRegUpdateT:
        if (round < static_cast<int>(order.size())) objs = {order[round]};
        break;
      default:
        objs = order;
    }
    if (objs.empty()) continue;
    grid::RegionMask m = t.object_masks.at(objs[0]);
    for (int j : objs) m &= t.object_masks.at(j);
    out.push_back({t.tray_id, m, t.yaw, objs});
  }
  return out;
}

double partitionRobustness(const grid::BaseGrid& grid, const std::vector<TrayMask>& masks,
                           const std::vector<std::vector<int>>& partition) {
  double sum = 0;
  int groups = 0;
  for (const auto& group : partition) {
    grid::RegionMask m(grid.size(), true);
    bool any = false;
    for (int id : group)
      for (const auto& t : masks)
        if (t.tray_id == id) {
          m &= t.mask;
          any = true;
        }
    if (!any) continue;
    const InscribedCircle c = inscribedCircle(grid, m);
    sum += c.found ? c.radius : 0.0;
    ++groups;
  }
  return groups ? sum / groups : 0.0;
}

std::vector<TrayMask> trayMasks(const region::RegionSet& regions) {
  std::vector<TrayMask> out;
  for (const auto& t : regions.trays) out.push_back({t.tray, t.mask, t.yaw, {}});
  return out;
}

}  // namespace baseplan::pipeline
