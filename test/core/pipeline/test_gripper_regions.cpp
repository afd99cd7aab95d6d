// The gripper's tool-frame axes and a robot.yaml's srdf key, checked on regions (analytic IK, the
// bench scene of test_utils/bench_scene.h, 0.05 m grid):
// - Fetch with an extra fixed tool link whose z is gripper_link's x (approach_axis: z) gives the
//   same masks as Fetch itself: the same physical hand poses reached another way (a second
//   method on the same physics). The same link with the default axes (x approach) does not.
// - A robot.yaml whose disabled pairs come from an SRDF (Fetch's allowed_collisions.yaml written
//   by saveSrdf) gives the same masks as the YAML list; with neither, they differ.
#include <gtest/gtest.h>

#include <filesystem>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "baseplan/pipeline/scenario_regions.h"
#include "baseplan/scene/allowed_collisions.h"
#include "baseplan/scene/robot_description.h"
#include "baseplan/scene/srdf.h"
#include "test_utils/bench_scene.h"
#include "test_utils/test_paths.h"

namespace baseplan::pipeline {
namespace {

std::string fetchDir() { return test::sourcePath("data/robots/fetch"); }

// Fetch's robot.yaml keys (torso held at 0, allowed collisions, gripper) for `urdf`.
scene::RobotSettings fetchSettings(const std::string& urdf) {
  scene::RobotSettings s;
  scene::readRobotDescription(fetchDir() + "/robot.yaml", s);
  s.urdf = urdf;
  return s;
}

struct Masks {
  std::vector<grid::RegionMask> objects, trays;
  int cells = 0;  // in all object masks
};

Masks regionsOf(const scene::RobotSettings& robot) {
  scene::Scenario s = test::benchScenario({0.0}, 2.0);
  s.robot = robot;
  s.grasps.yaw_count = 2;
  s.grasps.max_grasps = 2;
  DatabaseOptions db;
  db.needed = false;  // the analytic IK
  const PlanningResources res = loadPlanningResources(s, db);
  RegionIkOptions ik;
  ik.method = RegionIk::kAnalytic;
  const ScenarioRegionContext context(s, res, ik);
  region::RegionOptions o;
  o.grid_step = 0.05;
  o.threads = 2;
  const region::RegionSet r = context.compute(o);
  Masks m;
  for (const region::ObjectRegion& orr : r.objects) {
    m.objects.push_back(orr.mask);
    m.cells += orr.mask.count();
  }
  for (const region::TrayRegion& t : r.trays) m.trays.push_back(t.mask);
  return m;
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(GripperRegions, AToolFrameApproachingAlongZGivesFetchsMasks) {
  const Masks fetch = regionsOf(fetchSettings(fetchDir() + "/fetch.urdf"));
  ASSERT_EQ(fetch.objects.size(), 2u);
  ASSERT_GT(fetch.cells, 20);  // the test can fail: there are masks to compare
  for (const grid::RegionMask& t : fetch.trays) ASSERT_GT(t.count(), 0);

  // tool_z: rotated +90 deg about gripper_link's y, so tool z = gripper x (approach), tool y =
  // gripper y (closing), tool x = gripper -z. No collision geometry of its own.
  const std::string dir = test::makeTempDir("baseplan_gripper_regions");
  std::string urdf = readText(fetchDir() + "/fetch.urdf");
  const std::string tool =
      "  <link name=\"tool_z\"/>\n"
      "  <joint name=\"tool_z_joint\" type=\"fixed\">\n"
      "    <parent link=\"gripper_link\"/>\n    <child link=\"tool_z\"/>\n"
      "    <origin xyz=\"0 0 0\" rpy=\"0 1.5707963267948966 0\"/>\n  </joint>\n";
  urdf.insert(urdf.rfind("</robot>"), tool);
  const std::string path = dir + "/fetch_tool_z.urdf";
  std::ofstream(path) << urdf;

  scene::RobotSettings z = fetchSettings(path);
  z.tip_link = "tool_z";
  z.gripper.approach_axis = Eigen::Vector3d::UnitZ();
  z.gripper.closing_axis = Eigen::Vector3d::UnitY();
  // The finger joints hang from gripper_link, which is rigid with tool_z.
  const Masks viaZ = regionsOf(z);
  ASSERT_EQ(viaZ.objects.size(), fetch.objects.size());
  for (size_t o = 0; o < fetch.objects.size(); ++o) {
    SCOPED_TRACE("object " + std::to_string(o));
    EXPECT_EQ(viaZ.objects[o].count(), fetch.objects[o].count());
    EXPECT_TRUE(viaZ.objects[o] == fetch.objects[o]);
  }
  for (size_t t = 0; t < fetch.trays.size(); ++t) EXPECT_TRUE(viaZ.trays[t] == fetch.trays[t]);

  // The same tool link taken as approaching along its x (the default): other hand poses.
  scene::RobotSettings wrong = z;
  wrong.gripper.approach_axis = Eigen::Vector3d::UnitX();
  const Masks viaX = regionsOf(wrong);
  std::printf("object-mask cells: fetch %d, tool_z approach z %d, tool_z approach x %d\n", fetch.cells, viaZ.cells, viaX.cells);
  bool same = true;
  for (size_t o = 0; o < fetch.objects.size(); ++o) same = same && viaX.objects[o] == fetch.objects[o];
  EXPECT_FALSE(same);
}

TEST(GripperRegions, SrdfFromRobotYamlGivesTheYamlListsMasks) {
  const scene::RobotSettings yaml_list = fetchSettings(fetchDir() + "/fetch.urdf");
  const Masks fetch = regionsOf(yaml_list);
  ASSERT_GT(fetch.cells, 20);

  // Fetch's list as an SRDF, and a robot.yaml naming it instead of the YAML list.
  const std::string dir = test::makeTempDir("baseplan_srdf_robot_yaml");
  const auto model = scene::loadRobot(yaml_list, "t.yaml");
  const scene::AllowedCollisions list =
      scene::AllowedCollisions::load(fetchDir() + "/allowed_collisions.yaml", *model);
  ASSERT_GT(list.pairs.size(), 10u);
  scene::saveSrdf(dir + "/fetch.srdf", list, model->name());
  std::string keys;
  {
    std::ifstream in(fetchDir() + "/robot.yaml");
    std::string line;
    while (std::getline(in, line))
      if (line.rfind("allowed_collisions:", 0) != 0 && line.rfind("urdf:", 0) != 0)
        keys += line + "\n";
  }
  std::ofstream(dir + "/robot.yaml") << "urdf: " << fetchDir() << "/fetch.urdf\nsrdf: fetch.srdf\n"
                                     << keys;
  scene::RobotSettings from_srdf;
  scene::readRobotDescription(dir + "/robot.yaml", from_srdf);
  EXPECT_EQ(from_srdf.srdf, dir + "/fetch.srdf");
  EXPECT_TRUE(from_srdf.allowed_collisions.empty());
  const Masks srdf = regionsOf(from_srdf);
  for (size_t o = 0; o < fetch.objects.size(); ++o) {
    SCOPED_TRACE("object " + std::to_string(o));
    EXPECT_TRUE(srdf.objects[o] == fetch.objects[o]);
  }
  for (size_t t = 0; t < fetch.trays.size(); ++t) EXPECT_TRUE(srdf.trays[t] == fetch.trays[t]);

  // Neither list: adjacent links count as colliding, and the masks change.
  scene::RobotSettings neither = from_srdf;
  neither.srdf.clear();
  const int neither_cells = regionsOf(neither).cells;
  std::printf("object-mask cells: YAML list %d, SRDF %d, neither %d\n", fetch.cells, srdf.cells, neither_cells);
  EXPECT_NE(neither_cells, fetch.cells);
}

}  // namespace
}  // namespace baseplan::pipeline
