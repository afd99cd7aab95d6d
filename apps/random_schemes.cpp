// random_schemes --scenario FILE --db FILE --out DIR [--levels 1,0.75,0.5,0.25] [--parts 20]
// The random-placement rows of the paper's Table II (Rand/ALL, Rand/updateR) on a scenario whose
// target trays are filled with random piles instead of their listed objects.
//
// Per fill level f (fractions of --parts parts per tray): record_session renders a synthetic
// session with every target tray a random bin (--captures overhead depth captures, each a new
// seeded pile of round(f * parts) parts), then the plan_session pipeline perceives it (AprilTag
// tray poses, graspability grasps united over the captures, grasp groups) and computes the bins'
// base regions (grasp groups reachable from no base position are left out of a bin's targets).
// The bins' regions of every level then feed plan::runRandomScheme: Rand/ALL plans once on the
// full level's regions; Rand/updateR plans round r of R (R = the scenario's objects per tray) on
// the level nearest the remaining fraction (update_schemes.h). Sessions are written to
// DIR/level_<percent>. Progress on stderr; last, on stdout, one JSON line with each scheme's
// average robustness, stops per round and the seconds spent per level.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "baseplan/common/error.h"
#include "baseplan/io/session.h"
#include "baseplan/session/session_plan.h"
#include "baseplan/perception/session_recorder.h"
#include "baseplan/plan/distance.h"
#include "baseplan/pipeline/scenario_plan.h"
#include "baseplan/pipeline/scenario_regions.h"
#include "baseplan/pipeline/region_spacing_sweep.h"
#include "baseplan/plan/update_schemes.h"
#include "baseplan/scene/scenario_loader.h"

namespace bp = baseplan;
using json = nlohmann::json;

namespace {

std::vector<double> parseLevels(const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    double v = 0;
    try {
      v = std::stod(item);
    } catch (const std::exception&) {
      throw bp::InputError::field("random_schemes", "--levels", "fractions in (0, 1]", text);
    }
    if (!(v > 0 && v <= 1))
      throw bp::InputError::field("random_schemes", "--levels", "fractions in (0, 1]", text);
    out.push_back(v);
  }
  if (out.empty() || out.front() != 1.0)
    throw bp::InputError::field("random_schemes", "--levels", "a list starting with 1", text);
  return out;
}

// The mask of `from` on grid `to` (cells matched by their centres; perceived tray poses differ by
// a fraction of a millimetre between levels, so the grids may be shifted by whole cells).
bp::grid::RegionMask onGrid(const bp::grid::RegionMask& mask, const bp::grid::BaseGrid& from,
                              const bp::grid::BaseGrid& to) {
  bp::grid::RegionMask out(to.size());
  for (int c = 0; c < from.size(); ++c) {
    if (!mask.test(c)) continue;
    const Eigen::Vector2d p = from.cellCentre(c);
    const long ix = std::lround((p.x() - to.origin_x) / to.step);
    const long iy = std::lround((p.y() - to.origin_y) / to.step);
    if (ix >= 0 && iy >= 0 && ix < to.nx && iy < to.ny)
      out.set(to.index(static_cast<int>(ix), static_cast<int>(iy)));
  }
  return out;
}

