// plan_session: plans the stops for a recorded session (tag images, depth frames, scene):
// perception per tray, base regions, the plan with the session's scheme. Writes plan.json
// (docs/schema/plan.schema.json), waypoints.yaml, plan.png, regions/, perception overlays and
// report.html into --out; prints progress and a summary table on stderr and, on stdout, one JSON
// line. Exit codes: cli/cli.h (0 also for a partial plan, see plan.json "dropped"; 4: no feasible
// plan, with the reason).
// Parsing and printing only; the work is in baseplan::session (session_plan.h).

#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "baseplan/common/atomic_file.h"
#include "baseplan/common/error.h"
#include "baseplan/io/session.h"
#include "baseplan/perception/library_messages.h"
#include "baseplan/pipeline/region_ik.h"
#include "baseplan/scene/collision_scene.h"
#include "baseplan/session/session_plan.h"
#include "cli/cli.h"

namespace bp = baseplan;

int main(int argc, char** argv) {
  CLI::App app{
      "Plans a sequence of base positions for a recorded session: localises every tray from its "
      "AprilTag images, fits boxes (regular trays) or finds grasps (random bins) in its depth "
      "frames, computes the base regions and plans the fewest, most robust stops and the shortest "
      "route.",
      "plan_session"};
  std::string session_path, out_dir, db_path;
  bool ground_truth = false, quiet = false, force = false, no_cache = false;
  double grid_step = 0.02, sigma = -1.0;
  int threads = 0;
  bp::scene::PlanningTask task;
  app.add_option("session", session_path, "session folder (with session.yaml) or its YAML file")
      ->required();
  app.add_option("--out", out_dir,
                 "output folder: new, empty or a previous result (replaced atomically when done)")
      ->required();
  bp::cli::addForceFlag(app, force);
  app.add_option(
      "--db", db_path,
      "reachability database file (default: the session's; built and cached when missing). A "
      "database named here or in the session is loaded and checked whatever --ik; the default "
      "cache file only when --ik needs one");
  app.add_option("--grid-step", grid_step, "base grid step [m]")
      ->capture_default_str()
      ->check(bp::cli::finiteIn(0.001, 1.0, " m"));
  app.add_option("--sigma", sigma, "base positioning uncertainty [m] (default: the session's)")
      ->check(bp::cli::finiteIn(0.0, 10.0, " m"));
  app.add_option("--threads", threads, "worker threads (0: all cores)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1024));
  bp::cli::RegionIkFlags region_flags;
  bp::cli::addRegionIkFlags(app, region_flags);
  bp::cli::addPlanningTaskOptions(app, task);
  app.add_flag("--ground-truth", ground_truth,
               "skip perception: plan with the scenario's own tray poses and objects");
  bp::cli::addNoCacheFlag(app, no_cache);
  bp::cli::addQuietFlag(app, quiet);
  bp::cli::setExample(app, "plan_session data/sessions/demo_regular --out /tmp/session_plan");
  return bp::cli::run(app, argc, argv, [&] {
    bp::perception::silenceLibraryMessages();  // PCL's own messages: our results report the same
    const auto t0 = std::chrono::steady_clock::now();
    auto log = [&](const std::string& s) {
      if (!quiet) std::cerr << s << std::endl;
    };
    const bp::io::Session session = bp::io::loadSession(session_path);
    log("session " + session.name + ": " + std::to_string(session.recordings.size()) +
        " recorded trays, scheme " + session.task.scheme);
    // The output is checked before any work (a refused --out costs nothing).
    bp::OutputOptions output;
    output.force = force;
    output.tool = "plan_session";
    output.inputs = bp::io::sessionInputs(session);
    if (!db_path.empty()) output.inputs.push_back(db_path);
    bp::checkOutputFolder(out_dir, output);

    bp::pipeline::DatabaseOptions db;
    db.path = db_path.empty() ? session.database.path : db_path;
    db.path_is_default = db_path.empty() && !session.database.path_stated;
    db.check_joint_step = session.database.joint_step_stated;
    db.check_xyz_resolution = session.database.xyz_resolution_stated;
    db.check_rpy_resolution = session.database.rpy_resolution_stated;
    db.stated_by = session.source + " (database)";
    db.build_if_missing = true;
    db.joint_step = session.database.joint_step;
    db.xyz_resolution = session.database.xyz_resolution;
    db.rpy_resolution = session.database.rpy_resolution;
    db.threads = threads;
    db.notice = log;
    // The IK in use, said on stderr (the analytic IK falls back to query_refined on an arm without
    // its structure).
    const auto model = bp::scene::loadScenarioRobot(session.scenario);
    const bp::pipeline::RegionIkChoice choice =
        bp::pipeline::chooseRegionIk(*model, bp::pipeline::parseRegionIk(region_flags.ik));
    log(choice.line);
    const bp::pipeline::RegionIk region_ik = choice.method;
    db.needed = bp::pipeline::databaseNeeded(region_ik, db);
    if (!quiet) {
      const auto percent = bp::cli::percentProgress("  database");
      db.progress = [percent](double f, const char*) { percent(f); };
    }
    const bp::pipeline::PlanningResources resources =
        bp::pipeline::loadPlanningResources(model, db);
    log("  " + bp::cli::databaseLine(resources, db, bp::pipeline::toString(region_ik)));

    bp::session::SessionPlanOptions options;
    options.grid_step = grid_step;
    options.threads = threads;
    options.sigma = sigma;
    options.task = task;
    options.cache.enabled = !no_cache;
    options.perception.ground_truth = ground_truth;
    options.ik.method = region_ik;
    region_flags.applyTo(options.ik);
    std::string last_stage;
    std::function<void(double)> region_progress;
    options.progress = [&](const std::string& stage, double f) {
      if (stage != last_stage) {
        log(stage + "…");
        last_stage = stage;
        region_progress = bp::cli::percentProgress("  " + stage, quiet || stage != "regions");
      }
      if (region_progress && f > 0) region_progress(f);
    };
    const bp::session::SessionPlan result = bp::session::planSession(session, resources, options);
    bp::cli::warnRegionCacheFailures("plan_session", result.cache);
    bp::session::writeSessionOutput(out_dir, session, result, output);

    if (!quiet) {
      std::cerr << "plan for " << session.name << ": " << bp::session::toString(result.status)
                << (result.message.empty() ? "" : " (" + result.message + ")") << "\n"
                << bp::session::sessionSummary(result);
      for (const std::string& line : bp::pipeline::regionCacheLog(result.cache))
        std::cerr << "  regions: " << line << "\n";
      std::cerr << "  wrote " << out_dir
                << "/{plan.json,waypoints.yaml,timings.json,plan.png,regions/,overlays/,report.html}\n";
    }
    const bool any_round = !result.plan.rounds.empty();
    nlohmann::json line = {
        {"status", bp::session::toString(result.status)},
        {"stops", any_round ? result.plan.rounds[0].plan.stops.size() : 0},
        {"route_length_m", any_round ? result.plan.rounds[0].plan.route_length : 0.0},
        {"average_robustness_m", result.plan.average_robustness},
        {"plan_success", any_round ? result.plan.rounds[0].plan.success : 0.0},
        {"expected_time_s", any_round ? result.plan.rounds[0].plan.expected_time.total() : 0.0},
        {"database_built", resources.db_built},
        {"trays_from_region_cache", result.cache.trays_from_cache},
        {"trays_computed", result.cache.trays_computed},
        {"seconds",
         {{"database", resources.db_seconds},
          {"perception", result.timings.perception_s},
          {"regions", result.timings.regions_s},
          {"plan", result.timings.plan_s},
          {"total",
           std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()}}}};
    std::cout << line.dump() << std::endl;
    // As plan_scenario: a partial plan is a plan (plan.json lists what is dropped).
    if (result.status == bp::session::SessionPlan::Status::kPlanned ||
        result.status == bp::session::SessionPlan::Status::kPartial)
      return bp::cli::kOk;
    std::cerr << "plan_session: no feasible plan: " << bp::session::toString(result.status)
              << (result.message.empty() ? "" : " (" + result.message + ")") << "\n";  // even quiet
    return bp::cli::kNoPlan;
  });
}
