#pragma once
// From a scenario's computed regions to the plan of a regular-placement update scheme (ALL,
// updateR, updateT with the paper's pairing pick order), on the scenario's floor map.
//
// Frames: Map (x forward, y left, z up). Units m, rad.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "baseplan/pipeline/scenario_floor.h"
#include "baseplan/plan/floor_map.h"
#include "baseplan/plan/update_schemes.h"
#include "baseplan/region/region_builder.h"
#include "baseplan/scene/scene.h"

namespace baseplan::pipeline {

/// One TrayObjectMasks per computed tray of `regions` that is a target tray of the scenario, with
/// tray_id = the index into Scenario::trays and object_masks = the tray's target objects' masks in
/// TrayRegion::target_objects order. `object_index[t][j]` (when given) receives the Tray::objects
/// index of the j-th mask of tray t. Trays with no target objects are skipped.
std::vector<plan::TrayObjectMasks> trayObjectMasks(
    const scene::Scenario& scenario, const region::RegionSet& regions,
    std::vector<std::vector<int>>* object_index = nullptr);

/// The paper's pairing pick order (plan::pairingPickOrder) from the target objects' xy in their
/// trays.
std::vector<std::vector<int>> scenarioPairingOrder(
    const scene::Scenario& scenario, const std::vector<plan::TrayObjectMasks>& trays,
    const std::vector<std::vector<int>>& object_index);

/// Applies the fields set in `task` to `options`: rule, p_min, placement to options.intersections;
/// objective, plan_p_min, base_speed, stop_overhead, recovery_time to options.selection. Throws
/// InputError on an unknown rule, placement or objective name.
void applyPlanningTask(const scene::PlanningTask& task, plan::PlanOptions& options);

struct ScenarioPlanOptions {
  plan::Scheme scheme = plan::Scheme::kRegAll;                  ///< regular schemes only
  plan::UpdateStops update_stops = plan::UpdateStops::kFewest;  ///< updateR/updateT
  double sigma = -1.0;  ///< [m]; < 0: the scenario's sigma
  /// The planner's options: plan.intersections.sigma is overwritten by sigma, then the scenario's
  /// task (Scenario::task) and last `task` are applied (applyPlanningTask).
  plan::PlanOptions plan;
  scene::PlanningTask task;  ///< overrides of the scenario's task (e.g. command-line flags)
  ScenarioFloorOptions floor;
  bool straight_line = false;  ///< straight-line distances instead of the floor map

  std::string validate() const;
};

/// The scheme's result (plan::SchemeResult: status, rounds, robustness) and what it was planned on.
struct ScenarioPlan : plan::SchemeResult {
  std::vector<plan::TrayObjectMasks> trays;    ///< as planned (updateT: with its pick order)
  std::vector<std::vector<int>> object_index;  ///< mask j of trays[t] is Tray::objects[..[t][j]]
  std::shared_ptr<plan::FloorMap> floor;       ///< null with straight_line
  Eigen::Vector2d start{0, 0}, goal{0, 0};
  double sigma = 0.0;
  double floor_s = 0.0;  ///< building the floor map [s]
};

/// Throws InputError, naming the scenario's file, when the scenario has more target trays than one
/// plan can visit (plan::kMaxPlanTrays; with no target_trays every tray is a target). The tools
/// call it before the regions, so that such a task is refused before minutes of work.
void requirePlannableTargets(const scene::Scenario& scenario);

/// Plans the scheme on computed regions. Throws InputError on bad options, when the regions hold
/// no target tray, or when requirePlannableTargets refuses the scenario.
ScenarioPlan planScenario(const scene::Scenario& scenario, const region::RegionSet& regions,
                          const ScenarioPlanOptions& options = {});

/// The plan's stop objects translated to Tray::objects indices (Plan stops hold mask indices).
plan::Plan withScenarioObjectIndices(const plan::Plan& plan,
                                     const std::vector<plan::TrayObjectMasks>& trays,
                                     const std::vector<std::vector<int>>& object_index);

/// The tray masks that round `round` of the plan's scheme plans with (ALL: AND of every object;
/// updateR: AND of the objects still in the tray, pick_order[round..]; updateT: the round's target
/// object), each with its tray's base yaw and those objects (in-tray indices). A tray whose pick
/// order is exhausted by `round` is left out. Throws InputError for a negative round.
std::vector<plan::TrayMask> roundTrayMasks(const ScenarioPlan& plan, int round);

/// Mean over the groups of a fixed partition (tray ids per stop, e.g. Reg/ALL's stops) of the
/// inscribed radius of the AND of the groups' masks [m] (0 for an empty AND; groups whose trays
/// are all absent from `masks` are skipped). Measures how a scheme's masks widen the same stops,
/// independently of the stop selection (which may merge more trays into fewer, thinner stops).
double partitionRobustness(const grid::BaseGrid& grid, const std::vector<plan::TrayMask>& masks,
                           const std::vector<std::vector<int>>& partition);

/// The computed trays' masks (tray_id = Scenario::trays index, the base yaw, no objects).
std::vector<plan::TrayMask> trayMasks(const region::RegionSet& regions);

}  // namespace baseplan::pipeline
