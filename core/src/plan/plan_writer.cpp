#include "baseplan/plan/plan_writer.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "baseplan/common/atomic_file.h"
#include "baseplan/common/error.h"
#include "baseplan/common/png_encode.h"

namespace baseplan::plan {

namespace {

using nlohmann::json;

json xy(const Eigen::Vector2d& p) { return json::array({p.x(), p.y()}); }

// NaN (not evaluated) as null.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json planJson(const Plan& plan) {
  json j;
  j["status"] = toString(plan.status);
  j["message"] = plan.message;
  j["start"] = xy(plan.start);
  j["goal"] = xy(plan.goal);
  j["route_length"] = plan.route_length;
  j["route_exact"] = plan.route_exact;
  j["min_stops"] = plan.min_stops;
  j["polyline"] = json::array();
  for (const auto& p : plan.polyline) j["polyline"].push_back(xy(p));
  j["stops"] = json::array();
  for (const auto& s : plan.stops) {
    json st;
    // The pose a navigation stack takes: Map position and the base heading at the first tray.
    st["x"] = s.position.x();
    st["y"] = s.position.y();
    st["yaw"] = s.yaws.empty() ? 0.0 : s.yaws.front();
    st["frame_id"] = kPlanFrameId;
    st["position"] = xy(s.position);
    st["naive_position"] = xy(s.naive_position);
    st["inscribed_centre"] = xy(s.centre);
    st["max_probability_position"] = xy(s.max_position);
    st["trays"] = s.trays;
    st["tray_yaws"] = s.yaws;
    st["objects"] = s.objects;
    st["inscribed_radius"] = s.inscribed_radius;
    st["clearance"] = s.clearance;
    st["cell_count"] = s.cell_count;
    st["p_success"] = s.p_success;
    st["p_inscribed_centre"] = s.p_centre;
    st["p_centroid"] = s.p_naive;
    st["p_max"] = s.p_max;
    j["stops"].push_back(st);
  }
  j["trays"] = json::array();
  for (const auto& t : plan.trays)
    j["trays"].push_back(
        {{"id", t.tray_id}, {"status", toString(t.status)}, {"message", t.message}});
  json refused = json::array();
  for (const auto& x : plan.intersections.intersections)
    if (!x.robust)
      refused.push_back({{"trays", x.trays},
                         {"inscribed_radius", x.inscribed_radius},
                         {"p_max", number(x.p_max)},
                         {"reason", x.refusal}});
  j["intersections"] = {{"visited", plan.intersections.visited},
                        {"empty", plan.intersections.empty},
                        {"thin", plan.intersections.thin},
                        {"robust", plan.intersections.robustIndices().size()},
                        {"max_order", plan.intersections.max_order_found},
                        {"rule", toString(plan.intersections.rule)},
                        {"refused", refused}};
  json success = {{"rule", toString(plan.rule)},
                  {"placement", toString(plan.placement)},
                  {"placement_margin", plan.placement_margin},
                  {"sigma", plan.sigma},
                  {"plan_probability", plan.success},
                  {"mean_stop_probability", plan.meanSuccess()},
                  {"plan_p_min", plan.plan_p_min},
                  {"plan_target_met", plan.plan_target_met}};
  if (plan.rule == AcceptanceRule::kProbability) success["p_min"] = plan.p_min;
  j["success"] = success;
  j["objective"] = {{"name", toString(plan.objective)},
                    {"value", plan.objectiveValue()},
                    {"expected_time_s", plan.expected_time.total()},
                    {"travel_s", plan.expected_time.travel_s},
                    {"stops_s", plan.expected_time.stops_s},
                    {"recovery_s", plan.expected_time.recovery_s},
                    {"base_speed", plan.time.base_speed},
                    {"stop_overhead", plan.time.stop_overhead},
                    {"recovery_time", plan.time.recovery_time}};
  j["cover_search"] = {{"covers_evaluated", plan.covers_evaluated},
                       {"max_covers", plan.max_covers},
                       {"truncated", plan.covers_truncated},
                       {"exact", !plan.covers_truncated && plan.route_exact}};
  return j;
}

json timingsJson(const Plan& plan) {
  return {{"explore_intersections", plan.timings.explore_s},
          {"robust_positions", plan.timings.robust_s},
          {"success_probability", plan.timings.success_s},
          {"stop_selection", plan.timings.select_s},
          {"shortest_path", plan.timings.route_s}};
}

}  // namespace

std::string planToJson(const Plan& plan, int indent) { return planJson(plan).dump(indent); }

std::string schemeToJson(const SchemeResult& scheme, int indent) {
  json j;
  j["scheme"] = toString(scheme.scheme);
  j["status"] = toString(scheme.status);
  j["message"] = scheme.message;
  j["static"] = scheme.static_plan;
  j["average_robustness"] = scheme.average_robustness;
  j["average_success"] = scheme.average_success;
  j["average_plan_success"] = scheme.average_plan_success;
  if (!scheme.static_plan) {
    j["update_stops"] = toString(scheme.update_stops);
    if (scheme.update_stops == UpdateStops::kStaticCount) j["stop_budget"] = scheme.stop_budget;
  }
  j["rounds"] = json::array();
  for (const auto& r : scheme.rounds)
    j["rounds"].push_back(
        {{"round", r.round},
         {"robustness", r.robustness},
         {"success", r.success},
         {"plan_success", r.plan_success},
         {"plan", planJson(r.plan)}});
  return j.dump(indent);
}

