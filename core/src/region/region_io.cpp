#include "baseplan/region/region_io.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "baseplan/common/atomic_file.h"
#include "baseplan/common/error.h"
#include "baseplan/common/png_encode.h"

namespace baseplan::region {
namespace {

cv::Scalar trayColour(int i) {
  // Distinct hues (BGR).
  static const cv::Scalar palette[] = {
      {230, 25, 75},  {60, 180, 75},  {0, 130, 200}, {245, 130, 48}, {145, 30, 180},
      {70, 240, 240}, {240, 50, 230}, {128, 128, 0}, {0, 0, 128},    {170, 110, 40}};
  return palette[i % 10];
}

}  // namespace

std::vector<int> encodeRle(const RegionMask& mask) {
  std::vector<int> runs;
  bool value = false;
  int run = 0;
  for (int i = 0; i < mask.size(); ++i) {
    if (mask.test(i) != value) {
      runs.push_back(run);
      run = 0;
      value = !value;
    }
    ++run;
  }
  runs.push_back(run);
  return runs;
}

RegionMask decodeRle(const std::vector<int>& runs, int size) {
  RegionMask mask(size);
  int i = 0;
  bool value = false;
  for (int run : runs) {
    if (run < 0 || i + run > size)
      throw InputError::field("decodeRle", "runs",
                              "non-negative runs adding up to " + std::to_string(size),
                              "more cells");
    for (int k = 0; k < run; ++k) mask.set(i++, value);
    value = !value;
  }
  if (i != size)
    throw InputError::field("decodeRle", "runs", "runs adding up to " + std::to_string(size),
                            std::to_string(i) + " cells");
  return mask;
}

std::string regionsJson(const RegionSet& r, const std::string& scenario_name) {
  nlohmann::json j;
  j["format"] = "baseplan.regions";
  j["format_version"] = 1;  // docs/schema/regions.schema.json
  j["scenario"] = scenario_name;
  j["status"] = toString(r.status);
  j["message"] = r.message;
  j["grid"] = {{"origin_x", r.grid.origin_x},
               {"origin_y", r.grid.origin_y},
               {"step", r.grid.step},
               {"nx", r.grid.nx},
               {"ny", r.grid.ny}};
  j["encoding"] = "rle";
  j["trays"] = nlohmann::json::array();
  for (const TrayRegion& t : r.trays) {
    nlohmann::json targets = nlohmann::json::array();
    for (int o : t.target_objects) {
      const ObjectRegion* object = r.object(t.tray, o);
      targets.push_back(object != nullptr ? object->object_id : std::to_string(o));
    }
    j["trays"].push_back({{"id", t.tray_id},
                          {"yaw", t.yaw},
                          {"targets", targets},
                          {"cells", t.mask.count()},
                          {"area_m2", r.area(t.mask)},
                          {"rle", encodeRle(t.mask)}});
  }
  j["objects"] = nlohmann::json::array();
  for (const ObjectRegion& o : r.objects)
    j["objects"].push_back({{"tray", o.tray_id},
                            {"id", o.object_id},
                            {"cells", o.mask.count()},
                            {"area_m2", r.area(o.mask)},
                            {"rle", encodeRle(o.mask)}});
  j["counts"] = {{"cells", r.counts.cells},
                 {"base_collisions", r.counts.base_collisions},
                 {"grasp_tests", r.counts.grasp_tests},
                 {"voxel_skips", r.counts.voxel_skips},
                 {"candidates", r.counts.candidates},
                 {"graspable", r.counts.graspable},
                 {"grown", r.counts.grown}};
  j["seconds"] = r.seconds;
  j["threads"] = r.threads;
  return j.dump();
}

void writeRegionsJson(const std::string& path, const RegionSet& regions,
                      const std::string& scenario_name) {
  writeFileAtomic(path, regionsJson(regions, scenario_name) + "\n");
}

std::string RegionImageOptions::validate() const {
  if (pixels_per_cell < 1 || pixels_per_cell > 32) return "pixels_per_cell: expected 1..32";
  return {};
}

void writeRegionsPng(const std::string& path, const RegionSet& r, const std::vector<TrayTask>& trays,
                     const RegionImageOptions& options) {
  if (const std::string e = options.validate(); !e.empty())
    throw InputError("writeRegionsPng: options." + e);
  const BaseGrid& g = r.grid;
  const int ppc = options.pixels_per_cell;
  cv::Mat image(g.ny * ppc, g.nx * ppc, CV_8UC3, cv::Scalar(255, 255, 255));
  auto toPixel = [&](double x, double y) {
    return cv::Point2d((x - g.origin_x) / g.step * ppc + 0.5 * ppc,
                       (g.ny - 1 - (y - g.origin_y) / g.step) * ppc + 0.5 * ppc);
  };
  auto fillCell = [&](int cell, const cv::Scalar& colour, double alpha) {
    const int ix = g.ix(cell), iy = g.iy(cell);
    cv::Mat roi = image(cv::Rect(ix * ppc, (g.ny - 1 - iy) * ppc, ppc, ppc));
    cv::Mat solid(roi.size(), roi.type(), colour);
    cv::addWeighted(roi, 1 - alpha, solid, alpha, 0, roi);
  };
  if (options.object_tray < 0) {
    for (size_t t = 0; t < r.trays.size(); ++t)
      for (int c = 0; c < g.size(); ++c)
        if (r.trays[t].mask.test(c)) fillCell(c, trayColour(static_cast<int>(t)), 0.5);
  } else {
    std::vector<int> count(g.size(), 0);
    int n = 0;
    for (const ObjectRegion& o : r.objects)
      if (o.tray == options.object_tray) {
        ++n;
        for (int c = 0; c < g.size(); ++c) count[c] += o.mask.test(c);
      }
    for (int c = 0; c < g.size(); ++c)
      if (count[c] > 0) {
        const double f = static_cast<double>(count[c]) / std::max(1, n);
        fillCell(c, cv::Scalar(0, 0, 0), 0.15 + 0.6 * f);
      }
  }
  for (size_t t = 0; t < r.trays.size(); ++t) {
    const TrayTask& tray = trays.at(r.trays[t].tray);
    if (options.object_tray >= 0 && r.trays[t].tray != options.object_tray) continue;
    std::vector<cv::Point> corners;
    for (auto [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      const Eigen::Vector3d p =
          tray.X_MapTray * Eigen::Vector3d(0.5 * sx * tray.footprint.x(), 0.5 * sy * tray.footprint.y(), 0);
      corners.push_back(toPixel(p.x(), p.y()));
    }
    const cv::Scalar colour = options.object_tray >= 0 ? cv::Scalar(0, 0, 255) : trayColour(t);
    cv::polylines(image, corners, true, colour, 2);
    const Eigen::Vector3d c = tray.X_MapTray.translation();
    cv::putText(image, tray.id, toPixel(c.x() + 0.25, c.y()), cv::FONT_HERSHEY_SIMPLEX, 0.4, colour,
                1);
  }
  writeFileAtomic(path, encodeMatPng(image));
}

}  // namespace baseplan::region
