#include "baseplan/session/session_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "baseplan/common/format.h"
#include "baseplan/pipeline/plan_document.h"
#include "baseplan/report/html.h"
#include "baseplan/report/plan_report.h"

namespace baseplan::session {

namespace {

using report::htmlEscape;

// "N found outside the bin and dropped, " when a random bin's frames had such grasps, else "".
std::string outsideBin(const TrayPerception& t) {
  int n = 0;
  for (int k : t.grasps_outside_bin) n += k;
  return n == 0 ? std::string() : std::to_string(n) + " found outside the bin and dropped, ";
}

// "tags", "boxes" or "grasps" from an overlay file name "<tray>_<kind>_<k>.png".
std::string overlayCaption(const std::string& file, const std::vector<TrayPerception>& trays) {
  std::string name = file.substr(file.find('/') + 1);
  for (const TrayPerception& t : trays) {
    const std::string prefix = t.tray_id + "_";
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    if (rest.rfind("tags", 0) == 0)
      return t.tray_id + ": AprilTag detections (" + std::to_string(t.tags_detected) +
             " of the tray's tag over all images; the tray's tag outlined green, others red) "
             "with the pose of each tag used for the tray as axes: x red, y green, z blue (out "
             "of the tag)";
    if (rest.rfind("boxes", 0) == 0)
      return t.tray_id + ": boxes fitted to the depth image (red edges, labelled with their ids; " +
             std::to_string(t.cuboids.size()) +
             " distinct boxes over all frames); colour = depth, scale on the right";
    if (rest.rfind("grasps", 0) == 0)
      return t.tray_id + ": grasps found in the depth image (" + std::to_string(t.united_grasps) +
             " over all captures, " + outsideBin(t) + std::to_string(t.targets) +
             " grasp groups kept as targets). Kept: fingers red, closing axis green, centre "
             "blue; magenta: grasps of groups reachable from no base position (dropped); "
             "yellow: the bin interior searched";
    return t.tray_id + ": " + rest;
  }
  return name;
}

}  // namespace

std::string sessionReportHtml(const io::Session& session, const SessionPlan& r,
                              const SessionReportImages& images) {
  report::PlanReportInput in;
  in.title = "Base stops for session " + session.name;
  in.tool = "plan_session";
  in.status = toString(r.status);
  in.message = r.message;
  in.scheme_label = schemeLabel(r);
  in.dropped = r.dropped;
  in.top_views = images.top_views;
  in.regions = images.regions;
  // Perception: what was found per tray, and the overlays with captions.
  std::ostringstream h;
  h << "<h2>Perception</h2>\n<table id=\"perception\"><thead><tr><th>tray</th><th>placement</th>"
       "<th>result</th><th>tray moved from nominal</th><th>targets</th></tr></thead><tbody>\n";
  for (const TrayPerception& t : r.perception.trays)
    h << "<tr><td>" << htmlEscape(t.tray_id) << "</td><td>" << io::toString(t.placement)
      << "</td><td>" << (t.ok ? "" : "<b>failed</b>: ") << htmlEscape(t.message)
      << (t.pose_stated ? " (tray pose stated in the session: no tag images)" : "")
      << "</td><td class=\"num\">" << fixed(1000 * t.correction_m, 1) << " mm, "
      << fixed(t.correction_rad * 180 / M_PI, 2) << "°</td><td class=\"num\">" << t.targets
      << "</td></tr>\n";
  h << "</tbody></table>\n";
  for (const auto& [file, png] : images.overlays)
    h << report::figureHtml({file, png, overlayCaption(file, r.perception.trays)}, "overlay");
  in.extra_html = h.str();
  in.timings = {{"perception", fixed(r.timings.perception_s, 2) + " s"},
                {"base regions", fixed(r.timings.regions_s, 2) + " s (" +
                                     std::to_string(r.cache.trays_from_cache) +
                                     " trays from the region cache, " +
                                     std::to_string(r.cache.trays_computed) + " computed)"},
                {"plan", fixed(r.timings.plan_s, 3) + " s"}};
  return report::planReportHtml(r.perception.scenario, r.plan, in);
}

}  // namespace baseplan::session
