#pragma once
// What every command-line tool of baseplan shares: the exit codes, the one way a tool's main runs
// (parsing, the mapping of errors to exit codes), the database and IK options, robot loading and
// progress lines. A tool's main() parses, calls the libraries and prints; nothing else.
//
// Exit codes (every tool, stated in every --help):
//   0 success (also a partial plan: its status says what is missing)
//   1 internal error (a bug: the message says "please report")
//   2 bad usage (unknown option, missing argument, bad combination of options)
//   3 bad input (a file or value: the message names the file or option, the field, the value
//     expected and the value found; also a number option that is not a number, not finite or
//     out of its range, and an --out that would replace what the run did not write)
//   4 no feasible plan (the reason is printed and written)
// Human-readable text goes to stderr; machine-readable output (one JSON document) to stdout.

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "baseplan/common/atomic_file.h"
#include "baseplan/pipeline/planning_resources.h"
#include "baseplan/pipeline/region_cache.h"
#include "baseplan/pipeline/region_ik.h"
#include "baseplan/region/region_builder.h"
#include "baseplan/robot/robot_model.h"
#include "baseplan/scene/planning_task.h"
#include "baseplan/scene/scenario_loader.h"

namespace baseplan::cli {

enum ExitCode : int { kOk = 0, kInternalError = 1, kUsage = 2, kBadInput = 3, kNoPlan = 4 };

/// The footer of every tool's --help (run() appends it to the example of setExample).
extern const char* const kExitCodesHelp;

/// The example of `app`'s --help: a footer "Example:\n  <command>"; run() adds the exit codes
/// after it. Every tool states one (the README's tool table shows the same command).
void setExample(CLI::App& app, const std::string& command);

/// A bad combination of command-line options found after parsing (exit code 2).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses argv into `app` and runs `body`, returning the process exit code: --help 0; a parse
/// error or UsageError 2 ("<tool>: usage error: …"), except a value refused by its option's check
/// or conversion, 3 ("<tool>: error: --opt: …"); baseplan::InputError 3 ("<tool>: error: …");
/// any other exception, std::bad_alloc and exceptions of the libraries underneath (OpenCV,
/// yaml-cpp) included, 1 ("<tool>: internal error (please report): …"); else body's return value.
/// Nothing escapes main.
int run(CLI::App& app, int argc, char** argv, const std::function<int()>& body);

/// Checks of number options (CLI11's own let NaN through): a finite number, and one in a range
/// (the bounds in the message).
extern const CLI::Validator kFinite;
/// `note` is appended to a refusal (e.g. naming the alias the value may have been given under).
CLI::Validator finiteIn(double lo, double hi, const std::string& unit = "",
                        const std::string& note = "");
/// > 0 and finite, at most `hi`.
CLI::Validator positiveAtMost(double hi, const std::string& unit = "");

/// --force into `force`: an --out folder or file that is not a previous result is written anyway
/// (common/atomic_file.h: the inputs are never touched).
void addForceFlag(CLI::App& app, bool& force);

/// --db and the in-memory database parameters (--db-step, --db-xyz, --db-rpy) into `db`; a
/// parameter given with --db must match the file (DatabaseOptions::check_*). Without --db and
/// without any of the three, useCachedDatabase picks the cached paper-resolution database.
void addDatabaseOptions(CLI::App& app, pipeline::DatabaseOptions& db);

/// The database of a tool that plans for `model` when the user named none (no --db, no stated
/// --db-step/--db-xyz/--db-rpy): the cached paper-resolution file (io::defaultDatabasePath of
/// io::DatabaseSettings' defaults, 0.35 rad / 0.1 m / 0.26 rad, and the robot's hash, the file
/// plan_session uses), built once and saved there when missing, with its progress on stderr
/// unless `quiet`. A named database (or stated parameters without --db: a coarse in-memory one)
/// is left as it is. Call before loadPlanningResources; `db.needed` is decided there after.
void useCachedDatabase(pipeline::DatabaseOptions& db, const robot::RobotModel& model, bool quiet);

/// The one line every database-using tool prints (stderr) once the resources are loaded:
/// "database: <file> (<configurations> configurations, <s> s[, built now])", "database: built in
/// memory (…)" or "database: not loaded (--ik <name> needs none and none was named)".
std::string databaseLine(const pipeline::PlanningResources& resources,
                         const pipeline::DatabaseOptions& db, const std::string& ik_name);

/// --ik with the choices of pipeline::regionIkNames() into `name` (default analytic).
void addRegionIkOption(CLI::App& app, std::string& name);

/// The region tools' IK flags (compute_regions, plan_scenario, plan_session), with
/// RegionIkOptions' defaults: --ik, --border-step (RegionIkOptions::border_free_joint_step; 0:
/// off), --border-scope trays|objects (RegionIkOptions::border_scope, region::BorderScope) and
/// --reach-tolerance M,RAD (RegionIkOptions::reach_position_tolerance and
/// reach_orientation_tolerance; 0,0: exact grasps only).
struct RegionIkFlags {
  std::string ik;  ///< a name of pipeline::regionIkNames() (addRegionIkFlags sets "analytic")
  double border_step = pipeline::RegionIkOptions{}.border_free_joint_step;
  std::string border_scope = region::toString(pipeline::RegionIkOptions{}.border_scope);
  std::vector<double> reach_tolerance = {pipeline::RegionIkOptions{}.reach_position_tolerance,
                                         pipeline::RegionIkOptions{}.reach_orientation_tolerance};
  /// border_step, border_scope and reach_tolerance into `options` (the IK itself is chosen with
  /// `ik`).
  void applyTo(pipeline::RegionIkOptions& options) const;
};
void addRegionIkFlags(CLI::App& app, RegionIkFlags& flags);

/// How the plan is chosen (scene/planning_task.h), each flag overriding the scenario's or session's
/// task: --rule radius|probability, --p-min P, --plan-p-min P, --placement
/// inscribed_centre|max_probability, --objective fewest_stops|most_robust|expected_time,
/// --base-speed M_S, --stop-overhead S, --recovery-time S; values are checked when planning.
void addPlanningTaskOptions(CLI::App& app, scene::PlanningTask& task);

/// The output rules of a tool planning on `scenario` with the database `db_path`
/// (common/atomic_file.h: the scenario's files and the database are inputs, never replaced),
/// checked at once against `out_dir` so that a refused --out costs no work. Throws InputError.
OutputOptions checkScenarioOutput(const std::string& out_dir, const scene::Scenario& scenario,
                                  const std::string& db_path, const std::string& tool, bool force);

/// --quiet into `quiet`: nothing on stderr but warnings and errors (no progress, no summary).
void addQuietFlag(CLI::App& app, bool& quiet);

/// --no-cache into `no_cache`: compute every tray's region instead of using the region cache
/// (pipeline/region_cache.h; its folder named in the help).
void addNoCacheFlag(CLI::App& app, bool& no_cache);

/// Prints each of the region cache's store failures as "<tool>: warning: region cache: <line>"
/// (also under --quiet: the plan is complete, but the next run computes those trays again).
void warnRegionCacheFailures(const std::string& tool, const pipeline::RegionCacheReport& report);

/// The URDF a tool uses and who named it: `urdf` (--urdf) when given, which overrides the
/// description's key; else the urdf: key of the robot description `description` (--robot). The
/// second member says which ("--urdf", or "<description> (urdf:)"). Throws InputError when neither
/// names one.
std::pair<std::string, std::string> robotUrdf(const std::string& urdf,
                                              const std::string& description);

/// The robot of a URDF with its torso held at `torso` [m]: the chain, held joints and torso joint
/// from the robot description `description` (scene/robot_description.h), else from robot.yaml
/// beside the URDF, else RobotModelOptions' defaults (Fetch's names, torso_lift_joint). `urdf`
/// empty: the description's urdf: key (robotUrdf). Throws InputError; for a URDF without Fetch's
/// names and no description, the message says that a robot.yaml (or --robot) is needed.
std::shared_ptr<const robot::RobotModel> loadRobotWithTorso(const std::string& urdf, double torso,
                                                            const std::string& description = "");

/// A progress callback that prints "<label>: <percent>%" on stderr every tenth (nothing when
/// quiet).
std::function<void(double fraction)> percentProgress(const std::string& label, bool quiet = false);

}  // namespace baseplan::cli
