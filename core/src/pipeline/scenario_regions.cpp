#include "baseplan/pipeline/scenario_regions.h"

#include <mutex>
#include <thread>
#include <unordered_map>

#include "baseplan/common/error.h"
#include "baseplan/common/pose.h"
#include "baseplan/ik/analytic_ik.h"

namespace baseplan::pipeline {

std::vector<region::TrayTask> trayTasks(const scene::Scenario& scenario,
                                        const std::vector<grasp::GraspSet>& grasps) {
  if (static_cast<int>(grasps.size()) != scenario.objectCount())
    throw InputError::field("trayTasks", "grasps",
                            "one GraspSet per object (" + std::to_string(scenario.objectCount()) +
                                ")",
                            std::to_string(grasps.size()));
  std::vector<region::TrayTask> tasks;
  for (int t = 0; t < static_cast<int>(scenario.trays.size()); ++t) {
    const scene::Tray& tray = scenario.trays[t];
    region::TrayTask task;
    task.id = tray.id;
    task.X_MapTray = tray.X_MapTray;
    task.footprint = tray.size.head<2>();
    task.base_yaw = tray.baseYaw();
    task.target_objects = tray.targetIndices();
    for (int o = 0; o < static_cast<int>(tray.objects.size()); ++o) {
      region::ObjectTask object;
      object.id = tray.objects[o].id;
      object.X_TrayObject = tray.objects[o].X_TrayObject;
      object.global_index = scenario.globalObjectIndex(t, o);
      object.grasps = grasps[object.global_index];
      task.objects.push_back(std::move(object));
    }
    tasks.push_back(std::move(task));
  }
  return tasks;
}

ScenarioRegionContext::ScenarioRegionContext(const scene::Scenario& scenario,
                                             const PlanningResources& resources,
                                             const RegionIkOptions& ik)
    : scenario_(scenario), resources_(resources), ik_options_(ik) {
  problem_.ik = makeRegionIk(resources_, ik);  // refuses resources without what the IK needs
  problem_.border_ik = makeRegionBorderIk(resources_, ik);
  problem_.border_scope = ik.border_scope;
  // Self collision is cached per database configuration id (none without a database).
  checker_ = scene::makeCollisionScene(resources_.model, scenario_,
                                       resources_.db ? resources_.db->jointGrid().size() : 0);
  problem_.checker = checker_;
  problem_.base_height = scenario_.robot.base_height;
  problem_.X_GraspTip = scenario_.robot.gripper.X_GraspTip();
  if (const auto* analytic = dynamic_cast<const ik::AnalyticIk*>(problem_.ik.get()))
    reach_radius_ = analytic->maxHorizontalReach();
  else
    reach_radius_ = resources_.db->maxHorizontalReach();
  problem_.trays = trayTasks(scenario_, scene::modelBasedGrasps(scenario_));
}

void ScenarioRegionContext::setGrasps(const std::vector<grasp::GraspSet>& grasps) {
  problem_.trays = trayTasks(scenario_, grasps);
}

region::RegionSet ScenarioRegionContext::compute(region::RegionOptions options) const {
  if (options.reach_radius <= 0) options.reach_radius = reach_radius_;
  return region::computeRegions(problem_, options);
}

plan::GraspablePredicate ScenarioRegionContext::graspablePredicate(
    const region::RegionSet* seeds) const {
  struct Scratches {
    std::mutex mutex;
    std::unordered_map<std::thread::id, std::unique_ptr<validity::CheckerScratch>> by_thread;
  };
  auto scratches = std::make_shared<Scratches>();
  const ScenarioRegionContext* self = this;
  // Seeds: the witness of the nearest cell of the object's region within this distance.
  constexpr double kSeedRadius = 0.5;  // [m]
  const auto seedFor = [seeds](const Eigen::Vector2d& p, int tray,
                               int object) -> const region::GraspWitness* {
    if (seeds == nullptr) return nullptr;
    const region::ObjectRegion* o = seeds->object(tray, object);
    return o != nullptr ? region::nearestWitness(*seeds, *o, p, kSeedRadius) : nullptr;
  };
  // The border solver's search (RegionProblem::border_ik) where the region builder ran it: at an
  // arrival whose grid cell is in the object's region or next to it. Farther out the builder
  // searched with problem.ik only, and so does this test (the finer search there would accept
  // arrivals the region does not hold, and it is the costly part of a failing test).
  auto without_border = std::make_shared<region::RegionProblem>(problem_);
  without_border->border_ik = nullptr;
  const auto problemAt = [self, seeds, without_border](const Eigen::Vector2d& p, int tray,
                                                       int object) -> const region::RegionProblem& {
    if (seeds == nullptr || !self->problem_.border_ik) return self->problem_;
    const region::ObjectRegion* o = seeds->object(tray, object);
    const int c = seeds->grid.cellAt(p);
    if (o == nullptr || c < 0) return *without_border;
    return o->mask.test(c) || grid::nextToMask(seeds->grid, o->mask, c) ? self->problem_
                                                                        : *without_border;
  };
  return [self, scratches, seedFor, problemAt](const Eigen::Vector2d& p, double yaw, int tray,
                                               int object) {
    validity::CheckerScratch* scratch = nullptr;
    {
      std::lock_guard<std::mutex> lock(scratches->mutex);
      auto& s = scratches->by_thread[std::this_thread::get_id()];
      if (!s) s = self->checker_->makeScratch();
      scratch = s.get();
    }
    const auto& sc = self->scenario_;
    if (tray < 0 || tray >= static_cast<int>(sc.trays.size()))
      throw InputError::field("graspablePredicate", "tray", "an index into Scenario::trays",
                              std::to_string(tray));
    const Eigen::Isometry3d X_MapBase = region::basePose(self->problem_, p.x(), p.y(), yaw);
    if (object >= 0)
      return region::objectGraspableAt(problemAt(p, tray, object), X_MapBase, tray, object,
                                       *scratch, nullptr, seedFor(p, tray, object));
    for (int j : sc.trays[tray].targetIndices())
      if (!region::objectGraspableAt(problemAt(p, tray, j), X_MapBase, tray, j, *scratch, nullptr,
                                     seedFor(p, tray, j)))
        return false;
    return true;
  };
}

}  // namespace baseplan::pipeline
