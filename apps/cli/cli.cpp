#include "cli.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <new>
#include <sstream>

#include "baseplan/common/error.h"
#include "baseplan/common/format.h"
#include "baseplan/io/session.h"
#include "baseplan/pipeline/region_ik.h"
#include "baseplan/scene/robot_description.h"

namespace baseplan::cli {

const char* const kExitCodesHelp =
    "Exit codes: 0 success (a partial plan says what is missing), 1 internal error (please "
    "report), 2 bad usage, 3 bad input (the message names the file or option, field, expected "
    "and got), 4 no feasible plan.";

void setExample(CLI::App& app, const std::string& command) {
  app.footer("Example:\n  " + command);
}

int run(CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  const std::string example = app.get_footer();
  app.footer(example.empty() ? std::string(kExitCodesHelp)
                             : example + "\n\n" + kExitCodesHelp);
  const std::string tool = app.get_name().empty() ? "baseplan" : app.get_name();
  try {
    try {
      app.parse(argc, argv);
    } catch (const CLI::ValidationError& e) {  // a value of the wrong kind or range: bad input
      std::cerr << tool << ": error: " << e.what() << "\n";
      return kBadInput;
    } catch (const CLI::ConversionError& e) {
      std::cerr << tool << ": error: " << e.what() << "\n";
      return kBadInput;
    } catch (const CLI::ParseError& e) {
      const int code = app.exit(e);
      return code == 0 ? kOk : kUsage;
    }
    return body();
  } catch (const UsageError& e) {
    std::cerr << tool << ": usage error: " << e.what() << "\n";
    return kUsage;
  } catch (const InputError& e) {
    std::cerr << tool << ": error: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::bad_alloc&) {
    std::cerr << tool << ": internal error (please report, with the input): out of memory (an "
                         "input passed the size checks but needs more memory than there is)\n";
    return kInternalError;
  } catch (const std::exception& e) {
    std::cerr << tool << ": internal error (please report): " << e.what() << "\n";
    return kInternalError;
  } catch (...) {
    std::cerr << tool << ": internal error (please report): unknown exception\n";
    return kInternalError;
  }
}

namespace {

// The number in `text`, or why it is none.
std::string parseNumber(const std::string& text, double& v) {
  char* end = nullptr;
  v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size())
    return "expected a number, got \"" + text + "\"";
  if (!std::isfinite(v)) return "expected a finite number, got " + text;
  return {};
}

}  // namespace

const CLI::Validator kFinite(
    [](std::string& text) {
      double v = 0;
      return parseNumber(text, v);
    },
    "FINITE");

CLI::Validator finiteIn(double lo, double hi, const std::string& unit, const std::string& note) {
  const std::string range = "[" + significant(lo) + ", " + significant(hi) + "]" + unit;
  return CLI::Validator(
      [lo, hi, range, note](std::string& text) {
        double v = 0;
        if (std::string why = parseNumber(text, v); !why.empty()) return why + note;
        if (!(v >= lo && v <= hi)) return "expected a number in " + range + ", got " + text + note;
        return std::string();
      },
      "in " + range);
}

CLI::Validator positiveAtMost(double hi, const std::string& unit) {
  const std::string range = "(0, " + significant(hi) + "]" + unit;
  return CLI::Validator(
      [hi, range](std::string& text) {
        double v = 0;
        if (std::string why = parseNumber(text, v); !why.empty()) return why;
        if (!(v > 0 && v <= hi)) return "expected a number in " + range + ", got " + text;
        return std::string();
      },
      "in " + range);
}

void addForceFlag(CLI::App& app, bool& force) {
  app.add_flag("--force", force,
               "write --out even when it is not a previous result of this tool (a non-empty "
               "folder keeps its other files; a regular file is replaced); inputs are never "
               "touched");
}

void addDatabaseOptions(CLI::App& app, pipeline::DatabaseOptions& db) {
  app.add_option("--db", db.path,
                 "reachability database file; default: the cached paper-resolution database of the "
                 "scenario's robot ($BASEPLAN_CACHE_DIR, $XDG_CACHE_HOME/baseplan or "
                 "~/.cache/baseplan), built once when missing; --db-step, --db-xyz or --db-rpy "
                 "without --db: a database built in memory with them (given with --db, they must "
                 "match the file)");
  db.stated_by = "the command line";
  app.add_option("--db-step", db.joint_step, "in-memory database joint step [rad]")
      ->capture_default_str()
      ->check(finiteIn(0.01, M_PI, " rad"))
      ->each([&db](const std::string&) { db.check_joint_step = true; });
  app.add_option("--db-xyz", db.xyz_resolution, "in-memory database voxel size [m]")
      ->capture_default_str()
      ->check(finiteIn(0.005, 1.0, " m"))
      ->each([&db](const std::string&) { db.check_xyz_resolution = true; });
  app.add_option("--db-rpy", db.rpy_resolution, "in-memory database voxel angle [rad]")
      ->capture_default_str()
      ->check(finiteIn(0.01, M_PI, " rad"))
      ->each([&db](const std::string&) { db.check_rpy_resolution = true; });
}

