#include "baseplan/plan/plan.h"

#include <chrono>
#include <cmath>
#include <map>

#include "baseplan/common/error.h"

namespace baseplan::plan {

namespace {
double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

std::string PlanOptions::validate() const {
  std::string e = intersections.validate();
  if (!e.empty()) return "intersections." + e;
  e = selection.validate();
  if (!e.empty()) return "selection." + e;
  return {};
}

double Plan::meanInscribedRadius() const {
  if (stops.empty()) return 0.0;
  double s = 0;
  for (const auto& st : stops) s += st.inscribed_radius;
  return s / stops.size();
}

double Plan::meanSuccess() const {
  if (stops.empty()) return 0.0;
  double s = 0;
  for (const auto& st : stops) s += st.p_success;
  return s / stops.size();
}

double Plan::objectiveValue() const {
  switch (objective) {
    case StopObjective::kShortestRoute:
      return route_length;
    case StopObjective::kMostRobust:
      return meanInscribedRadius();
    case StopObjective::kExpectedTime:
      return expected_time.total();
  }
  return 0.0;
}

const char* toString(Plan::Status s) {
  switch (s) {
    case Plan::Status::kOk:
      return "ok";
    case Plan::Status::kPartial:
      return "partial";
    case Plan::Status::kNoPlan:
      return "no_plan";
  }
  return "?";
}

const char* toString(TrayStatus::Status s) {
  switch (s) {
    case TrayStatus::Status::kCovered:
      return "covered";
    case TrayStatus::Status::kEmptyRegion:
      return "empty_region";
    case TrayStatus::Status::kThinRegion:
      return "thin_region";
    case TrayStatus::Status::kUnreachable:
      return "unreachable";
  }
  return "?";
}

Plan planSequence(const grid::BaseGrid& grid, const std::vector<TrayMask>& trays,
                  const Eigen::Vector2d& start_Map, const Eigen::Vector2d& goal_Map,
                  const DistanceModel& distance, const PlanOptions& options) {
  const std::string err = options.validate();
  if (!err.empty()) throw InputError("planSequence: options." + err);
  if (!start_Map.allFinite() || !goal_Map.allFinite())
    throw InputError::field("planSequence", "start/goal", "finite Map positions",
                            "a NaN or infinite value");
  for (size_t i = 0; i < trays.size(); ++i)
    if (!std::isfinite(trays[i].yaw))
      throw InputError::field("planSequence", "trays[" + std::to_string(i) + "].yaw",
                              "a finite angle [rad]", std::to_string(trays[i].yaw));
  Plan plan;
  plan.start = start_Map;
  plan.goal = goal_Map;
  plan.rule = options.intersections.rule;
  plan.placement = options.intersections.placement;
  plan.placement_margin = options.intersections.placement_margin;
  plan.objective = options.selection.objective;
  plan.sigma = options.intersections.sigma;
  plan.p_min = options.intersections.p_min;
  plan.plan_p_min = options.selection.plan_p_min;
  plan.time = options.selection.time;
  plan.max_covers = options.selection.cover.max_covers;
  plan.success = 1.0;

  std::map<int, int> index_of;  // tray id -> input index
  for (size_t i = 0; i < trays.size(); ++i) index_of[trays[i].tray_id] = static_cast<int>(i);
  plan.intersections = enumerateIntersections(grid, trays, options.intersections);
  plan.timings.explore_s = plan.intersections.explore_s;
  plan.timings.robust_s = plan.intersections.circles_s;
  plan.timings.success_s = plan.intersections.success_s;

  // Per-tray status from its own (first-order) region.
  std::vector<TrayStatus> status(trays.size());
  std::vector<int> targets;
  for (size_t i = 0; i < trays.size(); ++i) {
    status[i].tray_id = trays[i].tray_id;
    status[i].status = TrayStatus::Status::kEmptyRegion;
    status[i].message = "tray " + std::to_string(trays[i].tray_id) + ": base region is empty";
    targets.push_back(trays[i].tray_id);
  }
  StopCandidates cand;
  std::vector<int> cand_index;
  for (int k = 0; k < static_cast<int>(plan.intersections.intersections.size()); ++k) {
    const Intersection& x = plan.intersections.intersections[k];
    if (x.trays.size() == 1) {
      TrayStatus& s = status[index_of[x.trays[0]]];
      if (x.robust) {
        s.status = TrayStatus::Status::kCovered;
        s.message.clear();
      } else {
        s.status = TrayStatus::Status::kThinRegion;
        s.message =
            plan.rule == AcceptanceRule::kRadius
                ? "tray " + std::to_string(x.trays[0]) + ": base region's inscribed radius " +
                      std::to_string(x.inscribed_radius) +
                      " m is below sigma = " + std::to_string(plan.sigma) + " m"
                : "tray " + std::to_string(x.trays[0]) + ": base region refused by the " +
                      toString(plan.rule) + " rule: " + x.refusal;
      }
    }
    if (!x.robust) continue;
    cand.trays.push_back(x.trays);
    cand.positions.push_back(x.position);
    cand.radii.push_back(x.inscribed_radius);
    cand.p_success.push_back(x.p_position);
    cand_index.push_back(k);
  }

  const StopSelection sel =
      selectStops(cand, targets, start_Map, goal_Map, distance, options.selection);
  plan.timings.select_s = sel.cover_s;
  const auto t0 = std::chrono::steady_clock::now();
  plan.min_stops = sel.min_stops;
  plan.covers_evaluated = sel.covers_evaluated;
  plan.covers_truncated = sel.truncated;
  plan.plan_target_met = sel.target_met;

  if (sel.status == StopSelection::Status::kOk) {
    plan.route_exact = sel.route.exact;
    std::vector<Eigen::Vector2d> waypoints{start_Map};
    std::vector<double> ps;
    for (int c : sel.stops) {
      const Intersection& x = plan.intersections.intersections[cand_index[c]];
      PlanStop st;
      st.position = x.position;
      st.centre = x.centre;
      st.naive_position = x.naive_position;
      st.max_position = x.max_position;
      st.trays = x.trays;
      for (int id : x.trays) {
        st.yaws.push_back(trays[index_of[id]].yaw);
        st.objects.push_back(trays[index_of[id]].objects);
      }
      st.inscribed_radius = x.inscribed_radius;
      st.clearance = x.clearance;
      st.p_success = x.p_position;
      st.p_centre = x.p_centre;
      st.p_naive = x.p_naive;
      st.p_max = x.p_max;
      st.cell_count = x.cell_count;
      st.intersection = cand_index[c];
      ps.push_back(st.p_success);
      plan.success *= st.p_success;
      waypoints.push_back(st.position);
      plan.stops.push_back(std::move(st));
    }
    waypoints.push_back(goal_Map);
    for (size_t k = 1; k < waypoints.size(); ++k) {
      std::vector<Eigen::Vector2d> leg = distance.path(waypoints[k - 1], waypoints[k]);
      if (!plan.polyline.empty() && !leg.empty()) leg.erase(leg.begin());
      plan.polyline.insert(plan.polyline.end(), leg.begin(), leg.end());
    }
    // One number: the travelled polyline's length (equal to the selection's route length up to
    // rounding, since DistanceModel::path() has the length of matrix()'s entries).
    plan.route_length = 0;
    for (size_t k = 1; k < plan.polyline.size(); ++k)
      plan.route_length += (plan.polyline[k] - plan.polyline[k - 1]).norm();
    plan.expected_time = expectedTime(plan.route_length, ps, plan.time);
    if (!sel.target_met) plan.message = sel.message;
    if (sel.truncated)
      plan.message += std::string(plan.message.empty() ? "" : "; ") +
                      "the cover search stopped at max_covers = " +
                      std::to_string(plan.max_covers) +
                      " covers: the plan is the best among those seen, not necessarily optimal";
  } else if (sel.status == StopSelection::Status::kUnreachable) {
    for (auto& s : status)
      if (s.status == TrayStatus::Status::kCovered) {
        s.status = TrayStatus::Status::kUnreachable;
        s.message = "tray " + std::to_string(s.tray_id) + ": " + sel.message;
      }
  }
  plan.timings.route_s = sel.route_s + since(t0);
  plan.trays = std::move(status);

  int covered = 0;
  for (const auto& s : plan.trays) covered += s.status == TrayStatus::Status::kCovered;
  if (covered == 0) {
    plan.status = Plan::Status::kNoPlan;
    plan.message =
        trays.empty() ? "no target trays" : "no tray can be served (see trays[].message)";
    if (sel.status == StopSelection::Status::kUnreachable) plan.message = sel.message;
  } else if (covered < static_cast<int>(plan.trays.size())) {
    plan.status = Plan::Status::kPartial;
    plan.message = std::to_string(plan.trays.size() - covered) + " of " +
                   std::to_string(plan.trays.size()) +
                   " trays cannot be served (see trays[].message); the plan covers the rest" +
                   (plan.message.empty() ? "" : "; " + plan.message);
  }
  return plan;
}

}  // namespace baseplan::plan
