#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "baseplan/common/error.h"
#include "baseplan/plan/plan_writer.h"
#include "core/plan/synthetic_regions.h"
#include "test_utils/test_paths.h"

namespace baseplan::plan {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(PlanWriter, JsonRoundTripAndPng) {
  const test::Row9 row;
  std::vector<TrayMask> trays;
  std::vector<TrayMask> regions;
  for (int id : {1, 2, 4}) {
    trays.push_back({id, row.trayMask(id - 1), row.kYaw, {id, id + 1}});
    regions.push_back({id, row.trayMask(id - 1), 0.0, {}});
  }
  const Plan plan =
      planSequence(row.grid, trays, {-0.5, -1.5}, {2.5, -1.5}, StraightLineDistance());
  const std::string dir = test::makeTempDir("plan_writer");
  const std::string jp = dir + "/plan.json", pp = dir + "/regions.png";
  writePlanJson(jp, plan);
  writeTopViewPng(pp, row.grid, regions, plan);
  const auto j = nlohmann::json::parse(readFile(jp));
  EXPECT_EQ(j["status"], "ok");
  ASSERT_EQ(j["stops"].size(), plan.stops.size());
  for (size_t k = 0; k < plan.stops.size(); ++k) {
    EXPECT_DOUBLE_EQ(j["stops"][k]["position"][0].get<double>(), plan.stops[k].position.x());
    EXPECT_DOUBLE_EQ(j["stops"][k]["position"][1].get<double>(), plan.stops[k].position.y());
    EXPECT_EQ(j["stops"][k]["trays"].get<std::vector<int>>(), plan.stops[k].trays);
    EXPECT_EQ(j["stops"][k]["objects"].get<std::vector<std::vector<int>>>(), plan.stops[k].objects);
    EXPECT_DOUBLE_EQ(j["stops"][k]["inscribed_radius"].get<double>(),
                     plan.stops[k].inscribed_radius);
    EXPECT_EQ(j["stops"][k]["tray_yaws"].get<std::vector<double>>(), plan.stops[k].yaws);
    // The pose a navigation stack takes: x, y, the heading at the first tray, the frame.
    EXPECT_EQ(j["stops"][k]["x"].get<double>(), plan.stops[k].position.x());
    EXPECT_EQ(j["stops"][k]["y"].get<double>(), plan.stops[k].position.y());
    EXPECT_EQ(j["stops"][k]["yaw"].get<double>(), plan.stops[k].yaws.at(0));
    EXPECT_EQ(j["stops"][k]["frame_id"], "map");
  }
  EXPECT_DOUBLE_EQ(j["route_length"].get<double>(), plan.route_length);
  EXPECT_EQ(j["polyline"].size(), plan.polyline.size());
  // No wall-clock time in plan.json (byte-identical runs); the timings are apart.
  EXPECT_FALSE(j.contains("timings_s"));
  const auto t = nlohmann::json::parse(planTimingsToJson(plan));
  EXPECT_DOUBLE_EQ(t["shortest_path"].get<double>(), plan.timings.route_s);
  // No temporary file left behind.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    ++files;
    EXPECT_EQ(e.path().string().find(".baseplan-tmp-"), std::string::npos);
  }
  EXPECT_EQ(files, 2);
  const cv::Mat img = cv::imread(pp, cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, row.grid.nx * 3);
  EXPECT_EQ(img.rows, row.grid.ny * 3);
  // Start is drawn green at its pixel: Map (-0.5, -1.5) -> cell (50, 25) -> pixel (151,
  // (150-0.5-25)*3).
  const cv::Vec3b c = img.at<cv::Vec3b>(static_cast<int>((150 - 0.5 - 25) * 3), 151);
  EXPECT_EQ(c, cv::Vec3b(0, 170, 0));
  // A cell of tray 1's region away from the overlays is coloured (not white).
  const Eigen::Vector2d p = row.regionCentre(0) + Eigen::Vector2d(-0.25, 0.0);
  const int ix = static_cast<int>(std::lround((p.x() - row.grid.origin_x) / row.grid.step));
  const int iy = static_cast<int>(std::lround((p.y() - row.grid.origin_y) / row.grid.step));
  EXPECT_NE(img.at<cv::Vec3b>((row.grid.ny - 1 - iy) * 3 + 1, ix * 3 + 1),
            cv::Vec3b(255, 255, 255));
}

TEST(PlanWriter, SchemeJsonAndUnwritablePath) {
  const test::Row9 row;
  std::vector<TrayObjectMasks> trays(2);
  for (int i = 0; i < 2; ++i) {
    trays[i].tray_id = i + 1;
    for (int j = 0; j < 3; ++j) trays[i].object_masks.push_back(row.objectMask(i, j));
  }
  const SchemeResult r = runRegularScheme(Scheme::kRegUpdateT, row.grid, trays, row.start(),
                                          row.goal(), StraightLineDistance());
  const auto j = nlohmann::json::parse(schemeToJson(r));
  EXPECT_EQ(j["scheme"], "Reg/updateT");
  ASSERT_EQ(j["rounds"].size(), 3u);
  EXPECT_DOUBLE_EQ(j["average_robustness"].get<double>(), r.average_robustness);
  EXPECT_DOUBLE_EQ(j["rounds"][1]["robustness"].get<double>(), r.rounds[1].robustness);
  EXPECT_EQ(j["rounds"][2]["plan"]["stops"].size(), r.rounds[2].plan.stops.size());
  EXPECT_THROW(writeSchemeJson("/nonexistent_dir_baseplan/x.json", r), InputError);
}

}  // namespace
}  // namespace baseplan::plan
