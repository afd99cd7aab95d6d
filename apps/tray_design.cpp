// tray_design --scenario FILE [--tray ID] [--db FILE] [--sigma 0.1] [--from 0.4 --to 1.2
//             --step 0.05] [--grid-step 0.02]
// The tray-layout sweep of paper section V-F with real regions: two neighbouring copies of one
// tray of the scenario (with its objects, on the scenario's furniture, every other tray removed)
// at each centre-to-centre spacing; both trays' base regions are recomputed at every spacing (each
// tray is an obstacle for the other), and the inscribed radius of their intersection is measured
// (pipeline/region_spacing_sweep.h). Prints a table on stderr and, last, one JSON line on stdout
// with the rows and the largest spacing whose radius (and every smaller spacing's) is >= sigma.
// Exit codes: cli/cli.h.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "baseplan/common/error.h"
#include "baseplan/pipeline/region_spacing_sweep.h"
#include "baseplan/scene/collision_scene.h"
#include "baseplan/scene/scenario_loader.h"
#include "cli/cli.h"

namespace bp = baseplan;
using nlohmann::json;

int main(int argc, char** argv) {
  CLI::App app{"Tray spacing sweep with recomputed base regions (paper section V-F)",
               "tray_design"};
  std::string scenario_path, tray_id, ik_name;
  double sigma = -1.0, from = 0.40, to = 1.20, step = 0.05, grid_step = 0.02;
  int threads = 0;
  bool quiet = false;
  bp::pipeline::DatabaseOptions db;
  app.add_option("--scenario", scenario_path, "scenario YAML (its tray, objects, furniture)")
      ->required();
  app.add_option("--tray", tray_id, "tray to copy (default: the middle target tray)");
  bp::cli::addDatabaseOptions(app, db);
  bp::cli::addRegionIkOption(app, ik_name);
  app.add_option("--sigma", sigma, "required inscribed radius [m]; default: the scenario's")
      ->check(bp::cli::finiteIn(0.0, 10.0, " m"));
  app.add_option("--from", from, "first spacing [m]")
      ->capture_default_str()
      ->check(bp::cli::positiveAtMost(100.0, " m"));
  app.add_option("--to", to, "last spacing [m]")
      ->capture_default_str()
      ->check(bp::cli::positiveAtMost(100.0, " m"));
  app.add_option("--step", step, "spacing step [m]")
      ->capture_default_str()
      ->check(bp::cli::finiteIn(0.001, 100.0, " m"));
  app.add_option("--grid-step", grid_step, "base grid step [m]")
      ->capture_default_str()
      ->check(bp::cli::finiteIn(0.001, 1.0, " m"));
  app.add_option("--threads", threads, "threads (0: all cores)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1024));
  bp::cli::addQuietFlag(app, quiet);
  bp::cli::setExample(app, "tray_design --scenario data/scenarios/paper_exp1.yaml --tray tray2 --from 0.5 --to 1.0 --step 0.1");
  return bp::cli::run(app, argc, argv, [&] {
    if (!(to >= from)) throw bp::cli::UsageError("need --from <= --to");
    if ((to - from) / step > 1000)
      throw bp::InputError::field("tray_design", "--step",
                                  "at most 1000 spacings from --from to --to",
                                  std::to_string((to - from) / step));
    const bp::scene::Scenario scenario = bp::scene::loadScenario(scenario_path);
    int tray = -1;
    if (tray_id.empty()) {
      const auto targets = scenario.targetTrayIndices();
      if (targets.empty()) throw bp::InputError("tray_design: the scenario has no tray");
      tray = targets[targets.size() / 2];
    } else {
      tray = scenario.trayIndex(tray_id);
      if (tray < 0)
        throw bp::InputError::field("tray_design", "--tray", "a tray id of the scenario", tray_id);
    }
    bp::pipeline::RegionSpacingSweepOptions o;
    o.sigma = sigma >= 0 ? sigma : scenario.sigma;
    for (int i = 0; from + i * step <= to + 1e-9; ++i) o.spacings.push_back(from + i * step);
    o.regions.grid_step = grid_step;
    o.regions.threads = threads;
    o.ik.method = bp::pipeline::parseRegionIk(ik_name);
    if (!quiet)
      std::cerr << "tray " << scenario.trays[tray].id << ", sigma " << o.sigma << " m, "
                << o.spacings.size() << " spacings\n";
    if (!quiet) db.notice = [](const std::string& line) { std::cerr << line << "\n"; };
    const auto model = bp::scene::loadScenarioRobot(scenario);
    bp::cli::useCachedDatabase(db, *model, quiet);
    db.needed = bp::pipeline::databaseNeeded(o.ik.method, db);
    const auto resources = bp::pipeline::loadPlanningResources(model, db);
    if (!quiet) std::cerr << bp::cli::databaseLine(resources, db, ik_name) << "\n";
    if (!quiet)
      std::fprintf(stderr, "%8s %10s %8s %8s %8s %9s\n", "spacing", "radius", "cells_a",
                   "cells_b", "both", "region_s");
    const auto result = bp::pipeline::sweepRegionSpacing(
        scenario, tray, resources, o, [quiet](const bp::pipeline::RegionSpacingRow& r) {
          if (!quiet)
            std::fprintf(stderr, "%8.3f %10.4f %8d %8d %8d %9.2f\n", r.spacing, r.radius,
                         r.cells_a, r.cells_b, r.cells_both, r.region_s);
        });
    json rows = json::array();
    for (const auto& r : result.rows)
      rows.push_back({{"spacing", r.spacing},
                      {"radius", r.radius},
                      {"cells_a", r.cells_a},
                      {"cells_b", r.cells_b},
                      {"cells_both", r.cells_both},
                      {"region_s", r.region_s},
                      {"status", bp::region::toString(r.status)}});
    if (!quiet)
      std::cerr << "largest spacing with radius >= " << o.sigma << ": " << result.largest_spacing
                << " m\n";
    json out{{"scenario", scenario.name},
             {"tray", scenario.trays[tray].id},
             {"sigma", o.sigma},
             {"grid_step", grid_step},
             {"largest_spacing", result.largest_spacing},
             {"rows", rows}};
    std::cout << out.dump() << std::endl;
    return bp::cli::kOk;
  });
}