void useCachedDatabase(pipeline::DatabaseOptions& db, const robot::RobotModel& model,
                       bool quiet) {
  if (pipeline::databaseNamed(db) || !db.path.empty()) return;
  const io::DatabaseSettings paper;  // the paper's resolution (io/session.h)
  db.path = io::defaultDatabasePath(paper, model.name(), model.hash());
  db.path_is_default = true;
  db.build_if_missing = true;
  db.joint_step = paper.joint_step;
  db.xyz_resolution = paper.xyz_resolution;
  db.rpy_resolution = paper.rpy_resolution;
  if (!quiet && !db.progress) {
    const auto percent = percentProgress("  database build");
    db.progress = [percent](double f, const char*) { percent(f); };
  }
}

std::string databaseLine(const pipeline::PlanningResources& resources,
                         const pipeline::DatabaseOptions& db, const std::string& ik_name) {
  if (!resources.db)
    return "database: not loaded (--ik " + ik_name + " needs none and none was named)";
  std::ostringstream s;
  s.precision(3);
  s << "database: " << (db.path.empty() ? std::string("built in memory") : db.path) << " ("
    << resources.db->poseCount() << " configurations, " << resources.db_seconds << " s"
    << (resources.db_built && !db.path.empty() ? ", built now" : "") << ")";
  return s.str();
}

void addPlanningTaskOptions(CLI::App& app, scene::PlanningTask& task) {
  app.add_option_function<std::string>(
         "--rule", [&task](const std::string& v) { task.rule = v; },
         "stop acceptance: radius (the paper's inscribed radius >= sigma) or probability (success "
         "probability >= --p-min); default: the task's, else radius")
      ->check(CLI::IsMember({"radius", "probability"}));
  app.add_option_function<double>(
      "--p-min", [&task](double v) { task.p_min = v; },
      "probability rule: least success probability per stop, in (0, 1] (default 0.95)");
  app.add_option_function<double>(
      "--plan-p-min", [&task](double v) { task.plan_p_min = v; },
      "whole-plan target: product of the stops' success probabilities >= this (default 0: none)");
  app.add_option_function<std::string>(
         "--placement", [&task](const std::string& v) { task.placement = v; },
         "where the base stops: inscribed_centre (the paper's, default) or max_probability")
      ->check(CLI::IsMember({"inscribed_centre", "max_probability"}));
  app.add_option_function<double>(
         "--placement-margin", [&task](double v) { task.placement_margin = v; },
         "max_probability: move off the inscribed centre only for a gain in success probability of "
         "at least this (default 0.005, about the model's error; 0: always the argmax)")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option_function<std::string>(
         "--objective", [&task](const std::string& v) { task.objective = v; },
         "fewest_stops (then shortest route; default), most_robust or expected_time (travel / "
         "speed + overhead per stop + (1 - P) recovery per stop, over all covers)")
      ->check(CLI::IsMember({"fewest_stops", "most_robust", "expected_time"}));
  app.add_option_function<double>(
      "--base-speed", [&task](double v) { task.base_speed = v; },
      "expected time: base travel speed [m/s] (default 0.5)");
  app.add_option_function<double>(
      "--stop-overhead", [&task](double v) { task.stop_overhead = v; },
      "expected time: fixed time per stop [s] (default 17, the paper's)");
  app.add_option_function<double>(
      "--recovery-time", [&task](double v) { task.recovery_time = v; },
      "expected time: time lost by a failed arrival [s] (default 30)");
}

void addRegionIkOption(CLI::App& app, std::string& name) {
  if (name.empty()) name = "analytic";
  app.add_option("--ik", name,
                 "IK of the region test: analytic (closed form, every branch over the sampled free "
                 "joint, exact within reach, --reach-tolerance at its limit; no database query), "
                 "query_refined (the grasp voxel's database configurations refined onto the grasp "
                 "to 0.5 mm / 5 mrad), query (the paper's voxel query), "
                 "query_neighbourhood (and the neighbouring voxels), query_filtered (the "
                 "neighbourhood within one voxel size of the grasp) or kdl (KDL LMA)")
      ->check(CLI::IsMember(pipeline::regionIkNames()))
      ->capture_default_str();
}

