#pragma once
// report.html of plan_session: the plan report of report/plan_report.h (self-contained, one page)
// with a perception section: per tray what was found and how far the tray moved from its nominal
// pose, and the overlays (figure.overlay) with captions naming what they show.

#include <string>
#include <utility>
#include <vector>

#include "baseplan/io/session.h"
#include "baseplan/report/plan_report.h"
#include "baseplan/session/session_plan.h"

namespace baseplan::session {

/// The images the report shows (report/plan_report.h), and the perception overlays as
/// (file name relative to the output folder, PNG bytes).
struct SessionReportImages {
  std::vector<report::ReportImage> top_views;  ///< plan.png, plan_round_<k>.png
  std::vector<report::ReportImage> regions;    ///< regions/<tray>.png
  std::vector<std::pair<std::string, std::string>> overlays;  ///< overlays/<name>.png
};

/// The HTML text of the report (UTF-8): report::planReportHtml with the perception section.
std::string sessionReportHtml(const io::Session& session, const SessionPlan& result,
                              const SessionReportImages& images);

}  // namespace baseplan::session
