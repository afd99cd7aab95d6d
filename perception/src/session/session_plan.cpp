#include "baseplan/session/session_plan.h"

#include <algorithm>

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "baseplan/common/atomic_file.h"
#include "baseplan/common/error.h"
#include "baseplan/common/format.h"
#include "baseplan/common/png_encode.h"
#include "baseplan/io/session.h"
#include "baseplan/pipeline/plan_document.h"
#include "baseplan/pipeline/scenario_regions.h"
#include "baseplan/plan/plan_writer.h"
#include "baseplan/region/region_diagnosis.h"
#include "baseplan/session/session_report.h"

namespace baseplan::session {

using namespace perception;
namespace {

// A random bin's targets are grasp groups found in its captures, not parts that must all be picked:
// a group that no base position reaches (e.g. a grasp steep against the far wall) is dropped from
// the bin's targets, and the bin's region recomputed over the others, instead of emptying the
// bin's region. Regular trays keep every object (an unreachable box is a real failure). Returns
// the dropped groups per bin (empty when none).
std::vector<pipeline::DroppedItem> dropUnreachableGraspGroups(SessionPerception& perception,
                                                              region::RegionSet& regions) {
  std::vector<pipeline::DroppedItem> dropped;
  for (region::TrayRegion& tr : regions.trays) {
    const auto it = std::find_if(perception.trays.begin(), perception.trays.end(),
                                 [&](const TrayPerception& t) { return t.tray_id == tr.tray_id; });
    if (it == perception.trays.end() || it->placement != io::Placement::kRandom) continue;
    std::vector<int> kept;
    std::vector<std::string> names;
    for (int j : tr.target_objects) {
      const region::ObjectRegion* o = nullptr;
      for (const region::ObjectRegion& cand : regions.objects)
        if (cand.tray == tr.tray && cand.object == j) o = &cand;
      if (o != nullptr && o->mask.empty())
        names.push_back(o->object_id);
      else
        kept.push_back(j);
    }
    if (names.empty() || kept.empty()) continue;  // nothing to drop, or nothing would remain
    tr.target_objects = kept;
    it->targets = static_cast<int>(kept.size());
    pipeline::DroppedItem d;
    d.kind = pipeline::DroppedItem::Kind::kGraspGroups;
    d.tray_index = tr.tray;
    d.object_ids = names;
    d.reason = "bin " + tr.tray_id + ": " + std::to_string(names.size()) +
               " grasp group(s) reachable from no base position left out";
    dropped.push_back(std::move(d));
  }
  // The bins' regions and the status over what remains.
  if (!dropped.empty()) region::updateTrayRegions(regions);
  return dropped;
}

namespace fs = std::filesystem;

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The first round's plan (the static plan of ALL schemes) with Tray::objects indices.
plan::Plan firstPlan(const SessionPlan& r) {
  if (r.plan.rounds.empty()) return {};
  return pipeline::withScenarioObjectIndices(r.plan.rounds[0].plan, r.plan.trays,
                                         r.plan.object_index);
}

std::string trayName(const SessionPlan& r, int tray_index) {
  const auto& trays = r.perception.scenario.trays;
  return tray_index >= 0 && tray_index < static_cast<int>(trays.size())
             ? trays[tray_index].id
             : std::to_string(tray_index);
}

}  // namespace

std::string SessionPlanOptions::validate() const {
  if (const std::string why = perception.validate(); !why.empty()) return "perception: " + why;
  if (!(grid_step > 0)) return "grid_step: expected a positive number of metres";
  if (threads < 0) return "threads: expected 0 (all cores) or a positive count";
  return {};
}

const char* toString(SessionPlan::Status status) {
  switch (status) {
    case SessionPlan::Status::kPlanned:
      return "planned";
    case SessionPlan::Status::kPartial:
      return "partial";
    case SessionPlan::Status::kNoPlan:
      return "no_plan";
    case SessionPlan::Status::kPerceptionFailed:
      return "perception_failed";
  }
  return "?";
}

SessionPlan planSession(const io::Session& session, const pipeline::PlanningResources& resources,
                        const SessionPlanOptions& options) {
  if (const std::string why = options.validate(); !why.empty())
    throw InputError("planSession: options: " + why);
  SessionPlan out;
  auto tell = [&](const char* stage, double fraction) {
    if (options.progress) options.progress(stage, fraction);
  };

  tell("perception", 0.0);
  auto t0 = std::chrono::steady_clock::now();
  out.perception = perceiveSession(session, options.perception);
  out.timings.perception_s = secondsSince(t0);
  if (out.perception.status != SessionPerception::Status::kOk) {
    out.status = SessionPlan::Status::kPerceptionFailed;
    out.message = out.perception.message;
    return out;
  }
  const scene::Scenario& scenario = out.perception.scenario;
  pipeline::requirePlannableTargets(scenario);

  tell("regions", 0.0);
  t0 = std::chrono::steady_clock::now();
  pipeline::ScenarioRegionContext context(scenario, resources, options.ik);
  out.ik_name = context.ik().name();
  context.setGrasps(out.perception.grasps);
  region::RegionOptions region_options;
  region_options.grid_step = options.grid_step;
  region_options.threads = options.threads;
  region_options.trays = scenario.targetTrayIndices();
  region_options.progress = [&](double f) { tell("regions", f); };
  out.regions = pipeline::computeRegionsCached(context, region_options, options.cache, &out.cache);
  out.timings.regions_s = secondsSince(t0);
  out.dropped = dropUnreachableGraspGroups(out.perception, out.regions);
  region::explainEmptyRegions(context.problem(), out.regions);
  for (const pipeline::DroppedItem& d : out.dropped)  // the overlays mark the dropped grasps
    for (TrayPerception& t : out.perception.trays)
      if (d.tray_index >= 0 && d.tray_index < static_cast<int>(scenario.trays.size()) &&
          t.tray_id == scenario.trays[d.tray_index].id)
        markDroppedGrasps(t, d.object_ids);

  tell("plan", 0.0);
  t0 = std::chrono::steady_clock::now();
  pipeline::ScenarioPlanOptions plan_options;
  plan_options.scheme = plan::parseRegularScheme(session.task.scheme);
  plan_options.update_stops = plan::parseUpdateStops(session.task.update_stops);
  plan_options.sigma = options.sigma >= 0 ? options.sigma : scenario.sigma;
  plan_options.task = options.task;
  out.plan = pipeline::planScenario(scenario, out.regions, plan_options);
  out.timings.plan_s = secondsSince(t0);

  // The plan document's status (pipeline/plan_document.h): partial also when grasp groups were
  // dropped or a round leaves a target tray uncovered.
  const std::string status = pipeline::planDocumentStatus(out.plan, out.dropped);
  out.status = status == "planned"   ? SessionPlan::Status::kPlanned
               : status == "partial" ? SessionPlan::Status::kPartial
                                     : SessionPlan::Status::kNoPlan;
  out.message = out.plan.message;
  if (out.regions.status != region::RegionStatus::kOk)
    out.message += (out.message.empty() ? "" : "; ") + out.regions.message;
  for (const pipeline::DroppedItem& d : out.dropped) {
    std::string list;
    for (const std::string& n : d.object_ids) list += (list.empty() ? "" : ", ") + n;
    out.message += (out.message.empty() ? "" : "; ") + d.reason + " (" + list + ")";
  }
  return out;
}

std::string schemeLabel(const SessionPlan& r) {
  // The static scheme over random bins' grasp groups is, as the paper names it, Rand/ALL.
  const bool all_random =
      !r.perception.trays.empty() &&
      std::all_of(r.perception.trays.begin(), r.perception.trays.end(),
                  [](const TrayPerception& t) { return t.placement == io::Placement::kRandom; });
  if (all_random && r.plan.scheme == plan::Scheme::kRegAll) return "Rand/ALL";
  return plan::toString(r.plan.scheme);
}

std::string sessionSummary(const SessionPlan& r) {
  std::ostringstream s;
  for (const TrayPerception& t : r.perception.trays)
    s << "  perceived " << t.message << " (tray moved " << fixed(1000 * t.correction_m, 1)
      << " mm, " << fixed(t.correction_rad * 180 / M_PI, 2) << " deg from nominal; "
      << (t.pose_stated ? std::string("pose stated in the session, no tag images")
                        : std::to_string(t.tags_detected) + " tag detections, " +
                              std::to_string(t.tags_refined_on_image) + " refined on the image")
      << ")\n";
  const plan::Plan p = firstPlan(r);
  s << "  stop  trays            inscribed radius [m]  P success  position (x, y) [m]\n";
  for (size_t i = 0; i < p.stops.size(); ++i) {
    std::string trays;
    for (int t : p.stops[i].trays) trays += (trays.empty() ? "" : "+") + trayName(r, t);
    char line[256];
    std::snprintf(line, sizeof line, "  %-4zu  %-15s  %20.3f  %9.3f  (%.3f, %.3f)\n", i + 1,
                  trays.c_str(), p.stops[i].inscribed_radius, p.stops[i].p_success,
                  p.stops[i].position.x(), p.stops[i].position.y());
    s << line;
  }
  s << "  route length " << fixed(p.route_length, 3) << " m"
    << (p.route_exact ? " (exact order)" : "")
    << "; scheme " << schemeLabel(r) << ", " << r.plan.rounds.size()
    << " round(s), average robustness " << fixed(r.plan.average_robustness, 3) << " m\n";
  s << "  success probability of the plan " << fixed(p.success, 3) << " (rule "
    << plan::toString(p.rule)
    << ", stops at the " << plan::toString(p.placement) << "); objective "
    << plan::toString(p.objective) << ", expected time " << fixed(p.expected_time.total(), 1)
    << " s" << (p.covers_truncated ? "; cover search truncated (max_covers)" : "") << "\n";
  s << "  timings: perception " << fixed(r.timings.perception_s, 2) << " s, regions "
    << fixed(r.timings.regions_s, 2) << " s, plan " << fixed(r.timings.plan_s, 3) << " s\n";
  return s.str();
}

void writeSessionOutput(const std::string& out_dir, const io::Session& session,
                        const SessionPlan& r, OutputOptions output) {
  for (const std::string& in : io::sessionInputs(session)) output.inputs.push_back(in);
  if (output.tool == "baseplan") output.tool = "plan_session";
  StagedFolder staged(out_dir, output);
  const fs::path& tmp = staged.path();
  std::error_code ec;
  fs::create_directories(tmp / "overlays", ec);
  if (ec) throw InputError(out_dir + ": cannot create the output folder (" + ec.message() + ")");
  try {
    // plan.json: the plan document every tool writes (pipeline/plan_document.h) with the session's
    // name and the perception summary.
    const bool any_round = !r.plan.rounds.empty();
    nlohmann::json j;
    if (any_round) {
      pipeline::PlanDocumentOptions doc;
      doc.tool = output.tool;
      doc.ik = r.ik_name;
      doc.dropped = r.dropped;
      doc.scheme_label = schemeLabel(r);
      j = nlohmann::json::parse(
          pipeline::planDocumentJson(r.perception.scenario, r.regions, r.plan, doc));
    } else {  // perception failed: no plan to describe
      j["format"] = "baseplan.plan";
      j["format_version"] = pipeline::kPlanFormatVersion;
      j["tool"] = output.tool;
      j["scenario"] = r.perception.scenario.name;
      j["frame_id"] = plan::kPlanFrameId;
      j["dropped"] = nlohmann::json::array();
      j["trays"] = nlohmann::json::array();
      j["stops"] = nlohmann::json::array();
      j["rounds"] = nlohmann::json::array();
    }
    j["session"] = session.name;
    j["status"] = toString(r.status);  // perception_failed beside the plan's statuses
    j["message"] = r.message;
    nlohmann::json trays = nlohmann::json::array();
    for (const TrayPerception& t : r.perception.trays) {
      nlohmann::json tj = {{"tray", t.tray_id},
                           {"placement", io::toString(t.placement)},
                           {"ok", t.ok},
                           {"message", t.message},
                           {"localised_by", t.pose_stated ? "session_pose" : "tags"},
                           {"tags_detected", t.tags_detected},
                           {"tags_refined_on_image", t.tags_refined_on_image},
                           {"correction_m", t.correction_m},
                           {"correction_rad", t.correction_rad},
                           {"targets", t.targets}};
      if (t.placement == io::Placement::kRegular) {
        nlohmann::json boxes = nlohmann::json::array();
        for (const FittedCuboid& b : t.cuboids) {
          const Eigen::Vector3d c = b.X_TrayBox.translation();
          boxes.push_back({{"centre", {c.x(), c.y(), c.z()}},
                           {"size", {b.size.x(), b.size.y(), b.size.z()}},
                           {"rms_residual", b.rms_residual}});
        }
        tj["boxes"] = boxes;
      } else {
        tj["grasps_per_capture"] = t.grasps_per_capture;
        tj["grasps_outside_bin"] = t.grasps_outside_bin;
        tj["united_grasps"] = t.united_grasps;
      }
      nlohmann::json overlays = nlohmann::json::array();
      for (const auto& o : t.overlays) overlays.push_back("overlays/" + o.first);
      tj["overlays"] = overlays;
      trays.push_back(tj);
    }
    j["perception"] = trays;
    writeFileAtomic((tmp / "plan.json").string(), j.dump(2) + "\n");
    // Wall-clock times apart from plan.json, which identical inputs give identically.
    const nlohmann::json timings = {
        {"session", session.name},
        {"seconds",
         {{"perception", r.timings.perception_s},
          {"regions", r.timings.regions_s},
          {"plan", r.timings.plan_s}}},
        {"scheme_stages_s", nlohmann::json::parse(plan::schemeTimingsToJson(r.plan))}};
    writeFileAtomic((tmp / "timings.json").string(), timings.dump(2) + "\n");

    SessionReportImages images;
    if (any_round) {
      writeFileAtomic((tmp / "waypoints.yaml").string(),
                      pipeline::waypointsYaml(r.perception.scenario, r.plan, 0));
      images.top_views = report::planTopViews(r.perception.scenario, r.regions, r.plan,
                                              j["status"].get<std::string>());
      images.regions = report::planRegionImages(r.perception.scenario, r.regions, r.plan);
    }
    for (const TrayPerception& t : r.perception.trays)
      for (const auto& [name, image] : t.overlays) {
        images.overlays.emplace_back("overlays/" + name, encodeMatPng(image));
      }
    fs::create_directories(tmp / "regions");
    for (const auto* group : {&images.top_views, &images.regions})
      for (const report::ReportImage& image : *group)
        writeFileAtomic((tmp / image.file).string(), image.png);
    for (const auto& [name, png] : images.overlays) writeFileAtomic((tmp / name).string(), png);
    // Inside the staged folder: atomic with it.
    writeFileAtomic((tmp / "report.html").string(), sessionReportHtml(session, r, images));

    staged.commit();
  } catch (const fs::filesystem_error& e) {
    throw InputError(out_dir + ": cannot write the output folder (" + e.what() + ")");
  }
}

}  // namespace baseplan::session
