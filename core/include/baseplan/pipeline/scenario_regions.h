#pragma once
// Base regions of a scenario: the scenario's trays turned into the region module's plain tray tasks
// (region/tray_task.h), its collision scene (scene::CollisionScene, the injected checker) and the
// region IK (region_ik.h), kept together so that off-grid tests (Monte Carlo arrivals) can ask the
// same question as the grid after the regions are computed.
//
// Frames: Map (x forward, y left, z up). Units m, rad.

#include <memory>
#include <vector>

#include "baseplan/grasp/grasp_set.h"
#include "baseplan/pipeline/planning_resources.h"
#include "baseplan/pipeline/region_ik.h"
#include "baseplan/plan/execution_check.h"
#include "baseplan/region/region_builder.h"
#include "baseplan/scene/collision_scene.h"
#include "baseplan/scene/scene.h"

namespace baseplan::pipeline {

/// One TrayTask per tray of the scenario, in Scenario::trays order: pose, footprint, base yaw
/// (Tray::baseYaw), objects with their global index (Scenario::globalObjectIndex) and grasps
/// (`grasps[global index]`), targets (Tray::targetIndices). Throws InputError when `grasps` does
/// not hold one set per object.
std::vector<region::TrayTask> trayTasks(const scene::Scenario& scenario,
                                        const std::vector<grasp::GraspSet>& grasps);

/// A complete RegionProblem for one scenario (holds its own copy of the scenario; not copyable).
/// Thread-safe for concurrent compute() / graspablePredicate calls.
class ScenarioRegionContext {
 public:
  /// Model-based grasps (scene::modelBasedGrasps), the scenario's collision scene and the IK of
  /// `ik`. Throws InputError when the resources are incomplete or the options invalid.
  ScenarioRegionContext(const scene::Scenario& scenario, const PlanningResources& resources,
                        const RegionIkOptions& ik = {});
  ScenarioRegionContext(const ScenarioRegionContext&) = delete;
  ScenarioRegionContext& operator=(const ScenarioRegionContext&) = delete;

  const scene::Scenario& scenario() const { return scenario_; }
  const region::RegionProblem& problem() const { return problem_; }
  const scene::CollisionScene& checker() const { return *checker_; }
  const ik::IkSolver& ik() const { return *problem_.ik; }
  const PlanningResources& resources() const { return resources_; }
  /// The sampling radius: the analytic IK's reach bound (ik::AnalyticIk::maxHorizontalReach) with
  /// the analytic method, otherwise the database's horizontal reach [m].
  double reachRadius() const { return reach_radius_; }
  const RegionIkOptions& ikOptions() const { return ik_options_; }

  /// Replaces the model-based grasps with others, one GraspSet per global object index — e.g. the
  /// perceived grasp groups of random bins. Call before compute(). Throws InputError when the
  /// count does not match the scenario's objects.
  void setGrasps(const std::vector<grasp::GraspSet>& grasps);

  /// region::computeRegions(problem(), options) with options.reach_radius set to reachRadius()
  /// when it is 0. Throws InputError on invalid options.
  region::RegionSet compute(region::RegionOptions options) const;

  /// A GraspablePredicate for plan::checkExecution: tray_id = index into Scenario::trays,
  /// object_index = index into Tray::objects (-1: every target object of the tray), tested off-grid
  /// with region::objectGraspableAt at planarPose(x, y, yaw). Keeps one CheckerScratch per calling
  /// thread. The context must outlive the predicate. With `seeds` (regions computed with
  /// RegionOptions::keep_witnesses; must outlive the predicate too), each test first continues from
  /// the witness of the object's nearest region cell (within 0.5 m), as the grid itself does, and
  /// the border solver (RegionProblem::border_ik) is searched only where the region builder
  /// searched it: at arrivals whose cell is in the object's region or next to it (without seeds:
  /// everywhere; see region::objectGraspableAt).
  plan::GraspablePredicate graspablePredicate(const region::RegionSet* seeds = nullptr) const;

 private:
  scene::Scenario scenario_;
  PlanningResources resources_;
  std::shared_ptr<const scene::CollisionScene> checker_;
  region::RegionProblem problem_;
  double reach_radius_ = 0.0;
  RegionIkOptions ik_options_;
};

}  // namespace baseplan::pipeline
