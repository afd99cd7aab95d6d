// compute_regions --scenario FILE --out DIR [--ik query|kdl] [--db FILE] [--grid-step 0.02]
// Computes every object's and tray's base region of a scenario and writes DIR/regions.json,
// DIR/regions.png (all trays) and DIR/objects_<tray>.png (per tray: how many objects each cell
// reaches). Progress on stderr; last, on stdout, one JSON line with cells, areas and seconds.
// Parsing and printing only; the work is in baseplan::region / scene / reach / ik.
#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "baseplan/common/error.h"
#include "baseplan/ik/kdl_ik_solver.h"
#include "baseplan/pipeline/scenario_plan.h"
#include "baseplan/pipeline/scenario_regions.h"
#include "baseplan/pipeline/region_spacing_sweep.h"
#include "baseplan/region/region_builder.h"
#include "baseplan/region/region_io.h"
#include "baseplan/scene/scenario_loader.h"

namespace bp = baseplan;

int main(int argc, char** argv) {
  CLI::App app{"Base regions (per object and per tray) of a scenario"};
  std::string scenario_path, out_dir, ik_name = "query_refined", db_path;
  double grid_step = 0.02, db_step = 0.6, db_xyz = 0.2, db_rpy = 0.5;
  int threads = 0;
  bool neighbourhood = false;
  bp::ik::KdlIkOptions kdl_options;
  kdl_options.max_attempts = 10;
  app.add_option("--scenario", scenario_path, "scenario YAML")->required();
  app.add_option("--out", out_dir, "output folder (created)")->required();
  app.add_option(
         "--ik", ik_name,
         "query (the database's IK query: the grasp's voxel), query_filtered (the voxel's "
         "neighbourhood, configurations within one voxel size of the grasp), query_refined (the "
         "voxel's and its near neighbours' configurations refined to the exact grasp, with "
         "continuation along grid rows) or kdl (KDL LMA solver)")
      ->check(CLI::IsMember({"query", "query_filtered", "query_refined", "kdl"}))
      ->capture_default_str();
  app.add_option("--db", db_path,
                 "reachability database file; without it a coarse one is built in memory "
                 "(--db-step, --db-xyz, --db-rpy)");
  app.add_option("--db-step", db_step, "joint step of the in-memory database [rad]")
      ->capture_default_str();
  app.add_option("--db-xyz", db_xyz, "voxel size of the in-memory database [m]")
      ->capture_default_str();
  app.add_option("--db-rpy", db_rpy, "voxel angle of the in-memory database [rad]")
      ->capture_default_str();
  app.add_option("--grid-step", grid_step, "base grid step [m]")->capture_default_str();
  app.add_flag("--neighbourhood", neighbourhood,
               "IK query: also the 3^6 - 1 neighbouring voxels of each grasp");
  app.add_option("--kdl-attempts", kdl_options.max_attempts, "KDL: LMA solves per grasp at most")
      ->capture_default_str();
  app.add_option("--threads", threads, "threads (0: all cores)")->capture_default_str();
  bool no_grow = false;
  app.add_flag("--no-grow", no_grow,
               "skip region growing (re-trying cells next to a region by continuation from their "
               "neighbours)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    const auto t0 = std::chrono::steady_clock::now();
    const bp::scene::Scenario scenario = bp::scene::loadScenario(scenario_path);
    // Robot, database, collision scene and IK: shared with plan_scenario (scenario_planning.h).
    bp::pipeline::DatabaseOptions db_options;
    db_options.path = db_path;
    db_options.joint_step = db_step;
    db_options.xyz_resolution = db_xyz;
    db_options.rpy_resolution = db_rpy;
    std::cerr << (db_path.empty()
                      ? "building an in-memory database (step " + std::to_string(db_step) + ")\n"
                      : "loading " + db_path + "\n");
    const bp::pipeline::PlanningResources resources =
        bp::pipeline::loadPlanningResources(scenario, db_options);
    const bp::pipeline::RegionIk region_ik = ik_name == "query" && neighbourhood
                                             ? bp::pipeline::RegionIk::kQueryNeighbourhood
                                             : bp::pipeline::parseRegionIk(ik_name);
    const bp::pipeline::ScenarioRegionContext context(
        scenario, resources, bp::pipeline::RegionIkOptions{region_ik, kdl_options.max_attempts});
    const bp::ik::IkSolver* ik = &context.ik();
    bp::region::RegionOptions options;
    options.grid_step = grid_step;
    options.threads = threads;
    options.grow = !no_grow;
    int last = -1;
    options.progress = [&](double f) {
      const int pct = static_cast<int>(100 * f);
      if (pct / 10 != last / 10) std::cerr << "regions: " << pct << "%\n";
      last = pct;
    };
    const bp::region::RegionSet regions = context.compute(options);

    std::filesystem::create_directories(out_dir);
    bp::region::writeRegionsJson(out_dir + "/regions.json", regions, scenario.name);
    bp::region::writeRegionsPng(out_dir + "/regions.png", regions, context.problem().trays);
    for (const auto& t : regions.trays) {
      bp::region::RegionImageOptions io;
      io.object_tray = t.tray;
      bp::region::writeRegionsPng(out_dir + "/objects_" + t.tray_id + ".png", regions,
                                  context.problem().trays, io);
    }
    if (regions.status != bp::region::RegionStatus::kOk)
      std::cerr << "warning: " << regions.message << "\n";

    nlohmann::json summary;
    summary["scenario"] = scenario.name;
    summary["ik"] = ik->name();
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
    return regions.status == bp::region::RegionStatus::kOk ? 0 : 3;
  } catch (const bp::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
