#include "baseplan/session/fill_level_experiment.h"

#include "baseplan/common/atomic_file.h"
#include "baseplan/scene/scenario_loader.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "baseplan/common/error.h"
#include "baseplan/io/session.h"
#include "baseplan/perception/session_recorder.h"
#include "baseplan/pipeline/scenario_floor.h"
#include "baseplan/pipeline/scenario_plan.h"
#include "baseplan/plan/distance.h"
#include "baseplan/session/session_plan.h"

namespace baseplan::session {

std::vector<double> parseFillLevels(const std::string& text, const std::string& field) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    double v = 0;
    try {
      std::size_t used = 0;
      v = std::stod(item, &used);
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw InputError::field("fill levels", field, "fractions in (0, 1]", text);
    }
    if (!(v > 0 && v <= 1)) throw InputError::field("fill levels", field, "fractions in (0, 1]", text);
    out.push_back(v);
  }
  if (out.empty() || out.front() != 1.0)
    throw InputError::field("fill levels", field, "a list starting with 1", text);
  return out;
}

std::string FillLevelOptions::validate() const {
  if (levels.empty() || levels.front() != 1.0) return "levels: expected a list starting with 1";
  for (double f : levels)
    if (!(f > 0 && f <= 1)) return "levels: expected fractions in (0, 1]";
  if (parts < 1) return "parts: expected >= 1, got " + std::to_string(parts);
  if (captures < 1) return "captures: expected >= 1, got " + std::to_string(captures);
  if (!(grid_step > 0) || !std::isfinite(grid_step)) return "grid_step: expected > 0";
  if (threads < 0) return "threads: expected >= 0";
  if (std::isnan(sigma)) return "sigma: expected a number";
  return ik.validate();
}

std::vector<FillLevelDrop> schemeDrops(const FillLevelExperiment& e,
                                       const plan::SchemeResult& scheme) {
  std::vector<FillLevelDrop> out;
  const size_t levels = scheme.scheme == plan::Scheme::kRandAll
                            ? std::min<size_t>(1, e.levels.size())
                            : e.levels.size();
  for (size_t l = 0; l < levels; ++l)
    for (const pipeline::DroppedItem& d : e.levels[l].dropped) out.push_back({e.levels[l].fill, d});
  return out;
}

std::string schemeStatus(const FillLevelExperiment& e, const plan::SchemeResult& scheme) {
  if (scheme.status == plan::SchemeResult::Status::kNoPlan || scheme.rounds.empty())
    return "no_plan";
  if (scheme.status == plan::SchemeResult::Status::kPartial || !schemeDrops(e, scheme).empty())
    return "partial";
  return "planned";
}

FillLevelExperiment runFillLevelExperiment(const scene::Scenario& scenario,
                                           const pipeline::PlanningResources& resources,
                                           const std::string& out_dir,
                                           const FillLevelOptions& options) {
  if (const std::string why = options.validate(); !why.empty())
    throw InputError("runFillLevelExperiment: options." + why);
  pipeline::requirePlannableTargets(scenario);
  const std::vector<int> targets = scenario.targetTrayIndices();
  int rounds = 0;
  perception::SessionRecorderOptions record;
  record.captures = options.captures;
  record.seed = options.seed;
  record.overwrite = true;
  for (int t : targets) {
    record.random_trays.push_back(scenario.trays[t].id);
    rounds = std::max(rounds, static_cast<int>(scenario.trays[t].targetIndices().size()));
  }
  if (rounds == 0)
    throw InputError("runFillLevelExperiment: the target trays of " + scenario.name +
                     " list no objects");

  FillLevelExperiment out;
  out.sigma = options.sigma >= 0 ? options.sigma : scenario.sigma;
  std::vector<region::RegionSet> level_regions;
  OutputOptions output;
  output.force = options.force;
  output.inputs = scene::scenarioInputs(scenario);
  output.tool = "random_schemes";
  StagedFolder staged(out_dir, output);
  for (double f : options.levels) {
    const auto t0 = std::chrono::steady_clock::now();
    record.pile.part_count = std::max(1, static_cast<int>(std::lround(f * options.parts)));
    const std::string name = "level_" + std::to_string(static_cast<int>(std::lround(100 * f)));
    const std::string folder = (staged.path() / name).string();
    const auto rec = perception::recordSession(scenario, folder, record);
    const io::Session session = io::loadSession(folder + "/session.yaml");
    SessionPlanOptions po;
    po.grid_step = options.grid_step;
    po.threads = options.threads;
    po.sigma = options.sigma;
    po.ik = options.ik;
    SessionPlan sp = planSession(session, resources, po);
    if (sp.status == SessionPlan::Status::kPerceptionFailed)
      throw InputError("runFillLevelExperiment: level " + std::to_string(f) + ": " + sp.message);
    FillLevel level;
    level.fill = f;
    level.parts = rec.pile_parts;
    for (const auto& t : sp.perception.trays) level.grasp_groups.push_back(t.targets);
    level.static_plan_robustness = sp.plan.average_robustness;
    level.note = sp.message;
    level.dropped = sp.dropped;
    level.session_folder = (staged.target() / name).string();
    level.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (options.progress)
      options.progress(f, std::to_string(rec.pile_parts) + " pile parts in " +
                              std::to_string(rec.depth_frames) + " captures, " +
                              std::to_string(level.seconds) + " s; " + sp.message);
    out.levels.push_back(std::move(level));
    level_regions.push_back(std::move(sp.regions));
  }

  // Random trays on the full level's grid.
  const region::RegionSet& full = level_regions.front();
  std::vector<plan::TrayLevelMasks> trays;
  for (const region::TrayRegion& tr : full.trays) {
    plan::TrayLevelMasks rt;
    rt.tray_id = tr.tray;
    rt.yaw = tr.yaw;
    rt.all_mask = tr.mask;
    rt.fill_levels = options.levels;
    rt.objects = rounds;
    for (const region::RegionSet& rs : level_regions) {
      const region::TrayRegion* same = nullptr;
      for (const auto& other : rs.trays)
        if (other.tray == tr.tray) same = &other;
      if (!same)
        throw InputError("runFillLevelExperiment: a level has no region for tray " + tr.tray_id);
      rt.level_masks.push_back(grid::resampleMask(same->mask, rs.grid, full.grid));
    }
    trays.push_back(std::move(rt));
  }
  const Eigen::Vector2d start = pipeline::scenarioStart(scenario, full.grid);
  const Eigen::Vector2d goal = pipeline::scenarioGoal(scenario, full.grid);
  const plan::FloorMapDistance distance(
      pipeline::scenarioFloorMap(scenario, full.grid, pipeline::ScenarioFloorOptions{}));
  plan::PlanOptions plan_options;
  plan_options.intersections.sigma = out.sigma;
  out.rand_all = plan::runRandomScheme(plan::Scheme::kRandAll, full.grid, trays, start, goal,
                                       distance, plan_options);
  out.rand_update = plan::runRandomScheme(plan::Scheme::kRandUpdateR, full.grid, trays, start,
                                          goal, distance, plan_options);
  staged.commit();
  return out;
}

}  // namespace baseplan::session
