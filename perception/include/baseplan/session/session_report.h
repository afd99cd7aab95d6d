#pragma once
// report.html of plan_session: one self-contained page (every image embedded as a data URI, no
// script, no external resource) that a shift lead reads without opening JSON: the scenario, σ and
// what "robust" means, the scheme and the status; the stops in route order (x, y, yaw, frame,
// trays, objects, inscribed radius, success probability); every tray not served and why
// (not a target, uncoverable, grasp groups dropped with their count); the top view (one per round
// for the update schemes); each target tray's base region; the perception overlays with captions;
// the timings.
//
// Element ids a reader (or a test) can rely on: table#stops (one <tbody> row per round-0 stop, in
// route order), table#trays (one row per scenario tray), table#dropped, figure.top-view,
// figure.region, figure.overlay. Units in the page: m, degrees for yaw (rad in plan.json).

#include <string>
#include <utility>
#include <vector>

#include "baseplan/io/session.h"
#include "baseplan/session/session_plan.h"

namespace baseplan::session {

/// The images the report shows, each as (file name relative to the output folder, PNG bytes).
struct SessionReportImages {
  std::vector<std::pair<std::string, std::string>> top_views;  ///< plan.png, plan_round_<k>.png
  std::vector<std::pair<std::string, std::string>> regions;    ///< regions/<tray>.png
  std::vector<std::pair<std::string, std::string>> overlays;   ///< overlays/<name>.png
};

/// The HTML text of the report (UTF-8).
std::string sessionReportHtml(const io::Session& session, const SessionPlan& result,
                              const SessionReportImages& images);

}  // namespace baseplan::session