std::string planTimingsToJson(const Plan& plan, int indent) {
  return timingsJson(plan).dump(indent);
}

std::string schemeTimingsToJson(const SchemeResult& scheme, int indent) {
  json rounds = json::array();
  for (const auto& r : scheme.rounds) {
    json t = timingsJson(r.plan);
    t["round"] = r.round;
    rounds.push_back(t);
  }
  return json{{"rounds", rounds}}.dump(indent);
}

void writePlanJson(const std::string& path, const Plan& plan) {
  writeFileAtomic(path, planToJson(plan) + "\n");
}
void writeSchemeJson(const std::string& path, const SchemeResult& scheme) {
  writeFileAtomic(path, schemeToJson(scheme) + "\n");
}

std::string TopViewOptions::validate() const {
  if (pixels_per_cell < 1 || pixels_per_cell > 32) return "pixels_per_cell: expected 1..32";
  return {};
}

std::string renderTopViewPng(const grid::BaseGrid& grid, const std::vector<TrayMask>& trays,
                             const Plan& plan, const TopViewOptions& options) {
  const std::string err = options.validate();
  if (!err.empty()) throw InputError("renderTopViewPng: options." + err);
  const std::string gerr = grid.validate();
  if (!gerr.empty()) throw InputError::field("renderTopViewPng", "grid", "a valid BaseGrid", gerr);
  const int k = options.pixels_per_cell;
  cv::Mat img(grid.ny * k, grid.nx * k, CV_8UC3, cv::Scalar(255, 255, 255));
  auto toPixel = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2d f = (p - grid.cellCentre(0)) / grid.step;
    return cv::Point(static_cast<int>(std::lround((f.x() + 0.5) * k)),
                     static_cast<int>(std::lround((grid.ny - 0.5 - f.y()) * k)));
  };
  // Region colours: hues spread over the trays; overlapping cells average their colours and darken.
  std::vector<cv::Vec3f> sum(grid.size(), cv::Vec3f(0, 0, 0));
  std::vector<int> cnt(grid.size(), 0);
  for (size_t t = 0; t < trays.size(); ++t) {
    if (trays[t].mask.size() != grid.size())
      throw InputError::field("renderTopViewPng", "trays[" + std::to_string(t) + "].mask",
                              std::to_string(grid.size()) + " cells",
                              std::to_string(trays[t].mask.size()));
    cv::Mat hsv(
        1, 1, CV_8UC3,
        cv::Scalar(static_cast<int>(180.0 * t / std::max<size_t>(1, trays.size())), 160, 235));
    cv::Mat bgr;
    cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
    const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
    for (int i = 0; i < grid.size(); ++i)
      if (trays[t].mask.test(i)) {
        sum[i] += cv::Vec3f(c[0], c[1], c[2]);
        ++cnt[i];
      }
  }
  for (int i = 0; i < grid.size(); ++i) {
    if (!cnt[i]) continue;
    const cv::Vec3f c = sum[i] * (1.0f / cnt[i]) * std::pow(0.8f, static_cast<float>(cnt[i] - 1));
    const int ix = grid.ix(i), iy = grid.iy(i);
    cv::rectangle(img, cv::Rect(ix * k, (grid.ny - 1 - iy) * k, k, k), cv::Scalar(c[0], c[1], c[2]),
                  cv::FILLED);
  }
  // Stops: outline of their intersection, inscribed circle, centre, naive stop.
  for (const auto& st : plan.stops) {
    if (st.intersection >= 0 &&
        st.intersection < static_cast<int>(plan.intersections.intersections.size())) {
      const grid::RegionMask& m = plan.intersections.intersections[st.intersection].mask;
      if (m.size() == grid.size()) {
        cv::Mat bin(grid.ny * k, grid.nx * k, CV_8UC1, cv::Scalar(0));
        for (int i = 0; i < grid.size(); ++i)
          if (m.test(i))
            cv::rectangle(bin, cv::Rect(grid.ix(i) * k, (grid.ny - 1 - grid.iy(i)) * k, k, k), 255,
                          cv::FILLED);
        std::vector<std::vector<cv::Point>> contours;
        cv::findContours(bin, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
        cv::drawContours(img, contours, -1, cv::Scalar(60, 60, 60), 1);
      }
    }
    cv::circle(img, toPixel(st.position),
               static_cast<int>(std::lround(st.inscribed_radius / grid.step * k)),
               cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    cv::drawMarker(img, toPixel(st.position), cv::Scalar(0, 0, 0), cv::MARKER_CROSS, 3 * k, 1);
    cv::drawMarker(img, toPixel(st.naive_position), cv::Scalar(120, 120, 120),
                   cv::MARKER_TILTED_CROSS, 2 * k, 1);
  }
  for (size_t i = 1; i < plan.polyline.size(); ++i)
    cv::line(img, toPixel(plan.polyline[i - 1]), toPixel(plan.polyline[i]), cv::Scalar(200, 0, 0),
             2, cv::LINE_AA);
  cv::circle(img, toPixel(plan.start), 2 * k, cv::Scalar(0, 170, 0), cv::FILLED);
  cv::circle(img, toPixel(plan.goal), 2 * k, cv::Scalar(0, 0, 220), cv::FILLED);
  return encodeMatPng(img);
}

void writeTopViewPng(const std::string& path, const grid::BaseGrid& grid,
                     const std::vector<TrayMask>& trays, const Plan& plan,
                     const TopViewOptions& options) {
  writeFileAtomic(path, renderTopViewPng(grid, trays, plan, options));
}

}  // namespace baseplan::plan
