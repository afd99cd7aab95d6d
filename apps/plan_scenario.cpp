// plan_scenario --scenario FILE --sigma 0.1 --scheme all|updateR|updateT --out DIR [--db FILE]
//               [--grid-step 0.02] [--monte-carlo N]
// Computes the base regions of the scenario's target trays, plans the sequence of base stops with
// the chosen update scheme (paper section VI) on the scenario's floor map, and writes DIR/plan.json
// and DIR/plan.png (top view of round 0: regions, the stops' intersections, inscribed circles,
// route). Progress on stderr; last, on stdout, one JSON line with the stage timings.
// Exit codes: 0 ok (also a partial plan, see plan.json), 2 bad usage, 3 bad input, 4 no plan.
// Parsing and printing only; the work is in baseplan::plan (scenario_planning.h) and region.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "baseplan/common/atomic_file.h"
#include "baseplan/common/error.h"
#include "baseplan/plan/execution_check.h"
#include "baseplan/plan/plan_writer.h"
#include "baseplan/pipeline/scenario_plan.h"
#include "baseplan/pipeline/scenario_regions.h"
#include "baseplan/pipeline/region_spacing_sweep.h"
#include "baseplan/scene/scenario_loader.h"

namespace bp = baseplan;
using nlohmann::json;

namespace {

json cellList(const bp::grid::RegionMask& m) {
  json a = json::array();
  for (int i = 0; i < m.size(); ++i)
    if (m.test(i)) a.push_back(i);
  return a;
}

// planToJson plus the scenario's tray and object ids beside the indices.
json planJson(const bp::plan::Plan& plan, const bp::scene::Scenario& sc) {
  json j = json::parse(bp::plan::planToJson(plan, -1));
  for (auto& stop : j["stops"]) {
    json ids = json::array(), oids = json::array();
    for (std::size_t k = 0; k < stop["trays"].size(); ++k) {
      const int t = stop["trays"][k].get<int>();
      ids.push_back(sc.trays.at(t).id);
      json o = json::array();
      for (const auto& idx : stop["objects"][k])
        o.push_back(sc.trays.at(t).objects.at(idx.get<int>()).id);
      oids.push_back(o);
    }
    stop["tray_ids"] = ids;
    stop["object_ids"] = oids;
  }
  for (auto& t : j["trays"]) t["name"] = sc.trays.at(t["id"].get<int>()).id;
  return j;
}

const char* statusName(bp::plan::SchemeResult::Status s) {
  switch (s) {
    case bp::plan::SchemeResult::Status::kOk:
      return "ok";
    case bp::plan::SchemeResult::Status::kPartial:
      return "partial";
    case bp::plan::SchemeResult::Status::kNoPlan:
      return "no_plan";
  }
  return "?";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Plan the base stops of a scenario (regions -> intersections -> stops -> route)"};
  std::string scenario_path, out_dir, scheme_name = "all", ik_name = "query_refined";
  std::string update_stops_name = "fewest";
  double sigma = -1.0, grid_step = 0.02;
  int monte_carlo = 0, threads = 0, repeat = 1;
  std::uint64_t seed = 1;
  bool straight = false, compare = false;
  bp::pipeline::DatabaseOptions db;
  app.add_option("--scenario", scenario_path, "scenario YAML")->required();
  app.add_option("--out", out_dir, "output folder (created)")->required();
  app.add_option("--sigma", sigma, "base positioning uncertainty [m]; default: the scenario's");
  app.add_option("--scheme", scheme_name, "all, updateR or updateT")
      ->check(CLI::IsMember({"all", "updateR", "updateT"}, CLI::ignore_case))
      ->capture_default_str();
  app.add_option(
         "--update-stops", update_stops_name,
         "updateR/updateT: fewest (re-plan each round for the fewest stops) or static (keep "
         "at most Reg/ALL's stop count, most robust cover)")
      ->check(CLI::IsMember({"fewest", "static"}, CLI::ignore_case))
      ->capture_default_str();
  app.add_option("--db", db.path,
                 "reachability database file; without it a coarse one is built in memory "
                 "(--db-step, --db-xyz, --db-rpy)");
  app.add_option("--db-step", db.joint_step, "in-memory database joint step [rad]")
      ->capture_default_str();
  app.add_option("--db-xyz", db.xyz_resolution, "in-memory voxel size [m]")->capture_default_str();
  app.add_option("--db-rpy", db.rpy_resolution, "in-memory voxel angle [rad]")
      ->capture_default_str();
  app.add_option("--ik", ik_name,
                 "query, query_neighbourhood, query_filtered, query_refined or kdl")
      ->check(CLI::IsMember(bp::pipeline::regionIkNames()))
      ->capture_default_str();
  app.add_option("--grid-step", grid_step, "base grid step [m]")->capture_default_str();
  app.add_option("--threads", threads, "region threads (0: all cores)")->capture_default_str();
  app.add_option("--monte-carlo", monte_carlo,
                 "trials of the execution check (0: none); off-grid grasp test at each arrival")
      ->capture_default_str();
  app.add_option("--repeat", repeat,
                 "plan this many times on the same regions and report each stage's median time")
      ->capture_default_str();
  app.add_option("--seed", seed, "Monte Carlo seed")->capture_default_str();
  app.add_flag("--straight-line", straight, "straight-line distances instead of the floor map");
  app.add_flag("--compare-schemes", compare,
               "also plan Reg/ALL, Reg/updateR and Reg/updateT on the same regions and report "
               "their average robustness (the paper's Table II)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  if (repeat < 1 || monte_carlo < 0 || grid_step <= 0 || (sigma < 0 && app.count("--sigma"))) {
    std::cerr << "error: --monte-carlo must be >= 0, --grid-step > 0, --sigma >= 0\n";
    return 2;
  }
  try {
    const auto t0 = std::chrono::steady_clock::now();
    const bp::scene::Scenario scenario = bp::scene::loadScenario(scenario_path);
    std::cerr << (db.path.empty() ? "building an in-memory database\n"
                                  : "loading " + db.path + "\n");
    const bp::pipeline::PlanningResources resources = bp::pipeline::loadPlanningResources(scenario, db);
    const bp::pipeline::ScenarioRegionContext ctx(
        scenario, resources, bp::pipeline::RegionIkOptions{bp::pipeline::parseRegionIk(ik_name)});
    bp::region::RegionOptions ro;
    ro.grid_step = grid_step;
    ro.threads = threads;
    ro.trays = scenario.targetTrayIndices();
    ro.keep_witnesses = monte_carlo > 0;  // seeds of the off-grid tests
    int last = -1;
    ro.progress = [&](double f) {
      const int pct = static_cast<int>(100 * f);
      if (pct / 10 != last / 10) std::cerr << "regions: " << pct << "%\n";
      last = pct;
    };
    const bp::region::RegionSet regions = ctx.compute(ro);
    std::cerr << "regions: " << regions.seconds << " s, " << regions.grid.nx << " x "
              << regions.grid.ny << " cells\n";
    if (regions.status != bp::region::RegionStatus::kOk)
      std::cerr << "warning: " << regions.message << "\n";

    bp::pipeline::ScenarioPlanOptions po;
    po.scheme = bp::plan::parseRegularScheme(scheme_name);
    po.update_stops = bp::plan::parseUpdateStops(update_stops_name);
    po.sigma = sigma;
    po.straight_line = straight;
    const bp::pipeline::ScenarioPlan sp = bp::pipeline::planScenario(scenario, regions, po);
    const bp::plan::SchemeResult& res = sp;
    std::cerr << "plan: " << statusName(res.status) << ", " << res.rounds.size()
              << " rounds, average robustness " << res.average_robustness << " m\n";

    json out;
    out["scenario"] = scenario.name;
    out["scheme"] = bp::plan::toString(res.scheme);
    out["sigma"] = sp.sigma;
    out["ik"] = ctx.ik().name();
    out["status"] = statusName(res.status);
    out["message"] = res.message;
    out["static"] = res.static_plan;
    out["average_robustness"] = res.average_robustness;
    if (!res.static_plan) {
      out["update_stops"] = bp::plan::toString(res.update_stops);
      if (res.update_stops == bp::plan::UpdateStops::kStaticCount)
        out["stop_budget"] = res.stop_budget;
    }
    out["distance"] = straight ? "straight_line" : "floor_map";
    out["grid"] = {{"origin", {regions.grid.origin_x, regions.grid.origin_y}},
                   {"step", regions.grid.step},
                   {"nx", regions.grid.nx},
                   {"ny", regions.grid.ny}};
    json tray_masks = json::array();
    for (const auto& t : bp::pipeline::roundTrayMasks(sp, 0))
      tray_masks.push_back({{"tray", t.tray_id},
                            {"name", scenario.trays.at(t.tray_id).id},
                            {"cells", cellList(t.mask)}});
    out["round0_tray_masks"] = tray_masks;
    std::vector<bp::plan::Plan> plans;  // with Tray::objects indices
    json rounds = json::array();
    for (const auto& r : res.rounds) {
      plans.push_back(bp::pipeline::withScenarioObjectIndices(r.plan, sp.trays, sp.object_index));
      if (res.static_plan && r.round > 0) continue;
      rounds.push_back({{"round", r.round},
                        {"robustness", r.robustness},
                        {"plan", planJson(plans.back(), scenario)}});
    }
    if (plans.empty()) throw bp::InputError("plan_scenario: the scheme produced no round");
    out["plan"] = rounds[0]["plan"];
    out["stops"] = rounds[0]["plan"]["stops"];
    out["route_length"] = res.rounds[0].plan.route_length;
    out["rounds"] = rounds;

    // Stage timings: per plan the largest over the rounds, and the totals; with --repeat, the
    // median over the repetitions of each.
    std::vector<std::array<double, 8>> reps;
    for (int k = 0; k < repeat; ++k) {
      const bp::pipeline::ScenarioPlan again =
          k == 0 ? bp::pipeline::ScenarioPlan{} : bp::pipeline::planScenario(scenario, regions, po);
      const bp::plan::SchemeResult& rr = k == 0 ? res : again;
      std::array<double, 8> a{};
      for (const auto& r : rr.rounds) {
        if (rr.static_plan && r.round > 0) continue;
        const auto& tm = r.plan.timings;
        const double v[4] = {tm.explore_s, tm.robust_s, tm.select_s, tm.route_s};
        for (int i = 0; i < 4; ++i) a[i] = std::max(a[i], v[i]), a[4 + i] += v[i];
      }
      reps.push_back(a);
    }
    std::array<double, 8> med{};
    for (int i = 0; i < 8; ++i) {
      std::vector<double> col;
      for (const auto& a : reps) col.push_back(a[i]);
      std::nth_element(col.begin(), col.begin() + col.size() / 2, col.end());
      med[i] = col[col.size() / 2];
    }
    const double t_explore = med[0], t_robust = med[1], t_select = med[2], t_route = med[3];
    const double s_explore = med[4], s_robust = med[5], s_select = med[6], s_route = med[7];

    if (monte_carlo > 0) {
      bp::plan::ExecutionCheckOptions eo;
      eo.sigma = sp.sigma;
      eo.trials = monte_carlo;
      eo.seed = seed;
      const auto pred = ctx.graspablePredicate(&regions);
      json mc = json::array();
      for (std::size_t r = 0; r < plans.size(); ++r) {
        if (res.static_plan && r > 0) continue;
        const auto tmc = std::chrono::steady_clock::now();
        const bp::plan::ExecutionCheck ec = bp::plan::checkExecution(plans[r], pred, eo);
        json stops = json::array();
        for (const auto& s : ec.stops)
          stops.push_back({{"success_centre", s.success_centre},
                           {"success_centroid", s.success_naive},
                           {"centre_ok_without_error", s.centre_ok_without_error},
                           {"centroid_ok_without_error", s.naive_ok_without_error}});
        const double secs =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - tmc).count();
        mc.push_back({{"round", r},
                      {"trials", ec.trials},
                      {"axis_std", ec.axis_std},
                      {"plan_success_centre", ec.plan_success_centre},
                      {"plan_success_centroid", ec.plan_success_naive},
                      {"stops", stops},
                      {"seconds", secs}});
        std::cerr << "monte carlo round " << r << ": " << mc.back().dump() << "\n";
      }
      out["monte_carlo"] = mc;
    }

    json comparison = json::object();
    if (compare) {
      // The stops of this run's round 0 as a fixed partition: every scheme's rounds measured on it.
      std::vector<std::vector<int>> partition;
      for (const auto& stop : res.rounds[0].plan.stops) partition.push_back(stop.trays);
      auto stopsPerRound = [](const bp::plan::SchemeResult& r) {
        json a = json::array();
        for (const auto& round : r.rounds) a.push_back(round.plan.stops.size());
        return a;
      };
      for (const char* name : {"all", "updateR", "updateT"}) {
        bp::pipeline::ScenarioPlanOptions co = po;
        co.scheme = bp::plan::parseRegularScheme(name);
        co.update_stops = bp::plan::UpdateStops::kFewest;
        const bp::pipeline::ScenarioPlan c = bp::pipeline::planScenario(scenario, regions, co);
        co.update_stops = bp::plan::UpdateStops::kStaticCount;
        const bp::pipeline::ScenarioPlan k = bp::pipeline::planScenario(scenario, regions, co);
        double fixed = 0;
        for (const auto& r : c.rounds)
          fixed += bp::pipeline::partitionRobustness(regions.grid, bp::pipeline::roundTrayMasks(c, r.round),
                                                 partition);
        if (!c.rounds.empty()) fixed /= c.rounds.size();
        comparison[bp::plan::toString(co.scheme)] = {
            {"average_robustness", c.average_robustness},
            {"stops_per_round", stopsPerRound(c)},
            {"status", statusName(c.status)},
            {"fixed_partition_robustness", fixed},
            {"static_count",
             {{"average_robustness", k.average_robustness},
              {"stop_budget", k.stop_budget},
              {"stops_per_round", stopsPerRound(k)},
              {"status", statusName(k.status)}}}};
      }
      std::cerr << "scheme comparison: " << comparison.dump() << "\n";
      out["scheme_comparison"] = comparison;
    }

    std::filesystem::create_directories(out_dir);
    bp::writeFileAtomic(out_dir + "/plan.json", out.dump(2) + "\n");
    bp::plan::writeTopViewPng(out_dir + "/plan.png", regions.grid, bp::pipeline::roundTrayMasks(sp, 0),
                              res.rounds[0].plan);
    std::cerr << "wrote " << out_dir << "/plan.json and plan.png\n";

    json timings;
    timings["scenario"] = scenario.name;
    timings["scheme"] = bp::plan::toString(res.scheme);
    timings["status"] = statusName(res.status);
    timings["stops"] = res.rounds[0].plan.stops.size();
    timings["route_length"] = res.rounds[0].plan.route_length;
    timings["average_robustness"] = res.average_robustness;
    timings["regions_s"] = regions.seconds;
    timings["explore_intersections_s"] = t_explore;
    timings["robust_positions_s"] = t_robust;
    timings["stop_selection_s"] = t_select;
    timings["shortest_path_s"] = t_route;
    timings["floor_map_s"] = sp.floor_s;
    timings["repeat"] = repeat;
    timings["planned_rounds"] = res.static_plan ? 1 : res.rounds.size();
    timings["total_over_rounds_s"] = {{"explore_intersections", s_explore},
                                      {"robust_positions", s_robust},
                                      {"stop_selection", s_select},
                                      {"shortest_path", s_route}};
    if (compare) timings["scheme_comparison"] = comparison;
    timings["seconds"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << timings.dump() << std::endl;
    return res.status == bp::plan::SchemeResult::Status::kNoPlan ? 4 : 0;
  } catch (const bp::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 3;
  }
}
