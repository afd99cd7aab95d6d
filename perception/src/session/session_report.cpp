#include "baseplan/session/session_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "baseplan/pipeline/plan_document.h"
#include "baseplan/plan/plan_writer.h"
#include "baseplan/report/html.h"

namespace baseplan::session {

namespace {

using report::htmlEscape;

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "–";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

std::string trayId(const scene::Scenario& scenario, int t) {
  return t >= 0 && t < static_cast<int>(scenario.trays.size()) ? scenario.trays[t].id
                                                                : std::to_string(t);
}

std::string objectId(const scene::Scenario& scenario, int t, int o) {
  if (t < 0 || t >= static_cast<int>(scenario.trays.size())) return std::to_string(o);
  const auto& objects = scenario.trays[t].objects;
  return o >= 0 && o < static_cast<int>(objects.size()) ? objects[o].id : std::to_string(o);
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
             " detections) and the tray pose found from them";
    if (rest.rfind("boxes", 0) == 0)
      return t.tray_id + ": boxes fitted to the depth image (" + std::to_string(t.cuboids.size()) +
             " boxes)";
    if (rest.rfind("grasps", 0) == 0)
      return t.tray_id + ": grasps found in the depth image (" +
             std::to_string(t.united_grasps) + " over all captures, " +
             std::to_string(t.targets) + " grasp groups kept as targets)";
    return t.tray_id + ": " + rest;
  }
  return name;
}

void figure(std::ostringstream& h, const std::string& cls, const std::string& file,
            const std::string& png, const std::string& caption) {
  h << "<figure class=\"" << cls << "\"><a href=\"" << htmlEscape(file) << "\"><img src=\""
    << report::dataUri(png) << "\" alt=\"" << htmlEscape(caption) << "\"></a><figcaption>"
    << htmlEscape(caption) << " <span class=\"file\">(" << htmlEscape(file)
    << ")</span></figcaption></figure>\n";
}

const char* kStyle = R"(
body{font-family:"DejaVu Sans",Arial,sans-serif;margin:1.5em auto;max-width:1200px;color:#222;
  line-height:1.35}
h1{font-size:1.5em;margin-bottom:.2em} h2{font-size:1.15em;border-bottom:1px solid #ccc;
  margin-top:1.6em}
table{border-collapse:collapse;margin:.5em 0} th,td{border:1px solid #ccc;padding:3px 8px;
  text-align:left;vertical-align:top} th{background:#f0f0f0}
td.num{text-align:right;font-variant-numeric:tabular-nums}
table.facts th{width:13em}
.status{display:inline-block;padding:1px 8px;border-radius:3px;color:#fff;font-weight:bold}
.planned{background:#2e7d32} .partial{background:#ef6c00} .no_plan,.perception_failed{background:#c62828}
figure{display:inline-block;margin:6px;vertical-align:top;max-width:100%}
figure img{max-width:100%;border:1px solid #ccc} figure.region img,figure.overlay img{max-width:560px}
figcaption{font-size:.9em;max-width:560px} figure.top-view figcaption{max-width:none}
.file{color:#777} .note{color:#555;font-size:.92em}
)";

}  // namespace

std::string sessionReportHtml(const io::Session& session, const SessionPlan& r,
                              const SessionReportImages& images) {
  const scene::Scenario& scenario = r.perception.scenario;
  const bool any_round = !r.plan.rounds.empty();
  const std::string status = toString(r.status);
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>baseplan: "
    << htmlEscape(session.name) << "</title>\n<style>" << kStyle << "</style></head><body>\n";
  h << "<h1>Base stops for session " << htmlEscape(session.name) << "</h1>\n";
  h << "<p><span class=\"status " << status << "\">" << status << "</span> "
    << htmlEscape(r.message) << "</p>\n";

  // The facts a reader needs first.
  const plan::Plan* p = any_round ? &r.plan.rounds[0].plan : nullptr;
  h << "<table class=\"facts\" id=\"facts\">\n";
  auto fact = [&](const std::string& k, const std::string& v) {
    h << "<tr><th>" << htmlEscape(k) << "</th><td>" << v << "</td></tr>\n";
  };
  fact("Scenario", htmlEscape(scenario.name));
  fact("Scheme", htmlEscape(schemeLabel(r)) + " (" + std::to_string(r.plan.rounds.size()) +
                     (r.plan.rounds.size() == 1 ? " round" : " rounds") +
                     (r.plan.static_plan ? ", the same stops every round" : ", stops re-planned per round") + ")");
  fact("σ (base positioning error)", fixed(r.plan.sigma, 3) + " m");
  if (p != nullptr) {
    const std::string robust =
        p->rule == plan::AcceptanceRule::kRadius
            ? "every stop is the centre of a circle of radius ≥ σ lying wholly inside the area "
              "from which all its trays' objects are graspable, so the base may arrive up to σ off "
              "and still reach them"
            : "every stop's probability that the base, arriving with a Gaussian error of σ per "
              "axis, still reaches all its trays' objects is at least " + fixed(p->p_min, 3);
    fact("Robust means", htmlEscape(robust));
    fact("Stops (round 1)", std::to_string(p->stops.size()) + ", route " +
                                fixed(p->route_length, 2) + " m" +
                                (p->route_exact ? " (optimal order)" : ""));
    fact("Success probability", fixed(p->success, 3) +
                                    " for the whole round (product of the stops' probabilities)");
    fact("Expected time", fixed(p->expected_time.total(), 1) + " s (objective " +
                              htmlEscape(plan::toString(p->objective)) + ")");
    fact("Frame", htmlEscape(std::string(plan::kPlanFrameId)) +
                      " (x forward, y left; yaw counter-clockwise from x)");
  }
  h << "</table>\n";

  // Stops.
  h << "<h2>Stops in route order" << (r.plan.static_plan ? "" : " (round 1)") << "</h2>\n";
  if (p == nullptr || p->stops.empty()) {
    h << "<p>No stop: " << htmlEscape(r.message) << "</p>\n";
  }
  h << "<table id=\"stops\"><thead><tr><th>#</th><th>x [m]</th><th>y [m]</th><th>yaw [°]</th>"
       "<th>frame</th><th>trays</th><th>objects</th><th>inscribed radius [m]</th>"
       "<th>success probability</th></tr></thead><tbody>\n";
  if (p != nullptr) {
    const plan::Plan with_idx =
        pipeline::withScenarioObjectIndices(*p, r.plan.trays, r.plan.object_index);
    for (std::size_t k = 0; k < with_idx.stops.size(); ++k) {
      const plan::PlanStop& s = with_idx.stops[k];
      std::string trays, objects;
      for (std::size_t i = 0; i < s.trays.size(); ++i) {
        trays += (trays.empty() ? "" : ", ") + trayId(scenario, s.trays[i]);
        std::string list;
        if (i < s.objects.size())
          for (int o : s.objects[i])
            list += (list.empty() ? "" : " ") + objectId(scenario, s.trays[i], o);
        objects += (objects.empty() ? "" : "<br>") + htmlEscape(trayId(scenario, s.trays[i])) +
                   ": " + htmlEscape(list);
      }
      const double yaw = s.yaws.empty() ? 0.0 : s.yaws.front();
      h << "<tr><td class=\"num\">" << k + 1 << "</td><td class=\"num\">"
        << fixed(s.position.x(), 3) << "</td><td class=\"num\">" << fixed(s.position.y(), 3)
        << "</td><td class=\"num\">" << fixed(yaw * 180.0 / M_PI, 1) << "</td><td>"
        << plan::kPlanFrameId << "</td><td>" << htmlEscape(trays) << "</td><td>" << objects
        << "</td><td class=\"num\">" << fixed(s.inscribed_radius, 3) << "</td><td class=\"num\">"
        << fixed(s.p_success, 3) << "</td></tr>\n";
    }
  }
  h << "</tbody></table>\n";
  h << "<p class=\"note\">The same stops as poses for the navigation stack: waypoints.yaml "
       "(a Nav2 FollowWaypoints goal); all numbers: plan.json.</p>\n";

  // Trays: served, or why not.
  const std::vector<pipeline::DroppedItem> dropped =
      any_round ? pipeline::droppedItems(r.plan, r.dropped) : r.dropped;
  const std::vector<int> targets = scenario.targetTrayIndices();
  h << "<h2>Trays</h2>\n<table id=\"trays\"><thead><tr><th>tray</th><th>target</th>"
       "<th>served</th><th>why not / note</th><th>grasp groups dropped</th></tr></thead><tbody>\n";
  for (int t = 0; t < static_cast<int>(scenario.trays.size()); ++t) {
    const bool target = std::find(targets.begin(), targets.end(), t) != targets.end();
    bool served = false;
    if (p != nullptr)
      for (const auto& s : p->stops)
        served = served || std::find(s.trays.begin(), s.trays.end(), t) != s.trays.end();
    std::string why;
    if (!target) why = "not a target tray of the task";
    if (p != nullptr)
      for (const auto& ts : p->trays)
        if (ts.tray_id == t && ts.status != plan::TrayStatus::Status::kCovered)
          why = std::string(plan::toString(ts.status)) + ": " + ts.message;
    if (target && !served && why.empty()) why = any_round ? "no target object" : r.message;
    int groups = 0;
    std::string names;
    for (const auto& d : r.dropped)
      if (d.tray_index == t)
        for (const std::string& n : d.object_ids) {
          ++groups;
          names += (names.empty() ? "" : ", ") + n;
        }
    h << "<tr><td>" << htmlEscape(scenario.trays[t].id) << "</td><td>" << (target ? "yes" : "no")
      << "</td><td>" << (served ? "yes" : "<b>no</b>") << "</td><td>" << htmlEscape(why)
      << "</td><td>"
      << (groups ? std::to_string(groups) + " (" + htmlEscape(names) + "): reachable from no "
                                                                    "base position"
                 : std::string("0"))
      << "</td></tr>\n";
  }
  h << "</tbody></table>\n";
  h << "<h2>Not served</h2>\n";
  if (dropped.empty()) {
    h << "<p id=\"dropped-none\">Nothing dropped: every target tray is served in every round.</p>\n";
  } else {
    h << "<table id=\"dropped\"><thead><tr><th>what</th><th>tray</th><th>round</th>"
         "<th>count</th><th>reason</th></tr></thead><tbody>\n";
    for (const auto& d : dropped)
      h << "<tr><td>" << pipeline::toString(d.kind) << "</td><td>"
        << htmlEscape(trayId(scenario, d.tray_index)) << "</td><td>"
        << (d.round < 0 ? std::string("before planning") : std::to_string(d.round + 1))
        << "</td><td class=\"num\">"
        << (d.kind == pipeline::DroppedItem::Kind::kGraspGroups ? d.object_ids.size() : 1)
        << "</td><td>" << htmlEscape(d.reason) << "</td></tr>\n";
    h << "</tbody></table>\n";
  }

  // Pictures.
  h << "<h2>Top view</h2>\n";
  for (const auto& [file, png] : images.top_views)
    figure(h, "top-view", file, png,
           file == "plan.png" ? "The plan: furniture, trays (dashed: not targets), each target "
                                "tray's base region, the stops numbered in route order with their "
                                "inscribed circles, start, goal and route"
                              : "Round " + file.substr(11, file.size() - 15) + " of the scheme");
  if (!images.regions.empty()) {
    h << "<h2>Base regions per tray</h2>\n<p class=\"note\">Where the base may stand so that the "
         "arm reaches every target object of the tray (round 1).</p>\n";
    for (const auto& [file, png] : images.regions) {
      const std::string id = file.substr(8, file.size() - 12);  // regions/<id>.png
      figure(h, "region", file, png, "Base region of " + id);
    }
  }
  h << "<h2>Perception</h2>\n<table id=\"perception\"><thead><tr><th>tray</th><th>placement</th>"
       "<th>result</th><th>tray moved from nominal</th><th>targets</th></tr></thead><tbody>\n";
  for (const TrayPerception& t : r.perception.trays)
    h << "<tr><td>" << htmlEscape(t.tray_id) << "</td><td>" << io::toString(t.placement)
      << "</td><td>" << (t.ok ? "" : "<b>failed</b>: ") << htmlEscape(t.message)
      << "</td><td class=\"num\">" << fixed(1000 * t.correction_m, 1) << " mm, "
      << fixed(t.correction_rad * 180 / M_PI, 2) << "°</td><td class=\"num\">" << t.targets
      << "</td></tr>\n";
  h << "</tbody></table>\n";
  for (const auto& [file, png] : images.overlays)
    figure(h, "overlay", file, png, overlayCaption(file, r.perception.trays));

  // Timings.
  h << "<h2>Timings</h2>\n<table id=\"timings\"><tbody>\n"
    << "<tr><th>perception</th><td class=\"num\">" << fixed(r.timings.perception_s, 2)
    << " s</td></tr>\n<tr><th>base regions</th><td class=\"num\">"
    << fixed(r.timings.regions_s, 2) << " s (" << r.cache.trays_from_cache
    << " trays from the region cache, " << r.cache.trays_computed << " computed)</td></tr>\n"
    << "<tr><th>plan</th><td class=\"num\">" << fixed(r.timings.plan_s, 3) << " s</td></tr>\n"
    << "</tbody></table>\n";
  h << "<p class=\"note\">Written by plan_session; the files beside this page: plan.json (schema "
       "docs/schema/plan.schema.json), waypoints.yaml, timings.json and the images.</p>\n";
  h << "</body></html>\n";
  return h.str();
}

}  // namespace baseplan::session
