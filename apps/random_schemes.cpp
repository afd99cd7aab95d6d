// random_schemes --scenario FILE --out DIR [--db FILE] [--levels 1,0.75,0.5,0.25] [--parts 20]
// The random-placement rows of the paper's Table II (Rand/ALL, Rand/updateR) on a scenario whose
// target trays are filled with random piles instead of their listed objects; the experiment is
// session::runFillLevelExperiment (session/fill_level_experiment.h). Sessions are written to
// DIR/level_<percent>. Progress on stderr; last, on stdout, one JSON line with each scheme's
// status (plan_session's rule: "partial" when grasp groups were dropped or a round leaves a tray
// uncovered, with the list), average robustness, stops per round and the seconds per level.
// Exit codes: cli/cli.h.
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "baseplan/common/error.h"
#include "baseplan/common/atomic_file.h"
#include "baseplan/scene/collision_scene.h"
#include "baseplan/scene/scenario_loader.h"
#include "baseplan/session/fill_level_experiment.h"
#include "cli/cli.h"

namespace bp = baseplan;
using json = nlohmann::json;

namespace {

json schemeRoundsJson(const bp::plan::SchemeResult& r) {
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

// A scheme's result with plan_session's status rule (session::schemeStatus) and what it plans
// without (the drops of the fill levels it uses).
json schemeJson(const bp::session::FillLevelExperiment& e, const bp::plan::SchemeResult& r,
                const bp::scene::Scenario& scenario) {
  json dropped = json::array();
  for (const auto& d : bp::session::schemeDrops(e, r)) {
    const int t = d.item.tray_index;
    dropped.push_back(
        {{"fill", d.fill},
         {"kind", bp::pipeline::toString(d.item.kind)},
         {"tray_id", t >= 0 && t < static_cast<int>(scenario.trays.size()) ? scenario.trays[t].id
                                                                           : std::string()},
         {"count", d.item.object_ids.size()},
         {"object_ids", d.item.object_ids},
         {"reason", d.item.reason}});
  }
  json out = schemeRoundsJson(r);
  out["status"] = bp::session::schemeStatus(e, r);
  out["dropped"] = dropped;
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Rand/ALL and Rand/updateR (the paper's Table II) with random piles in the trays",
               "random_schemes"};
  std::string scenario_path, out_dir, levels_text = "1,0.75,0.5,0.25", ik_name;
  bool quiet = false;
  bp::session::FillLevelOptions options;
  bp::pipeline::DatabaseOptions db;
  app.add_option("--scenario", scenario_path, "scenario YAML (its target trays become bins)")
      ->required();
  bp::cli::addDatabaseOptions(app, db);
  app.add_option("--out", out_dir,
                 "folder for the recorded sessions: new, empty or a previous result (replaced "
                 "atomically when done)")
      ->required();
  bp::cli::addForceFlag(app, options.force);
  app.add_option("--levels", levels_text, "fill levels, fractions, the first 1")
      ->capture_default_str();
  app.add_option("--parts", options.parts, "parts in a full bin")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  app.add_option("--captures", options.captures, "depth captures per bin and level")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  app.add_option("--seed", options.seed, "seed of the piles and noise")->capture_default_str();
  app.add_option("--sigma", options.sigma,
                 "base positioning uncertainty [m]; default: the scenario's")
      ->check(bp::cli::finiteIn(0.0, 10.0, " m"));
  app.add_option("--grid-step", options.grid_step, "base grid step [m]")
      ->capture_default_str()
      ->check(bp::cli::finiteIn(0.001, 1.0, " m"));
  bp::cli::addRegionIkOption(app, ik_name);
  app.add_option("--threads", options.threads, "threads (0: all cores)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1024));
  bp::cli::addQuietFlag(app, quiet);
  bp::cli::setExample(app, "random_schemes --scenario data/scenarios/paper_exp1.yaml --levels 1,0.5 --out /tmp/random");
  return bp::cli::run(app, argc, argv, [&] {
    const auto t0 = std::chrono::steady_clock::now();
    options.levels = bp::session::parseFillLevels(levels_text, "--levels");
    if (options.parts < 1 || options.captures < 1)
      throw bp::InputError("random_schemes: --parts and --captures must be >= 1");
    options.ik.method = bp::pipeline::parseRegionIk(ik_name);
    if (!quiet)
      options.progress = [](double f, const std::string& line) {
        std::cerr << "level " << f << ": " << line << "\n";
      };
    const bp::scene::Scenario scenario = bp::scene::loadScenario(scenario_path);
    // Checked before any work (the experiment checks it again).
    bp::cli::checkScenarioOutput(out_dir, scenario, db.path, "random_schemes", options.force);
    if (!quiet) db.notice = [](const std::string& line) { std::cerr << line << "\n"; };
    const auto model = bp::scene::loadScenarioRobot(scenario);
    bp::cli::useCachedDatabase(db, *model, quiet);
    db.needed = bp::pipeline::databaseNeeded(options.ik.method, db);
    const bp::pipeline::PlanningResources resources =
        bp::pipeline::loadPlanningResources(model, db);
    if (!quiet) std::cerr << bp::cli::databaseLine(resources, db, ik_name) << "\n";
    const bp::session::FillLevelExperiment e =
        bp::session::runFillLevelExperiment(scenario, resources, out_dir, options);
    json levels = json::array();
    for (const auto& l : e.levels) {
      json dropped = json::array();
      for (const auto& d : l.dropped) {
        const int t = d.tray_index;
        dropped.push_back(
            {{"kind", bp::pipeline::toString(d.kind)},
             {"tray_id", t >= 0 && t < static_cast<int>(scenario.trays.size())
                             ? scenario.trays[t].id
                             : std::string()},
             {"count", d.object_ids.size()},
             {"object_ids", d.object_ids}});
      }
      levels.push_back({{"fill", l.fill},
                        {"parts", l.parts},
                        {"grasp_groups", l.grasp_groups},
                        {"static_plan_robustness", l.static_plan_robustness},
                        {"note", l.note},
                        {"dropped", dropped},
                        {"seconds", l.seconds}});
    }
    const json out = {
        {"scenario", scenario.name},
        {"sigma", e.sigma},
        {"levels", levels},
        {"Rand/ALL", schemeJson(e, e.rand_all, scenario)},
        {"Rand/updateR", schemeJson(e, e.rand_update, scenario)},
        {"seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()}};
    if (!quiet)
      std::cerr << "Rand/ALL average robustness " << e.rand_all.average_robustness
                << " m, Rand/updateR " << e.rand_update.average_robustness << " m\n";
    std::cout << out.dump() << std::endl;
    return bp::cli::kOk;
  });
}
