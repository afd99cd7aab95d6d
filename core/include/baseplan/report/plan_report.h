#pragma once
// report.html: one self-contained page (every image embedded as a data URI, no script, no external
// resource) that a shift lead reads without opening JSON: the scenario, σ and what "robust" means,
// the scheme and the status; the stops in route order (x, y, yaw, frame, trays, objects, inscribed
// radius, success probability); every tray not served and why (not a target, uncoverable, grasp
// groups dropped with their count); the top view (one per round for the update schemes); each
// target tray's base region; the caller's extra sections (plan_session: perception with its
// captioned overlays); the timings. Written by plan_scenario and plan_session.
//
// Element ids a reader (or a test) can rely on: table#facts, table#stops (one <tbody> row per
// round-0 stop, in route order: #, x, y, yaw, frame, trays, objects, inscribed radius, success
// probability), table#trays (one row per scenario tray), table#dropped (or p#dropped-none),
// figure.top-view, figure.region, table#timings. Units in the page: m, and degrees for yaw (rad
// in plan.json).

#include <string>
#include <utility>
#include <vector>

#include "baseplan/pipeline/plan_document.h"
#include "baseplan/pipeline/scenario_plan.h"
#include "baseplan/region/region_builder.h"
#include "baseplan/scene/scene.h"

namespace baseplan::report {

/// An image of the output folder: its file name there, its PNG bytes and a caption.
struct ReportImage {
  std::string file;
  std::string png;
  std::string caption;
};

/// The top views of a plan (plan.png for round 0, and for the update schemes plan_round_<k>.png
/// per round) and every target tray's base region (regions/<tray id>.png), rendered. `status` is
/// plan.json's (topViewOf's subtitle); plan.png's caption starts with that subtitle.
std::vector<ReportImage> planTopViews(const scene::Scenario& scenario,
                                      const region::RegionSet& regions,
                                      const pipeline::ScenarioPlan& plan,
                                      const std::string& status = "");
std::vector<ReportImage> planRegionImages(const scene::Scenario& scenario,
                                          const region::RegionSet& regions,
                                          const pipeline::ScenarioPlan& plan);

struct PlanReportInput {
  std::string title;         ///< e.g. "Base stops for session demo_regular"
  std::string tool;          ///< the writing tool, named at the foot of the page
  std::string status;        ///< plan.json's status ("planned", "partial", ...)
  std::string message;
  std::string scheme_label;  ///< "" : plan::toString of the scheme
  /// Dropped before planning (pipeline/plan_document.h); the plan's uncovered trays are added.
  std::vector<pipeline::DroppedItem> dropped;
  std::vector<ReportImage> top_views, regions;
  std::string extra_html;  ///< inserted after the regions (already HTML; may be empty)
  std::vector<std::pair<std::string, std::string>> timings;  ///< (stage, text with unit)
};

/// The HTML text of the page (UTF-8). `plan` may hold no round (e.g. perception failed): the page
/// then says so and shows no stop.
std::string planReportHtml(const scene::Scenario& scenario, const pipeline::ScenarioPlan& plan,
                           const PlanReportInput& input);

/// One <figure class="cls"> with the image embedded, linked to its file, and its caption.
std::string figureHtml(const ReportImage& image, const std::string& cls);

}  // namespace baseplan::report
