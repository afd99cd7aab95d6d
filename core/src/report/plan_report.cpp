#include "baseplan/report/plan_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "baseplan/common/format.h"
#include "baseplan/plan/plan_writer.h"
#include "baseplan/report/html.h"
#include "baseplan/report/top_view_of.h"

namespace baseplan::report {

namespace {

// fixed() for a reader: "–" for a missing (non-finite) figure, and no "-0.0" (it reads as a sign
// that is not there).
std::string shown(double v, int digits) {
  if (!std::isfinite(v)) return "–";
  const std::string s = fixed(v, digits);
  return s.find_first_not_of("-0.") == std::string::npos && s[0] == '-' ? s.substr(1) : s;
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
.planned{background:#2e7d32} .partial{background:#ef6c00}
.no_plan,.perception_failed{background:#c62828}
figure{display:inline-block;margin:6px;vertical-align:top;max-width:100%}
figure img{max-width:100%;border:1px solid #ccc}
figure.region img,figure.overlay img{max-width:560px}
figcaption{font-size:.9em;max-width:560px} figure.top-view figcaption{max-width:none}
.file{color:#777} .note{color:#555;font-size:.92em}
figure.top-view.round img{max-width:380px} figure.top-view.round figcaption{max-width:380px}
)";

}  // namespace

std::vector<ReportImage> planTopViews(const scene::Scenario& scenario,
                                      const region::RegionSet& regions,
                                      const pipeline::ScenarioPlan& sp,
                                      const std::string& status) {
  std::vector<ReportImage> out;
  if (sp.rounds.empty()) return out;
  const TopView first = topViewOf(scenario, regions, sp, 0, status);
  out.push_back({"plan.png", renderTopView(first),
                 "The plan (" + first.subtitle + "): furniture, trays (dashed: not targets), each target tray's base "
                 "region, the stops numbered in route order with their inscribed circles, start, "
                 "goal and route"});
  if (!sp.static_plan)  // the update schemes: one view per round
    for (int k = 0; k < static_cast<int>(sp.rounds.size()); ++k)
      out.push_back({"plan_round_" + std::to_string(k + 1) + ".png",
                     renderTopView(topViewOf(scenario, regions, sp, k, status)),
                     "Round " + std::to_string(k + 1) + " of " +
                         std::to_string(sp.rounds.size()) + ": the stops re-planned for the "
                         "objects still to pick"});
  return out;
}

std::vector<ReportImage> planRegionImages(const scene::Scenario& scenario,
                                          const region::RegionSet& regions,
                                          const pipeline::ScenarioPlan& sp) {
  std::vector<ReportImage> out;
  if (sp.rounds.empty()) return out;
  TopViewOptions small;
  small.max_map_pixels = 700;
  for (int t : scenario.targetTrayIndices())
    out.push_back({"regions/" + scenario.trays[t].id + ".png",
                   renderTopView(trayRegionViewOf(scenario, regions, sp, t), small),
                   "Base region of " + scenario.trays[t].id});
  return out;
}

std::string figureHtml(const ReportImage& image, const std::string& cls) {
  return "<figure class=\"" + cls + "\"><a href=\"" + htmlEscape(image.file) + "\"><img src=\"" +
         dataUri(image.png) + "\" alt=\"" + htmlEscape(image.caption) + "\"></a><figcaption>" +
         htmlEscape(image.caption) + " <span class=\"file\">(" + htmlEscape(image.file) +
         ")</span></figcaption></figure>\n";
}

std::string planReportHtml(const scene::Scenario& scenario, const pipeline::ScenarioPlan& sp,
                           const PlanReportInput& in) {
  const bool any_round = !sp.rounds.empty();
  const std::string& status = in.status;
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>"
    << htmlEscape(in.title) << "</title>\n<style>" << kStyle << "</style></head><body>\n";
  h << "<h1>" << htmlEscape(in.title) << "</h1>\n";
  h << "<p><span class=\"status " << htmlEscape(status) << "\">" << htmlEscape(status)
    << "</span> " << htmlEscape(in.message) << "</p>\n";

  // The facts a reader needs first.
  const plan::Plan* p = any_round ? &sp.rounds[0].plan : nullptr;
  h << "<table class=\"facts\" id=\"facts\">\n";
  auto fact = [&](const std::string& k, const std::string& v) {
    h << "<tr><th>" << htmlEscape(k) << "</th><td>" << v << "</td></tr>\n";
  };
  fact("Scenario", htmlEscape(scenario.name));
  fact("Scheme", htmlEscape(in.scheme_label.empty() ? plan::toString(sp.scheme)
                                                    : in.scheme_label) +
                     " (" + std::to_string(sp.rounds.size()) +
                     (sp.rounds.size() == 1 ? " round" : " rounds") +
                     (sp.static_plan ? ", the same stops every round"
                                       : ", stops re-planned per round") +
                     ")");
  fact("σ (base positioning error)", shown(sp.sigma, 3) + " m");
  if (p != nullptr) {
    const std::string robust =
        p->rule == plan::AcceptanceRule::kRadius
            ? "every stop is the centre of a circle of radius ≥ σ lying wholly inside the area "
              "from which all its trays' objects are graspable, so the base may arrive up to σ off "
              "and still reach them"
            : "every stop's probability that the base, arriving with a Gaussian error of σ per "
              "axis, still reaches all its trays' objects is at least " + shown(p->p_min, 3);
    fact("Robust means", htmlEscape(robust));
    fact("Stops (round 1)", std::to_string(p->stops.size()) + ", route " +
                                shown(p->route_length, 2) + " m" +
                                (p->route_exact ? " (optimal order)" : ""));
    fact("Success probability", shown(p->success, 3) +
                                    " for the whole round (product of the stops' probabilities)");
    fact("Expected time", shown(p->expected_time.total(), 1) + " s (objective " +
                              htmlEscape(plan::toString(p->objective)) + ")");
    fact("Frame", htmlEscape(std::string(plan::kPlanFrameId)) +
                      " (x forward, y left; yaw counter-clockwise from x)");
  }
  h << "</table>\n";

  // Stops.
  h << "<h2>Stops in route order" << (sp.static_plan ? "" : " (round 1)") << "</h2>\n";
  if (p == nullptr || p->stops.empty()) {
    h << "<p>No stop: " << htmlEscape(in.message) << "</p>\n";
  }
  h << "<table id=\"stops\"><thead><tr><th>#</th><th>x [m]</th><th>y [m]</th><th>yaw [°]</th>"
       "<th>frame</th><th>trays</th><th>objects</th><th>inscribed radius [m]</th>"
       "<th>success probability</th></tr></thead><tbody>\n";
  if (p != nullptr) {
    const plan::Plan with_idx =
        pipeline::withScenarioObjectIndices(*p, sp.trays, sp.object_index);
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
        << shown(s.position.x(), 3) << "</td><td class=\"num\">" << shown(s.position.y(), 3)
        << "</td><td class=\"num\">" << shown(yaw * 180.0 / M_PI, 1) << "</td><td>"
        << plan::kPlanFrameId << "</td><td>" << htmlEscape(trays) << "</td><td>" << objects
        << "</td><td class=\"num\">" << shown(s.inscribed_radius, 3) << "</td><td class=\"num\">"
        << shown(s.p_success, 3) << "</td></tr>\n";
    }
  }
  h << "</tbody></table>\n";
  h << "<p class=\"note\">The same stops as poses for the navigation stack: waypoints.yaml "
       "(a Nav2 FollowWaypoints goal); all numbers: plan.json.</p>\n";

  // Trays: served, or why not.
  const std::vector<pipeline::DroppedItem> dropped =
      any_round ? pipeline::droppedItems(sp, in.dropped) : in.dropped;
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
    if (target && !served && why.empty()) why = any_round ? "no target object" : in.message;
    int groups = 0;
    std::string names;
    for (const auto& d : in.dropped)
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
  for (const ReportImage& image : in.top_views)
    h << figureHtml(image, image.file == "plan.png" ? "top-view" : "top-view round");
  if (!in.regions.empty()) {
    h << "<h2>Base regions per tray</h2>\n<p class=\"note\">Where the base may stand so that the "
         "arm reaches every target object of the tray"
      << (sp.static_plan ? "" : " planned in round 1") << ".</p>\n";
    for (const ReportImage& image : in.regions) h << figureHtml(image, "region");
  }
  h << in.extra_html;

  // Timings.
  h << "<h2>Timings</h2>\n<table id=\"timings\"><tbody>\n";
  for (const auto& [stage, text] : in.timings)
    h << "<tr><th>" << htmlEscape(stage) << "</th><td class=\"num\">" << htmlEscape(text)
      << "</td></tr>\n";
  h << "</tbody></table>\n";
  h << "<p class=\"note\">Written by " << htmlEscape(in.tool)
    << "; the files beside this page: plan.json (schema docs/schema/plan.schema.json), "
       "waypoints.yaml, timings.json and the images.</p>\n";
  h << "</body></html>\n";
  return h.str();
}

}  // namespace baseplan::report
