#include "baseplan/pipeline/plan_document.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "baseplan/common/error.h"
#include "baseplan/pipeline/experiments.h"
#include "baseplan/plan/plan_writer.h"

namespace baseplan::pipeline {

namespace {

using nlohmann::json;

json cellList(const grid::RegionMask& m) {
  json a = json::array();
  for (int i = 0; i < m.size(); ++i)
    if (m.test(i)) a.push_back(i);
  return a;
}

// Text that reads back as the same double, always with a '.' or an exponent so that YAML reads a
// float (ROS message fields are float64), e.g. 1.0 not 1.
std::string number(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  std::string s = buffer;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

}  // namespace

const char* toString(DroppedItem::Kind kind) {
  switch (kind) {
    case DroppedItem::Kind::kGraspGroups:
      return "grasp_groups";
    case DroppedItem::Kind::kUncoveredTray:
      return "uncovered_tray";
  }
  return "?";
}

std::vector<DroppedItem> droppedItems(const ScenarioPlan& plan,
                                      const std::vector<DroppedItem>& before_planning) {
  std::vector<DroppedItem> out = before_planning;
  for (const auto& r : plan.rounds) {
    if (plan.static_plan && r.round > 0) continue;  // the same plan again
    for (const auto& t : r.plan.trays)
      if (t.status != plan::TrayStatus::Status::kCovered) {
        DroppedItem d;
        d.kind = DroppedItem::Kind::kUncoveredTray;
        d.tray_index = t.tray_id;
        d.round = r.round;
        d.reason = std::string(plan::toString(t.status)) + (t.message.empty() ? "" : ": ") +
                   t.message;
        out.push_back(std::move(d));
      }
  }
  return out;
}

std::string planDocumentStatus(const ScenarioPlan& plan,
                               const std::vector<DroppedItem>& before_planning) {
  if (plan.status == plan::SchemeResult::Status::kNoPlan || plan.rounds.empty()) return "no_plan";
  if (plan.status == plan::SchemeResult::Status::kPartial ||
      !droppedItems(plan, before_planning).empty())
    return "partial";
  return "planned";
}

std::string planDocumentJson(const scene::Scenario& scenario, const region::RegionSet& regions,
                             const ScenarioPlan& sp, const PlanDocumentOptions& options,
                             int indent) {
  if (sp.rounds.empty())
    throw InputError::field("planDocumentJson", "plan.rounds", "at least one round", "none");
  auto trayId = [&](int t) {
    return t >= 0 && t < static_cast<int>(scenario.trays.size()) ? scenario.trays[t].id
                                                                  : std::to_string(t);
  };
  json out;
  out["format"] = "baseplan.plan";
  out["format_version"] = kPlanFormatVersion;
  out["tool"] = options.tool;
  out["scenario"] = scenario.name;
  out["frame_id"] = plan::kPlanFrameId;
  out["status"] = planDocumentStatus(sp, options.dropped);
  std::string message = sp.message;
  if (regions.status != region::RegionStatus::kOk)
    message += (message.empty() ? "" : "; ") + regions.message;
  out["message"] = message;
  const std::vector<DroppedItem> dropped = droppedItems(sp, options.dropped);
  out["dropped"] = json::array();
  for (const DroppedItem& d : dropped)
    out["dropped"].push_back({{"kind", toString(d.kind)},
                              {"tray_id", trayId(d.tray_index)},
                              {"tray_index", d.tray_index},
                              {"round", d.round},
                              {"count", d.kind == DroppedItem::Kind::kGraspGroups
                                            ? static_cast<int>(d.object_ids.size())
                                            : 1},
                              {"object_ids", d.object_ids},
                              {"reason", d.reason}});

  // One entry per scenario tray: served in round 0, or why not.
  const plan::Plan& first = sp.rounds[0].plan;
  const std::vector<int> targets = scenario.targetTrayIndices();
  out["trays"] = json::array();
  for (int t = 0; t < static_cast<int>(scenario.trays.size()); ++t) {
    const bool target = std::find(targets.begin(), targets.end(), t) != targets.end();
    bool served = false;
    for (const auto& s : first.stops)
      served = served || std::find(s.trays.begin(), s.trays.end(), t) != s.trays.end();
    std::string status = served ? "served" : target ? "no_objects" : "not_target";
    std::string reason = target ? "" : "not a target tray of the task";
    for (const auto& ts : first.trays)
      if (ts.tray_id == t && ts.status != plan::TrayStatus::Status::kCovered) {
        status = plan::toString(ts.status);
        reason = ts.message;
      }
    if (status == "no_objects") reason = "no target object in this tray";
    int groups = 0;
    for (const DroppedItem& d : options.dropped)
      if (d.kind == DroppedItem::Kind::kGraspGroups && d.tray_index == t)
        groups += static_cast<int>(d.object_ids.size());
    out["trays"].push_back({{"id", scenario.trays[t].id},
                            {"index", t},
                            {"target", target},
                            {"served", served},
                            {"status", status},
                            {"reason", reason},
                            {"dropped_grasp_groups", groups}});
  }

  out["scheme"] = options.scheme_label.empty() ? plan::toString(sp.scheme) : options.scheme_label;
  out["sigma"] = sp.sigma;
  out["ik"] = options.ik;
  out["distance"] = options.straight_line ? "straight_line" : "floor_map";
  out["static"] = sp.static_plan;
  out["average_robustness"] = sp.average_robustness;
  out["average_success"] = sp.average_success;
  out["average_plan_success"] = sp.average_plan_success;
  if (!sp.static_plan) {
    out["update_stops"] = plan::toString(sp.update_stops);
    if (sp.update_stops == plan::UpdateStops::kStaticCount) out["stop_budget"] = sp.stop_budget;
  }
  out["grid"] = {{"origin", {regions.grid.origin_x, regions.grid.origin_y}},
                 {"step", regions.grid.step},
                 {"nx", regions.grid.nx},
                 {"ny", regions.grid.ny}};
  json tray_masks = json::array();
  for (const auto& t : roundTrayMasks(sp, 0))
    tray_masks.push_back({{"tray", t.tray_id}, {"name", trayId(t.tray_id)}, {"cells", cellList(t.mask)}});
  out["round0_tray_masks"] = tray_masks;
  json rounds = json::array();
  for (const auto& r : sp.rounds) {
    if (sp.static_plan && r.round > 0) continue;
    const plan::Plan with_ids = withScenarioObjectIndices(r.plan, sp.trays, sp.object_index);
    rounds.push_back({{"round", r.round},
                      {"robustness", r.robustness},
                      {"success", r.success},
                      {"plan_success", r.plan_success},
                      {"plan", json::parse(planJsonWithIds(with_ids, scenario))}});
  }
  out["plan"] = rounds[0]["plan"];
  out["stops"] = rounds[0]["plan"]["stops"];
  out["route_length"] = first.route_length;
  out["rounds"] = rounds;
  return out.dump(indent);
}

std::string waypointsYaml(const scene::Scenario& scenario, const ScenarioPlan& plan, int round) {
  if (round < 0 || round >= static_cast<int>(plan.rounds.size()))
    throw InputError::field("waypointsYaml", "round",
                            "a round of the plan (0.." + std::to_string(plan.rounds.size()) + ")",
                            std::to_string(round));
  const plan::Plan& p = plan.rounds[round].plan;
  std::string y = "# baseplan waypoints: the stops of scenario \"" + scenario.name + "\", round " +
                  std::to_string(round + 1) + " of scheme " + plan::toString(plan.scheme) +
                  ", in route order\n# (nav2_msgs/action/FollowWaypoints goal; yaw = the base "
                  "heading at the stop's first tray)\n";
  if (p.stops.empty()) return y + "poses: []\n";
  y += "poses:\n";
  for (std::size_t k = 0; k < p.stops.size(); ++k) {
    const plan::PlanStop& s = p.stops[k];
    const double yaw = s.yaws.empty() ? 0.0 : s.yaws.front();
    std::string trays;
    for (int t : s.trays)
      trays += (trays.empty() ? "" : ", ") +
               (t >= 0 && t < static_cast<int>(scenario.trays.size()) ? scenario.trays[t].id
                                                                      : std::to_string(t));
    y += "  # stop " + std::to_string(k + 1) + ": " + trays + "\n";
    y += std::string("  - header: {frame_id: ") + plan::kPlanFrameId + "}\n";
    y += "    pose:\n";
    y += "      position: {x: " + number(s.position.x()) + ", y: " + number(s.position.y()) +
         ", z: 0.0}\n";
    y += "      orientation: {x: 0.0, y: 0.0, z: " + number(std::sin(yaw / 2)) +
         ", w: " + number(std::cos(yaw / 2)) + "}\n";
  }
  return y;
}

}  // namespace baseplan::pipeline