json schemeJson(const bp::plan::SchemeResult& r) {
  json stops = json::array(), robustness = json::array(), uncovered = json::array();
  for (const auto& round : r.rounds) {
    stops.push_back(round.plan.stops.size());
    robustness.push_back(round.robustness);
    json why = json::array();  // trays this round's plan leaves out, and why
    for (const auto& t : round.plan.trays)
      if (t.status != bp::plan::TrayStatus::Status::kCovered) why.push_back(t.message);
    uncovered.push_back(why);
  }
  return {{"average_robustness", r.average_robustness},
          {"message", r.message},
          {"stops_per_round", stops},
          {"robustness_per_round", robustness},
          {"uncovered_per_round", uncovered}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Rand/ALL and Rand/updateR (the paper's Table II) with random piles in the trays"};
  std::string scenario_path, db_path, out_dir, levels_text = "1,0.75,0.5,0.25",
                                               ik_name = "query_refined";
  int parts = 20, captures = 4, threads = 0;
  unsigned seed = 1;
  double sigma = -1, grid_step = 0.02;
  app.add_option("--scenario", scenario_path, "scenario YAML (its target trays become bins)")
      ->required();
  app.add_option("--db", db_path, "reachability database for the scenario's robot")->required();
  app.add_option("--out", out_dir, "folder for the recorded sessions (created)")->required();
  app.add_option("--levels", levels_text, "fill levels, fractions, the first 1")
      ->capture_default_str();
  app.add_option("--parts", parts, "parts in a full bin")->capture_default_str();
  app.add_option("--captures", captures, "depth captures per bin and level")->capture_default_str();
  app.add_option("--seed", seed, "seed of the piles and noise")->capture_default_str();
  app.add_option("--sigma", sigma, "base positioning uncertainty [m]; default: the scenario's");
  app.add_option("--grid-step", grid_step, "base grid step [m]")->capture_default_str();
  app.add_option("--ik", ik_name, "IK of the region test (see plan_session --ik)")
      ->check(CLI::IsMember(bp::pipeline::regionIkNames()))
      ->capture_default_str();
  app.add_option("--threads", threads, "threads (0: all cores)")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<double> levels = parseLevels(levels_text);
    if (parts < 1 || captures < 1)
      throw bp::InputError("random_schemes: --parts and --captures must be >= 1");
    const bp::scene::Scenario scenario = bp::scene::loadScenario(scenario_path);
    bp::pipeline::DatabaseOptions db;
    db.path = db_path;
    const bp::pipeline::PlanningResources resources = bp::pipeline::loadPlanningResources(scenario, db);
    const std::vector<int> targets = scenario.targetTrayIndices();
    int rounds = 0;
    bp::perception::SessionRecorderOptions record;
    record.captures = captures;
    record.seed = seed;
    record.overwrite = true;
    for (int t : targets) {
      record.random_trays.push_back(scenario.trays[t].id);
      rounds = std::max(rounds, static_cast<int>(scenario.trays[t].targetIndices().size()));
    }
    if (rounds == 0) throw bp::InputError("random_schemes: the target trays list no objects");

    std::vector<bp::region::RegionSet> level_regions;
    json level_json = json::array();
    for (double f : levels) {
      const auto tl = std::chrono::steady_clock::now();
      record.pile.part_count = std::max(1, static_cast<int>(std::lround(f * parts)));
      const std::string folder =
          (std::filesystem::path(out_dir) /
           ("level_" + std::to_string(static_cast<int>(std::lround(100 * f)))))
              .string();
      std::filesystem::create_directories(out_dir);
      const auto rec = bp::perception::recordSession(scenario, folder, record);
      const bp::io::Session session = bp::io::loadSession(folder + "/session.yaml");
      bp::session::SessionPlanOptions po;
      po.grid_step = grid_step;
      po.threads = threads;
      po.sigma = sigma;
      po.ik.method = bp::pipeline::parseRegionIk(ik_name);
      std::cerr << "level " << f << ": " << rec.pile_parts << " pile parts in " << rec.depth_frames
                << " captures; perception and regions…\n";
      bp::session::SessionPlan sp = bp::session::planSession(session, resources, po);
      if (sp.status == bp::session::SessionPlan::Status::kPerceptionFailed)
        throw bp::InputError("random_schemes: level " + std::to_string(f) + ": " + sp.message);
      json groups = json::array();
      for (const auto& t : sp.perception.trays) groups.push_back(t.targets);
      const double secs =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - tl).count();
      level_json.push_back({{"fill", f},
                            {"parts", rec.pile_parts},
                            {"grasp_groups", groups},
                            {"static_plan_robustness", sp.plan.average_robustness},
                            {"note", sp.message},
                            {"seconds", secs}});
      std::cerr << "level " << f << ": " << secs << " s; " << sp.message << "\n";
      level_regions.push_back(std::move(sp.regions));
    }

    // Random trays on the full level's grid.
    const bp::region::RegionSet& full = level_regions.front();
    std::vector<bp::plan::TrayLevelMasks> trays;
    for (const bp::region::TrayRegion& tr : full.trays) {
      bp::plan::TrayLevelMasks rt;
      rt.tray_id = tr.tray;
      rt.yaw = tr.yaw;
      rt.all_mask = tr.mask;
      rt.fill_levels = levels;
      rt.objects = rounds;
      for (const bp::region::RegionSet& rs : level_regions) {
        const bp::region::TrayRegion* same = nullptr;
        for (const auto& other : rs.trays)
          if (other.tray == tr.tray) same = &other;
        if (!same)
          throw bp::InputError("random_schemes: a level has no region for tray " + tr.tray_id);
        rt.level_masks.push_back(onGrid(same->mask, rs.grid, full.grid));
      }
      trays.push_back(std::move(rt));
    }
    const Eigen::Vector2d start = bp::pipeline::scenarioStart(scenario, full.grid);
    const Eigen::Vector2d goal = bp::pipeline::scenarioGoal(scenario, full.grid);
    const bp::plan::FloorMapDistance distance(
        bp::pipeline::scenarioFloorMap(scenario, full.grid, bp::pipeline::ScenarioFloorOptions{}));
    bp::plan::PlanOptions plan_options;
    plan_options.intersections.sigma = sigma >= 0 ? sigma : scenario.sigma;
    const bp::plan::SchemeResult all = bp::plan::runRandomScheme(
        bp::plan::Scheme::kRandAll, full.grid, trays, start, goal, distance, plan_options);
    const bp::plan::SchemeResult update = bp::plan::runRandomScheme(
        bp::plan::Scheme::kRandUpdateR, full.grid, trays, start, goal, distance, plan_options);
    const json out = {
        {"scenario", scenario.name},
        {"sigma", plan_options.intersections.sigma},
        {"levels", level_json},
        {"Rand/ALL", schemeJson(all)},
        {"Rand/updateR", schemeJson(update)},
        {"seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()}};
    std::cerr << "Rand/ALL average robustness " << all.average_robustness << " m, Rand/updateR "
              << update.average_robustness << " m\n";
    std::cout << out.dump() << std::endl;
    return 0;
  } catch (const bp::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 3;
  }
}
