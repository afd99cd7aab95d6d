#include "baseplan/pipeline/planning_resources.h"

#include <chrono>
#include <cmath>
#include <filesystem>

#include "baseplan/common/error.h"
#include "baseplan/scene/collision_scene.h"

namespace baseplan::pipeline {

std::string DatabaseOptions::validate() const {
  const auto positive = [](double v) { return v > 0 && std::isfinite(v); };
  if (!positive(joint_step)) return "joint_step: expected > 0, got " + std::to_string(joint_step);
  if (!positive(xyz_resolution))
    return "xyz_resolution: expected > 0, got " + std::to_string(xyz_resolution);
  if (!positive(rpy_resolution))
    return "rpy_resolution: expected > 0, got " + std::to_string(rpy_resolution);
  if (threads < 0) return "threads: expected >= 0, got " + std::to_string(threads);
  return {};
}

PlanningResources loadPlanningResources(std::shared_ptr<const robot::RobotModel> model,
                                        const DatabaseOptions& options) {
  if (const std::string why = options.validate(); !why.empty())
    throw InputError("DatabaseOptions: " + why);
  if (!model) throw InputError("loadPlanningResources: expected a robot model, got null");
  const auto t0 = std::chrono::steady_clock::now();
  PlanningResources r;
  r.model = std::move(model);
  reach::DbBuildOptions build;
  build.joint_step = options.joint_step;
  build.voxels.xyz_resolution = options.xyz_resolution;
  build.voxels.rpy_resolution = options.rpy_resolution;
  build.threads = options.threads;
  build.progress = options.progress;
  const bool exists = !options.path.empty() && std::filesystem::exists(options.path);
  if (exists || (!options.path.empty() && !options.build_if_missing)) {
    if (options.notice) options.notice("loading the reachability database " + options.path);
    r.db = reach::ReachabilityDb::load(options.path, r.model);
  } else if (options.path.empty()) {
    if (options.notice)
      options.notice("building an in-memory reachability database (joint step " +
                     std::to_string(options.joint_step) + " rad)");
    r.db = reach::ReachabilityDb::build(r.model, build, &r.build);
    r.db_built = true;
  } else {
    if (options.notice)
      options.notice("building the reachability database (" + options.path +
                     " not found; it is saved there for the next runs)");
    r.db = reach::ReachabilityDb::build(r.model, build, &r.build);
    const std::filesystem::path folder = std::filesystem::path(options.path).parent_path();
    std::error_code ec;
    if (!folder.empty()) std::filesystem::create_directories(folder, ec);
    if (ec)
      throw InputError(options.path + ": cannot create the folder " + folder.string() + ": " +
                       ec.message());
    r.db->save(options.path);
    r.db_built = true;
  }
  r.db_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

PlanningResources loadPlanningResources(const scene::Scenario& scenario,
                                        const DatabaseOptions& options) {
  if (const std::string why = options.validate(); !why.empty())
    throw InputError("DatabaseOptions: " + why);
  return loadPlanningResources(scene::loadScenarioRobot(scenario), options);
}

}  // namespace baseplan::pipeline
