#pragma once
// plan.json: the one plan document every tool writes (plan_scenario, plan_session, the Python
// bindings' session writer), and the navigation waypoint file written beside it.
//
// Layout, format_version 1 (the versioned schema: docs/schema/plan.schema.json; units m, rad):
//   {"format": "baseplan.plan", "format_version": 1, "tool", "scenario", "frame_id": "map",
//    "status": "planned" | "partial" | "no_plan", "message",
//    "dropped": [{"kind": "grasp_groups" | "uncovered_tray", "tray_id", "tray_index", "round"
//                 (-1: before planning), "count", "object_ids", "reason"}...],
//    "trays": [{"id", "index", "target", "served", "status": "served" | "not_target" |
//               "empty_region" | "thin_region" | "unreachable" | "no_objects", "reason",
//               "dropped_grasp_groups"}...],       one per scenario tray, scenario order
//    "scheme": "Reg/ALL" | "Reg/updateR" | "Reg/updateT" | "Rand/ALL" (PlanDocumentOptions),
//    "sigma", "ik", "distance", "static", "average_robustness", "average_success",
//    "average_plan_success", ["update_stops", "stop_budget"],
//    "grid": {"origin": [x, y], "step", "nx", "ny"},
//    "round0_tray_masks": [{"tray" (index), "name" (id), "cells": [cell index...]}...],
//    "stops": round 0's stops, "route_length": round 0's, "plan": round 0's plan,
//    "rounds": [{"round", "robustness", "success", "plan_success", "plan"}...]   (static schemes:
//              round 0 only)}
// "plan" objects are plan/plan_writer.h's layout with, per stop, "tray_ids" and "object_ids"
// (the scenario's ids) beside "trays" and "objects" (indices into Scenario::trays and
// Tray::objects), and per tray status a "name". "status" is "partial" whenever something a user
// asked for is not served: a grasp group dropped, a target tray uncovered in some round.
// "message" is the plan's, followed by the regions' when they are not ok (an object no base
// position reaches, with region::explainEmptyRegions's "why", or an empty tray region).
//
// Waypoints (waypoints.yaml): round 0's stops in route order as the goal of a Nav2
// FollowWaypoints action (nav2_msgs/action/FollowWaypoints: geometry_msgs/PoseStamped[] poses),
// e.g. `ros2 action send_goal /follow_waypoints nav2_msgs/action/FollowWaypoints "$(cat
// waypoints.yaml)"`:
//   poses:
//     - header: {frame_id: map}
//       pose: {position: {x, y, z: 0.0}, orientation: {x: 0.0, y: 0.0, z: sin(yaw/2), w: cos(yaw/2)}}

#include <string>
#include <vector>

#include "baseplan/pipeline/scenario_plan.h"
#include "baseplan/region/region_builder.h"
#include "baseplan/scene/scene.h"

namespace baseplan::pipeline {

inline constexpr int kPlanFormatVersion = 1;

/// Something the user asked for that the plan does not serve.
struct DroppedItem {
  enum class Kind { kGraspGroups, kUncoveredTray };
  Kind kind = Kind::kUncoveredTray;
  int tray_index = -1;  ///< into Scenario::trays
  int round = -1;       ///< the scheme round (kUncoveredTray); -1: before planning
  std::vector<std::string> object_ids;  ///< the dropped grasp groups (kGraspGroups)
  std::string reason;
};

const char* toString(DroppedItem::Kind kind);

struct PlanDocumentOptions {
  std::string tool = "baseplan";  ///< the writing tool's name
  std::string ik;                 ///< the region IK's name ("" : not stated)
  bool straight_line = false;     ///< the plan used straight-line distances
  /// "scheme" as the paper names it when the plan's own scheme does not say it: a session of
  /// random bins only plans with Reg/ALL over grasp groups, which is the paper's "Rand/ALL"
  /// (session/session_plan.h, schemeLabel). "" : plan::toString(plan.scheme).
  std::string scheme_label;
  /// Dropped before planning (e.g. unreachable grasp groups of random bins); the uncovered trays
  /// of every round are added by planDocumentJson itself.
  std::vector<DroppedItem> dropped;
};

/// Everything not served: options.dropped, then every round's target trays the plan does not
/// cover (static schemes: round 0 only), in round and tray order.
std::vector<DroppedItem> droppedItems(const ScenarioPlan& plan,
                                      const std::vector<DroppedItem>& before_planning);

/// "no_plan" when the scheme found none, "partial" when something is dropped (droppedItems) or the
/// scheme is partial, else "planned".
std::string planDocumentStatus(const ScenarioPlan& plan,
                               const std::vector<DroppedItem>& before_planning);

/// plan.json (layout above) of `plan`, planned on `regions` of `scenario`; one line when
/// indent < 0. Throws InputError when the plan holds no round.
std::string planDocumentJson(const scene::Scenario& scenario, const region::RegionSet& regions,
                             const ScenarioPlan& plan, const PlanDocumentOptions& options,
                             int indent = 2);

/// waypoints.yaml (layout above) of round `round`'s stops. Throws InputError for a round the
/// plan does not have.
std::string waypointsYaml(const scene::Scenario& scenario, const ScenarioPlan& plan,
                          int round = 0);

}  // namespace baseplan::pipeline
