#include "baseplan/report/top_view_of.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "baseplan/common/error.h"
#include "baseplan/common/format.h"

namespace baseplan::report {
namespace {

double yawOf(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d R = X.linear();
  return std::atan2(R(1, 0), R(0, 0));
}

}  // namespace

std::vector<TopViewShape> scenarioShapes(const scene::Scenario& scenario) {
  std::vector<TopViewShape> out;
  for (const auto& t : scenario.tables) {
    TopViewShape s;
    s.label = t.id;
    s.kind = "table";
    s.centre = t.X_MapTable.translation().head<2>();
    s.half_extents = 0.5 * t.size;
    s.yaw = yawOf(t.X_MapTable);
    out.push_back(s);
  }
  for (const auto& sh : scenario.shelves) {
    TopViewShape s;
    s.label = sh.id;
    s.kind = "shelf";
    s.centre = sh.X_MapShelf.translation().head<2>();
    s.half_extents = 0.5 * sh.size.head<2>();
    s.yaw = yawOf(sh.X_MapShelf);
    out.push_back(s);
  }
  for (const auto& b : scenario.boxes) {
    TopViewShape s;
    s.label = b.id;
    s.kind = "box";
    s.centre = b.X_MapBox.translation().head<2>();
    const Eigen::Matrix3d R = b.X_MapBox.linear();
    if (std::abs(R(2, 2)) > 1 - 1e-9) {
      s.half_extents = 0.5 * b.size.head<2>();
      s.yaw = yawOf(b.X_MapBox);
    } else {  // tilted: the bounding rectangle of its footprint
      const Eigen::Vector3d h = 0.5 * b.size;
      s.half_extents = (R.cwiseAbs() * h).head<2>();
    }
    out.push_back(s);
  }
  for (const auto& c : scenario.cylinders) {
    TopViewShape s;
    s.label = c.id;
    s.kind = "cylinder";
    s.centre = c.X_MapCylinder.translation().head<2>();
    const Eigen::Matrix3d R = c.X_MapCylinder.linear();
    if (std::abs(R(2, 2)) > 1 - 1e-9) {
      s.radius = c.radius;
    } else {
      const Eigen::Vector3d h(c.radius, c.radius, 0.5 * c.length);
      s.half_extents = (R.cwiseAbs() * h).head<2>();
    }
    out.push_back(s);
  }
  return out;
}

TopView topViewOf(const scene::Scenario& scenario, const region::RegionSet& regions,
                  const pipeline::ScenarioPlan& plan, int round, const std::string& status) {
  if (round < 0 || round >= static_cast<int>(plan.rounds.size()))
    throw InputError::field("topViewOf", "round",
                            "a round of the plan (0.." + std::to_string(plan.rounds.size()) + ")",
                            std::to_string(round));
  const plan::Plan& p = plan.rounds[round].plan;
  TopView v;
  v.title = scenario.name.empty() ? std::string("baseplan") : scenario.name;
  const bool per_round = !plan.static_plan && plan.rounds.size() > 1;
  v.subtitle = std::string("scheme ") + plan::toString(plan.scheme) +
               (per_round ? ", round " + std::to_string(round + 1) + " of " +
                                std::to_string(plan.rounds.size())
                          : "") +
               ", sigma " + fixed(plan.sigma, 2) + " m, " + std::to_string(p.stops.size()) +
               (p.stops.size() == 1 ? " stop" : " stops") + ", route " + fixed(p.route_length, 2) +
               " m, status " + (status.empty() ? std::string(plan::toString(plan.status)) : status);
  v.grid = regions.grid;
  v.obstacles = scenarioShapes(scenario);
  const std::vector<plan::TrayMask> masks = pipeline::roundTrayMasks(plan, round);
  const std::vector<int> targets = scenario.targetTrayIndices();
  for (int t = 0; t < static_cast<int>(scenario.trays.size()); ++t) {
    const scene::Tray& tray = scenario.trays[t];
    TopViewTray vt;
    vt.id = tray.id;
    vt.X_MapTray = tray.X_MapTray;
    vt.footprint = tray.size.head<2>();
    vt.target = std::find(targets.begin(), targets.end(), t) != targets.end();
    for (const auto& m : masks)
      if (m.tray_id == t) vt.region = m.mask;
    for (const auto& status : p.trays)
      if (status.tray_id == t && status.status != plan::TrayStatus::Status::kCovered)
        vt.note = std::string("not served: ") + plan::toString(status.status);
    if (vt.target && vt.region.size() == 0 && vt.note.empty()) vt.note = "no objects this round";
    v.trays.push_back(std::move(vt));
  }
  for (const auto& s : p.stops) {
    TopViewStop vs;
    vs.position = s.position;
    vs.yaw = s.yaws.empty() ? 0.0 : s.yaws.front();
    vs.radius = s.inscribed_radius;
    for (int t : s.trays) vs.trays.push_back(scenario.trays.at(t).id);
    if (s.intersection >= 0 && s.intersection < static_cast<int>(p.intersections.intersections.size()))
      vs.intersection = p.intersections.intersections[s.intersection].mask;
    v.stops.push_back(std::move(vs));
  }
  v.has_start = v.has_goal = true;
  v.start = p.start;
  v.goal = p.goal;
  v.route = p.polyline;
  return v;
}

TopView trayRegionViewOf(const scene::Scenario& scenario, const region::RegionSet& regions,
                         const pipeline::ScenarioPlan& plan, int tray, int round) {
  if (tray < 0 || tray >= static_cast<int>(scenario.trays.size()))
    throw InputError::field("trayRegionViewOf", "tray",
                            "a tray index (0.." + std::to_string(scenario.trays.size()) + ")",
                            std::to_string(tray));
  TopView v = topViewOf(scenario, regions, plan, round);
  const std::string& id = scenario.trays[tray].id;
  v.title = scenario.name + ": base region of " + id;
  const double cells = v.trays[tray].region.size() ? v.trays[tray].region.count() : 0;
  v.subtitle = fixed(cells * regions.grid.step * regions.grid.step, 3) + " m2 (" +
               std::to_string(static_cast<long>(cells)) + " cells of " +
               fixed(regions.grid.step, 3) + " m) from which every target object of " + id +
               (plan.static_plan ? " is graspable"
                                  : " planned in round " + std::to_string(round + 1) +
                                        " is graspable");
  for (int t = 0; t < static_cast<int>(v.trays.size()); ++t)
    if (t != tray) v.trays[t].region = grid::RegionMask();
  v.stops.clear();
  v.route.clear();
  v.has_start = v.has_goal = false;
  return v;
}

}  // namespace baseplan::report
