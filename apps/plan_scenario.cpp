// plan_scenario --scenario FILE --sigma 0.1 --scheme all|updateR|updateT --out DIR [--db FILE]
//               [--grid-step 0.02] [--monte-carlo N [--yaw-std RAD]] [--repeat N]
//               [--compare-schemes] [--rule radius|probability] [--p-min P] [--plan-p-min P]
//               [--placement inscribed_centre|max_probability]
//               [--objective fewest_stops|most_robust|expected_time] [--base-speed M_S]
//               [--stop-overhead S] [--recovery-time S] [--max-covers N]
// Computes the base regions of the scenario's target trays, plans the sequence of base stops with
// the chosen update scheme (paper section VI) on the scenario's floor map, and writes DIR/plan.json
// (pipeline/plan_document.h; schema docs/schema/plan.schema.json), DIR/waypoints.yaml (round 0's
// stops as a Nav2 FollowWaypoints goal), DIR/report.html (one self-contained page), DIR/regions/
// (each target tray's base region) and DIR/plan.png (top view of round 0: regions, the stops' intersections, inscribed circles,
// route), and DIR/timings.json (wall-clock times, kept out of plan.json so that identical inputs give
// identical plan.json). Progress on stderr; last, on stdout, one JSON line with the stage timings.
// Exit codes: cli/cli.h (0 also for a partial plan, see plan.json; 4 no plan).
// Parsing and printing only; the work is in baseplan::pipeline (scenario_plan.h, experiments.h).
#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "baseplan/common/atomic_file.h"
#include "baseplan/common/error.h"
#include "baseplan/pipeline/experiments.h"
#include "baseplan/pipeline/plan_document.h"
#include "baseplan/pipeline/region_cache.h"
#include "baseplan/pipeline/region_ik.h"
#include "baseplan/pipeline/scenario_plan.h"
#include "baseplan/pipeline/scenario_regions.h"
#include "baseplan/plan/plan_writer.h"
#include "baseplan/region/region_diagnosis.h"
#include "baseplan/report/plan_report.h"
#include "baseplan/scene/collision_scene.h"
#include "baseplan/scene/scenario_loader.h"
#include "cli/cli.h"

namespace bp = baseplan;
using nlohmann::json;