void addRegionIkFlags(CLI::App& app, RegionIkFlags& flags) {
  addRegionIkOption(app, flags.ik);
  app.add_option("--border-step", flags.border_step,
                 "analytic: search the cells next to each region again with the free joint every "
                 "this many rad (0.002 finds the collision-free windows the 0.05 rad sweep steps "
                 "over; 0: off, as before issue 14)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--border-scope", flags.border_scope,
                 "with the border search: the cells next to each tray's region (trays: complete "
                 "tray regions, one object's search per failing cell) or next to every object's "
                 "region (objects: complete object regions too, for the update schemes' object "
                 "subsets; about one search per object per cell)")
      ->check(CLI::IsMember({"trays", "objects"}))
      ->capture_default_str();
  app.add_option(
         "--reach-tolerance", flags.reach_tolerance,
         "analytic: a grasp just beyond the arm's reach is accepted when moving it by at "
         "most M metres and RAD radians brings it within reach (the tolerances within which "
         "query_refined accepts a grasp; 0,0: exact grasps only)")
      ->expected(2)
      ->delimiter(',')
      ->type_name("M,RAD")
      ->check(CLI::Range(0.0, 0.1))
      ->capture_default_str();
}

void RegionIkFlags::applyTo(pipeline::RegionIkOptions& options) const {
  options.border_free_joint_step = border_step;
  options.border_scope = region::parseBorderScope(border_scope);
  options.reach_position_tolerance = reach_tolerance.at(0);
  options.reach_orientation_tolerance = reach_tolerance.at(1);
}

OutputOptions checkScenarioOutput(const std::string& out_dir, const scene::Scenario& scenario,
                                  const std::string& db_path, const std::string& tool,
                                  bool force) {
  OutputOptions output;
  output.force = force;
  output.tool = tool;
  output.inputs = scene::scenarioInputs(scenario);
  output.inputs.push_back(db_path);
  checkOutputFolder(out_dir, output);
  return output;
}

void addQuietFlag(CLI::App& app, bool& quiet) {
  app.add_flag("--quiet", quiet, "nothing on stderr but warnings and errors");
}

void addNoCacheFlag(CLI::App& app, bool& no_cache) {
  app.add_flag("--no-cache", no_cache,
               "compute every tray (do not read or write the region cache in "
               "$BASEPLAN_CACHE_DIR, $XDG_CACHE_HOME/baseplan or ~/.cache/baseplan)");
}

void warnRegionCacheFailures(const std::string& tool, const pipeline::RegionCacheReport& report) {
  for (const std::string& line : report.store_failures)
    std::cerr << tool << ": warning: region cache: " << line << "\n";
}

std::pair<std::string, std::string> robotUrdf(const std::string& urdf,
                                              const std::string& description) {
  if (!urdf.empty()) return {urdf, "--urdf"};
  if (!description.empty()) {
    scene::RobotSettings settings;
    scene::readRobotDescription(description, settings);
    if (!settings.urdf.empty()) return {settings.urdf, description + " (urdf:)"};
    throw InputError("--urdf: expected a URDF file (" + description +
                     " has no urdf: key), got none");
  }
  throw InputError(
      "--urdf: expected a URDF file (or --robot naming a description with a urdf: key), got none");
}

std::shared_ptr<const robot::RobotModel> loadRobotWithTorso(const std::string& given_urdf,
                                                            double torso,
                                                            const std::string& description) {
  namespace fs = std::filesystem;
  const std::string urdf = robotUrdf(given_urdf, description).first;
  std::string file = description;
  if (file.empty()) {
    const fs::path beside = fs::absolute(fs::path(urdf)).parent_path() / scene::kRobotDescriptionFile;
    std::error_code ec;
    if (fs::is_regular_file(beside, ec)) file = beside.string();
  }
  if (file.empty()) {  // no description: RobotModelOptions' defaults (Fetch's link and joint names)
    robot::RobotModelOptions options;
    options.fixed_joint_values["torso_lift_joint"] = torso;
    try {
      return robot::RobotModel::fromUrdfFile(urdf, options);
    } catch (const InputError& e) {
      // Another robot than Fetch: say what is missing rather than only which Fetch name failed.
      throw InputError(std::string(e.what()) + " (no robot description was given (--robot) and " +
                       "there is no " + scene::kRobotDescriptionFile + " beside " + urdf +
                       ", so Fetch's names were assumed; for another robot write a " +
                       scene::kRobotDescriptionFile + " naming its root_link, tip_link and " +
                       "held_joints)");
    }
  }
  scene::RobotSettings settings;
  scene::readRobotDescription(file, settings);
  settings.urdf = urdf;
  if (!settings.torso_joint.empty()) {
    settings.torso_height = torso;
  } else if (torso != 0) {
    throw InputError::field("--torso", "--torso", "0 (the robot of " + file + " has no torso_joint)",
                            std::to_string(torso));
  }
  return scene::loadRobot(settings, file);
}

std::function<void(double fraction)> percentProgress(const std::string& label, bool quiet) {
  if (quiet) return {};
  auto last = std::make_shared<int>(-1);
  return [label, last](double fraction) {
    const int percent = static_cast<int>(100 * fraction);
    if (percent / 10 != *last / 10) std::cerr << label << ": " << percent << "%\n";
    *last = percent;
  };
}

}  // namespace baseplan::cli
