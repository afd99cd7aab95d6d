#pragma once
// The whole plan_session pipeline as a library call: perception per tray (session_perception.h) →
// base regions of the perceived scene → the plan with the session's scheme; and the output folder
// (plan.json, plan.png, perception overlays, report.html), written atomically.

#include <functional>
#include <string>

#include "baseplan/common/atomic_file.h"

#include "baseplan/io/session.h"
#include "baseplan/session/session_perception.h"
#include "baseplan/pipeline/plan_document.h"
#include "baseplan/pipeline/planning_resources.h"
#include "baseplan/pipeline/region_cache.h"
#include "baseplan/pipeline/region_ik.h"
#include "baseplan/pipeline/scenario_plan.h"
#include "baseplan/region/region_builder.h"

namespace baseplan::session {

struct SessionPlanOptions {
  SessionPerceptionOptions perception;
  double grid_step = 0.02;  ///< base grid step [m]
  int threads = 0;          ///< 0: all cores
  pipeline::RegionIkOptions ik;  ///< the region test's IK (pipeline/region_ik.h)
  /// Regions kept on disk per tray (pipeline/region_cache.h); on by default, in
  /// pipeline::defaultCacheDir() unless cache.dir is set.
  pipeline::RegionCacheOptions cache;
  double sigma = -1.0;  ///< [m]; < 0: the session's (scenario's) sigma
  /// Overrides of the session's plan-choice task (scene/planning_task.h; e.g. command-line flags).
  scene::PlanningTask task;
  /// Told the stage name when each stage starts ("perception", "regions", "plan") and, for regions,
  /// the fraction done; may be empty.
  std::function<void(const std::string& stage, double fraction)> progress;
  std::string validate() const;
};

struct SessionTimings {
  double perception_s = 0, regions_s = 0, plan_s = 0;
};

struct SessionPlan {
  enum class Status {
    kPlanned,           ///< every target tray is covered
    kPartial,           ///< a plan, but something is not served: a target tray uncoverable in
                        ///< some round or grasp groups dropped (`dropped`, message says which)
    kNoPlan,            ///< no plan at all (message says why)
    kPerceptionFailed,  ///< a tray could not be perceived (message names the tray and image)
  };
  Status status = Status::kNoPlan;
  std::string message;
  SessionPerception perception;
  region::RegionSet regions;
  pipeline::RegionCacheReport cache;  ///< trays read from the region cache / computed now
  pipeline::ScenarioPlan plan;
  /// Random bins' grasp groups reachable from no base position, left out of the bins' targets
  /// before planning (the plan's own uncovered trays: pipeline::droppedItems).
  std::vector<pipeline::DroppedItem> dropped;
  std::string ik_name;  ///< the region IK used
  SessionTimings timings;
};

const char* toString(SessionPlan::Status status);

/// Runs the pipeline. Throws InputError on unreadable or mismatched input (a missing image, a frame
/// of the wrong size, an unknown scheme); the plan's own failures are in the status.
SessionPlan planSession(const io::Session& session, const pipeline::PlanningResources& resources,
                        const SessionPlanOptions& options = {});

/// Writes the results into `out_dir`: plan.json (the plan document of pipeline/plan_document.h,
/// schema docs/schema/plan.schema.json, plus "session" and the perception summary "perception";
/// status also "perception_failed"; no wall-clock time, so identical inputs give identical bytes),
/// waypoints.yaml (round 0's stops, plan_document.h), timings.json (the stage timings), plan.png
/// (top view; update schemes also plan_round_<k>.png), regions/<tray>.png (each target tray's
/// base region), overlays/*.png and report.html (session_report.h: one self-contained page). Everything is written into a staged folder beside out_dir and put in place at
/// the end (common/atomic_file.h StagedFolder: a previous result is replaced atomically, any other
/// non-empty folder or file is refused unless output.force, the session's inputs — added to
/// output.inputs — are never touched). Throws InputError when the folder may not or cannot be
/// written.
void writeSessionOutput(const std::string& out_dir, const io::Session& session,
                        const SessionPlan& result, OutputOptions output = {});

/// The scheme as the paper names it: "Rand/ALL" for the static scheme over random bins only, else
/// plan::toString of the scheme ("Reg/ALL", "Reg/updateR", ...).
std::string schemeLabel(const SessionPlan& result);

/// The summary table printed by plan_session: one line per stop (trays, inscribed radius,
/// position), the route length and the stage timings.
std::string sessionSummary(const SessionPlan& result);

}  // namespace baseplan::session
