// compute_regions --scenario FILE --out DIR [--ik query_refined|…] [--db FILE] [--grid-step 0.02]
// Computes every object's and tray's base region of a scenario and writes DIR/regions.json,
// DIR/regions.png (all trays) and DIR/objects_<tray>.png (per tray: how many objects each cell
// reaches). Progress on stderr; last, on stdout, one JSON line with cells, areas and seconds.
// Exit codes: cli/cli.h (4 when an object or tray region is empty: the message names it).
// Parsing and printing only; the work is in baseplan::pipeline and baseplan::region.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "baseplan/common/atomic_file.h"
#include "baseplan/common/error.h"
#include "baseplan/pipeline/region_cache.h"
#include "baseplan/pipeline/region_ik.h"
#include "baseplan/pipeline/scenario_regions.h"
#include "baseplan/region/region_io.h"
#include "baseplan/region/region_diagnosis.h"
#include "baseplan/scene/collision_scene.h"
#include "baseplan/scene/scenario_loader.h"
#include "cli/cli.h"

namespace bp = baseplan;

int main(int argc, char** argv) {
  CLI::App app{"Base regions (per object and per tray) of a scenario", "compute_regions"};
  std::string scenario_path, out_dir;
  double grid_step = 0.02;
  int threads = 0, kdl_attempts = 10;
  bool neighbourhood = false, no_grow = false, quiet = false, no_cache = false, force = false;
  bp::pipeline::DatabaseOptions db;
  app.add_option("--scenario", scenario_path, "scenario YAML")->required();
  app.add_option("--out", out_dir,
                 "output folder: new, empty or a previous result (replaced atomically when done)")
      ->required();
  bp::cli::addForceFlag(app, force);
  bp::cli::RegionIkFlags region_flags;
  bp::cli::addRegionIkFlags(app, region_flags);
  bp::cli::addDatabaseOptions(app, db);
  app.add_option("--grid-step", grid_step, "base grid step [m]")
      ->capture_default_str()
      ->check(bp::cli::finiteIn(0.001, 1.0, " m"));
  app.add_flag("--neighbourhood", neighbourhood,
               "with --ik query: also the 3^6 - 1 neighbouring voxels of each grasp (the same as "
               "--ik query_neighbourhood)");
  app.add_option("--kdl-attempts", kdl_attempts, "KDL: LMA solves per grasp at most")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  app.add_option("--threads", threads, "threads (0: all cores)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1024));
  bp::cli::addNoCacheFlag(app, no_cache);
  app.add_flag("--no-grow", no_grow,
               "skip region growing (re-trying cells next to a region by continuation from their "
               "neighbours)");
  bp::cli::addQuietFlag(app, quiet);
  bp::cli::setExample(app, "compute_regions --scenario data/scenarios/paper_exp1.yaml --out /tmp/regions");
  return bp::cli::run(app, argc, argv, [&] {
    const auto t0 = std::chrono::steady_clock::now();
    const bp::scene::Scenario scenario = bp::scene::loadScenario(scenario_path);
    const bp::OutputOptions output =
        bp::cli::checkScenarioOutput(out_dir, scenario, db.path, "compute_regions", force);
    if (!quiet)
      db.notice = [](const std::string& line) { std::cerr << line << "\n"; };
    bp::pipeline::RegionIkOptions ik;
    // The IK in use, said on stderr (the analytic IK falls back to query_refined on an arm without
    // its structure).
    const auto model = bp::scene::loadScenarioRobot(scenario);
    const bp::pipeline::RegionIkChoice choice =
        bp::pipeline::chooseRegionIk(*model, region_flags.ik == "query" && neighbourhood
                                                 ? bp::pipeline::RegionIk::kQueryNeighbourhood
                                                 : bp::pipeline::parseRegionIk(region_flags.ik));
    if (!quiet) std::cerr << choice.line << "\n";
    ik.method = choice.method;
    bp::cli::useCachedDatabase(db, *model, quiet);
    db.needed = bp::pipeline::databaseNeeded(ik.method, db);
    const bp::pipeline::PlanningResources resources =
        bp::pipeline::loadPlanningResources(model, db);
    if (!quiet)
      std::cerr << bp::cli::databaseLine(resources, db, bp::pipeline::toString(ik.method)) << "\n";
    ik.kdl_attempts = kdl_attempts;
    region_flags.applyTo(ik);
    const bp::pipeline::ScenarioRegionContext context(scenario, resources, ik);
    bp::region::RegionOptions options;
    options.grid_step = grid_step;
    options.threads = threads;
    options.grow = !no_grow;
    options.progress = bp::cli::percentProgress("regions", quiet);
    bp::pipeline::RegionCacheOptions cache;
    cache.enabled = !no_cache;
    bp::pipeline::RegionCacheReport cached;
    bp::region::RegionSet regions =
        bp::pipeline::computeRegionsCached(context, options, cache, &cached);
    bp::cli::warnRegionCacheFailures("compute_regions", cached);
    bp::region::explainEmptyRegions(context.problem(), regions);
    if (!quiet) {
      std::cerr << "regions: " << regions.seconds << " s\n";
      for (const std::string& line : bp::pipeline::regionCacheLog(cached))
        std::cerr << "regions: " << line << "\n";
    }

    bp::StagedFolder staged(out_dir, output);
    const std::string dir = staged.path().string();
    const auto& trays = context.problem().trays;
    bp::region::writeRegionsJson(dir + "/regions.json", regions, scenario.name);
    bp::region::writeRegionsPng(dir + "/regions.png", regions, trays);
    for (const auto& t : regions.trays) {
      bp::region::RegionImageOptions io;
      io.object_tray = t.tray;
      bp::region::writeRegionsPng(dir + "/objects_" + t.tray_id + ".png", regions, trays, io);
    }
    staged.commit();
    if (regions.status != bp::region::RegionStatus::kOk)
      std::cerr << "compute_regions: warning: " << regions.message << "\n";

    nlohmann::json summary;
    summary["scenario"] = scenario.name;
    summary["ik"] = context.ik().name();
    summary["status"] = bp::region::toString(regions.status);
    summary["message"] = regions.message;
    summary["grid_cells"] = regions.grid.size();
    summary["cells_sampled"] = regions.counts.cells;
    summary["candidates"] = regions.counts.candidates;
    nlohmann::json areas = nlohmann::json::object();
    for (const auto& t : regions.trays) areas[t.tray_id] = regions.area(t.mask);
    summary["tray_area_m2"] = areas;
    summary["region_seconds"] = regions.seconds;
    summary["threads"] = regions.threads;
    summary["seconds"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << summary.dump() << std::endl;
    return regions.status == bp::region::RegionStatus::kOk ? bp::cli::kOk : bp::cli::kNoPlan;
  });
}