namespace {

json stopsPerRound(const bp::plan::SchemeResult& r) {
  json a = json::array();
  for (const auto& round : r.rounds) a.push_back(round.plan.stops.size());
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Plan the base stops of a scenario (regions -> intersections -> stops -> route)",
               "plan_scenario"};
  std::string scenario_path, out_dir, scheme_name = "all";
  std::string update_stops_name = "fewest";
  double sigma = -1.0, grid_step = 0.02, yaw_std = 0.0;
  int monte_carlo = 0, threads = 0, repeat = 1, max_covers = 0;
  bp::scene::PlanningTask task;
  std::uint64_t seed = 1;
  bool straight = false, compare = false, quiet = false, force = false;
  bp::pipeline::DatabaseOptions db;
  app.add_option("--scenario", scenario_path, "scenario YAML")->required();
  app.add_option("--out", out_dir,
                 "output folder: new, empty or a previous result (replaced atomically when done)")
      ->required();
  bp::cli::addForceFlag(app, force);
  app.add_option("--sigma", sigma, "base positioning uncertainty [m]; default: the scenario's")
      ->check(bp::cli::finiteIn(0.0, 10.0, " m"));
  app.add_option("--scheme", scheme_name, "all, updateR or updateT")
      ->check(CLI::IsMember({"all", "updateR", "updateT"}, CLI::ignore_case))
      ->capture_default_str();
  app.add_option(
         "--update-stops", update_stops_name,
         "updateR/updateT: fewest (re-plan each round for the fewest stops) or static (keep "
         "at most Reg/ALL's stop count, most robust cover)")
      ->check(CLI::IsMember({"fewest", "static"}, CLI::ignore_case))
      ->capture_default_str();
  bp::cli::addDatabaseOptions(app, db);
  bp::cli::RegionIkFlags region_flags;
  bp::cli::addRegionIkFlags(app, region_flags);
  app.add_option("--grid-step", grid_step, "base grid step [m]")
      ->capture_default_str()
      ->check(bp::cli::finiteIn(0.001, 1.0, " m"));
  app.add_option("--threads", threads, "region threads (0: all cores)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1024));
  app.add_option("--monte-carlo", monte_carlo,
                 "trials of the execution check (0: none); off-grid grasp test at each arrival")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000000));
  app.add_option("--repeat", repeat,
                 "plan this many times on the same regions and report each stage's median time")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  app.add_option("--seed", seed, "Monte Carlo seed")->capture_default_str();
  bool no_cache = false;
  bp::cli::addNoCacheFlag(app, no_cache);
  app.add_option("--yaw-std", yaw_std,
                 "Monte Carlo: standard deviation of the heading error at each arrival [rad]")
      ->capture_default_str()
      ->check(bp::cli::finiteIn(0.0, 3.2, " rad"));
  bp::cli::addPlanningTaskOptions(app, task);
  app.add_option("--max-covers", max_covers,
                 "bound of the cover search (covers collected or routed; default 100000); the "
                 "plan says when it was reached (cover_search.truncated)")
      ->check(CLI::Range(1, 1000000000));
  app.add_flag("--straight-line", straight, "straight-line distances instead of the floor map");
  app.add_flag("--compare-schemes", compare,
               "also plan Reg/ALL, Reg/updateR and Reg/updateT on the same regions and report "
               "their average robustness (the paper's Table II)");
  bp::cli::addQuietFlag(app, quiet);
  bp::cli::setExample(app, "plan_scenario --scenario data/scenarios/paper_exp1.yaml --scheme updateT --out /tmp/plan");
  return bp::cli::run(app, argc, argv, [&] {
    const auto t0 = std::chrono::steady_clock::now();
    auto log = [quiet](const std::string& line) {
      if (!quiet) std::cerr << line << "\n";
    };
    const bp::scene::Scenario scenario = bp::scene::loadScenario(scenario_path);
    bp::pipeline::requirePlannableTargets(scenario);
    const bp::OutputOptions output =
        bp::cli::checkScenarioOutput(out_dir, scenario, db.path, "plan_scenario", force);
    db.notice = log;
    // The IK in use, said on stderr (the analytic IK falls back to query_refined on an arm without
    // its structure).
    const auto model = bp::scene::loadScenarioRobot(scenario);
    const bp::pipeline::RegionIkChoice choice =
        bp::pipeline::chooseRegionIk(*model, bp::pipeline::parseRegionIk(region_flags.ik));
    log(choice.line);
    bp::cli::useCachedDatabase(db, *model, quiet);
    db.needed = bp::pipeline::databaseNeeded(choice.method, db);
    const bp::pipeline::PlanningResources resources =
        bp::pipeline::loadPlanningResources(model, db);
    log(bp::cli::databaseLine(resources, db, bp::pipeline::toString(choice.method)));
    bp::pipeline::RegionIkOptions region_ik;
    region_ik.method = choice.method;
    region_flags.applyTo(region_ik);
    const bp::pipeline::ScenarioRegionContext ctx(scenario, resources, region_ik);
    bp::region::RegionOptions ro;
    ro.grid_step = grid_step;
    ro.threads = threads;
    ro.trays = scenario.targetTrayIndices();
    ro.keep_witnesses = monte_carlo > 0;  // seeds of the off-grid tests
    ro.progress = bp::cli::percentProgress("regions", quiet);
    bp::pipeline::RegionCacheOptions cache;
    cache.enabled = !no_cache;
    bp::pipeline::RegionCacheReport cached;
    bp::region::RegionSet regions = bp::pipeline::computeRegionsCached(ctx, ro, cache, &cached);
    bp::cli::warnRegionCacheFailures("plan_scenario", cached);
    bp::region::explainEmptyRegions(ctx.problem(), regions);
    log("regions: " + std::to_string(regions.seconds) + " s, " + std::to_string(regions.grid.nx) +
        " x " + std::to_string(regions.grid.ny) + " cells");
    for (const std::string& line : bp::pipeline::regionCacheLog(cached)) log("regions: " + line);
    if (regions.status != bp::region::RegionStatus::kOk)
      std::cerr << "plan_scenario: warning: " << regions.message << "\n";

    bp::pipeline::ScenarioPlanOptions po;
    po.scheme = bp::plan::parseRegularScheme(scheme_name);
    po.update_stops = bp::plan::parseUpdateStops(update_stops_name);
    po.sigma = sigma;
    po.straight_line = straight;
    po.task = task;
    if (max_covers > 0) po.plan.selection.cover.max_covers = max_covers;
    const bp::pipeline::ScenarioPlan sp = bp::pipeline::planScenario(scenario, regions, po);
    if (sp.rounds.empty()) throw bp::InputError("plan_scenario: the scheme produced no round");
    log(std::string("plan: ") + bp::plan::toString(sp.status) + ", " +
        std::to_string(sp.rounds.size()) + " rounds, average robustness " +
        std::to_string(sp.average_robustness) + " m");

    bp::pipeline::PlanDocumentOptions doc;
    doc.tool = "plan_scenario";
    doc.ik = ctx.ik().name();
    doc.straight_line = straight;
    json out = json::parse(bp::pipeline::planDocumentJson(scenario, regions, sp, doc));

    const bp::pipeline::PlanStageTimings timing =
        bp::pipeline::medianStageTimings(sp, scenario, regions, po, repeat);

    json mc_seconds = json::array();
    if (monte_carlo > 0) {
      bp::plan::ExecutionCheckOptions eo;
      eo.sigma = sp.sigma;
      eo.trials = monte_carlo;
      eo.seed = seed;
      eo.yaw_std = yaw_std;
      json mc = json::array();
      for (const auto& e : bp::pipeline::checkScenarioPlanExecution(ctx, regions, sp, eo)) {
        // Beside each Monte Carlo fraction the model's P (success_probability.h, no yaw error).
        const bp::plan::Plan& planned = sp.rounds.at(e.round).plan;
        json stops = json::array();
        for (std::size_t k = 0; k < e.check.stops.size(); ++k) {
          const auto& s = e.check.stops[k];
          const auto& st = planned.stops.at(k);
          stops.push_back({{"success", s.success},
                           {"success_centre", s.success_centre},
                           {"success_centroid", s.success_naive},
                           {"success_max", s.success_max},
                           {"p_success", st.p_success},
                           {"p_inscribed_centre", st.p_centre},
                           {"p_centroid", st.p_naive},
                           {"p_max", st.p_max},
                           {"ok_without_error", s.ok_without_error},
                           {"centre_ok_without_error", s.centre_ok_without_error},
                           {"centroid_ok_without_error", s.naive_ok_without_error},
                           {"max_ok_without_error", s.max_ok_without_error}});
        }
        mc.push_back({{"round", e.round},
                      {"trials", e.check.trials},
                      {"axis_std", e.check.axis_std},
                      {"yaw_std", e.check.yaw_std},
                      {"plan_success", e.check.plan_success},
                      {"plan_success_centre", e.check.plan_success_centre},
                      {"plan_success_centroid", e.check.plan_success_naive},
                      {"plan_success_max", e.check.plan_success_max},
                      {"plan_p_success", planned.success},
                      {"stops", stops}});
        mc_seconds.push_back({{"round", e.round}, {"seconds", e.seconds}});
        log("monte carlo round " + std::to_string(e.round) + ": " + mc.back().dump());
      }
      out["monte_carlo"] = mc;
    }

    json comparison = json::object();
    if (compare) {
      // The stops of this run's round 0 as a fixed partition: every scheme's rounds measured on it.
      std::vector<std::vector<int>> partition;
      for (const auto& stop : sp.rounds[0].plan.stops) partition.push_back(stop.trays);
      for (const auto& c : bp::pipeline::compareRegularSchemes(scenario, regions, po, partition))
        comparison[bp::plan::toString(c.scheme)] = {
            {"average_robustness", c.fewest.average_robustness},
            {"average_success", c.fewest.average_success},
            {"average_plan_success", c.fewest.average_plan_success},
            {"stops_per_round", stopsPerRound(c.fewest)},
            {"status", bp::plan::toString(c.fewest.status)},
            {"fixed_partition_robustness", c.fixed_partition_robustness},
            {"static_count",
             {{"average_robustness", c.static_count.average_robustness},
              {"average_success", c.static_count.average_success},
              {"average_plan_success", c.static_count.average_plan_success},
              {"stop_budget", c.static_count.stop_budget},
              {"stops_per_round", stopsPerRound(c.static_count)},
              {"status", bp::plan::toString(c.static_count.status)}}}};
      log("scheme comparison: " + comparison.dump());
      out["scheme_comparison"] = comparison;
    }

    // plan.json holds no wall-clock time (identical inputs, identical bytes); timings.json does.
    bp::StagedFolder staged(out_dir, output);
    const std::string dir = staged.path().string();
    bp::writeFileAtomic(dir + "/plan.json", out.dump(2) + "\n");
    bp::writeFileAtomic(dir + "/waypoints.yaml", bp::pipeline::waypointsYaml(scenario, sp, 0));
    // The top views, each target tray's region and report.html (report/plan_report.h).
    bp::report::PlanReportInput report;
    report.title = "Base stops for scenario " + scenario.name;
    report.tool = "plan_scenario";
    report.status = out["status"].get<std::string>();
    report.message = sp.message;
    report.top_views = bp::report::planTopViews(scenario, regions, sp, report.status);
    report.regions = bp::report::planRegionImages(scenario, regions, sp);
    std::filesystem::create_directories(staged.path() / "regions");
    for (const auto* group : {&report.top_views, &report.regions})
      for (const bp::report::ReportImage& image : *group)
        bp::writeFileAtomic(dir + "/" + image.file, image.png);
    const int views = static_cast<int>(report.top_views.size());

    json timings;
    timings["scenario"] = scenario.name;
    timings["scheme"] = bp::plan::toString(sp.scheme);
    timings["status"] = out["status"];
    timings["stops"] = sp.rounds[0].plan.stops.size();
    timings["route_length"] = sp.rounds[0].plan.route_length;
    timings["average_robustness"] = sp.average_robustness;
    timings["average_success"] = sp.average_success;
    timings["plan_success"] = sp.rounds[0].plan.success;
    timings["expected_time_s"] = sp.rounds[0].plan.expected_time.total();
    timings["objective"] = bp::plan::toString(sp.rounds[0].plan.objective);
    timings["rule"] = bp::plan::toString(sp.rounds[0].plan.rule);
    timings["covers_truncated"] = sp.rounds[0].plan.covers_truncated;
    timings["regions_s"] = regions.seconds;
    timings["explore_intersections_s"] = timing.largest.explore_s;
    timings["robust_positions_s"] = timing.largest.robust_s;
    timings["success_probability_s"] = timing.largest.success_s;
    timings["stop_selection_s"] = timing.largest.select_s;
    timings["shortest_path_s"] = timing.largest.route_s;
    timings["planning_stages_s"] = timing.median_sum_s;
    timings["floor_map_s"] = sp.floor_s;
    timings["repeat"] = repeat;
    timings["planned_rounds"] = sp.static_plan ? 1 : sp.rounds.size();
    timings["total_over_rounds_s"] = {{"explore_intersections", timing.total.explore_s},
                                      {"robust_positions", timing.total.robust_s},
                                      {"success_probability", timing.total.success_s},
                                      {"stop_selection", timing.total.select_s},
                                      {"shortest_path", timing.total.route_s}};
    if (compare) timings["scheme_comparison"] = comparison;
    timings["seconds"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    json timings_file = timings;
    timings_file["scheme_stages_s"] = json::parse(bp::plan::schemeTimingsToJson(sp));
    if (monte_carlo > 0) timings_file["monte_carlo_s"] = mc_seconds;
    bp::writeFileAtomic((staged.path() / "timings.json").string(), timings_file.dump(2) + "\n");
    report.timings = {{"base regions", std::to_string(regions.seconds).substr(0, 5) + " s"},
                      {"floor map", std::to_string(sp.floor_s).substr(0, 5) + " s"},
                      {"planning stages (median of " + std::to_string(repeat) + ")",
                       std::to_string(timing.median_sum_s).substr(0, 6) + " s"}};
    bp::writeFileAtomic(dir + "/report.html", bp::report::planReportHtml(scenario, sp, report));
    staged.commit();
    log("wrote " + out_dir + "/plan.json, waypoints.yaml, timings.json, report.html, regions/ and " + std::to_string(views) +
        " top view(s)");
    std::cout << timings.dump() << std::endl;
    if (sp.status == bp::plan::SchemeResult::Status::kNoPlan) {  // said even with --quiet
      std::cerr << "plan_scenario: no feasible plan: "
                << (sp.message.empty() ? std::string("see plan.json") : sp.message) << "\n";
      return bp::cli::kNoPlan;
    }
    return bp::cli::kOk;
  });
}
