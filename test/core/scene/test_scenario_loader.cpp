// Scenario loading: the paper's scenarios load with the stated layout; bad files give errors naming
// file, field, expected and got.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <tuple>

#include "baseplan/common/error.h"
#include "baseplan/scene/scenario_loader.h"
#include "baseplan/scene/scene.h"
#include "test_utils/test_paths.h"

namespace baseplan::scene {
namespace {

TEST(ScenarioLoader, PaperRow9HasNineTraysOfTwelveObjects) {
  const Scenario s = loadScenario(test::sourcePath("data/scenarios/paper_row9.yaml"));
  ASSERT_EQ(s.trays.size(), 9u);
  EXPECT_EQ(s.objectCount(), 108);
  for (size_t i = 1; i < s.trays.size(); ++i) {
    // 0.5 m apart centre to centre, in a row.
    const Eigen::Vector3d d =
        s.trays[i].X_MapTray.translation() - s.trays[i - 1].X_MapTray.translation();
    EXPECT_NEAR(d.norm(), 0.5, 1e-12);
  }
  for (const Tray& t : s.trays) {
    EXPECT_EQ(t.objects.size(), 12u);
    EXPECT_TRUE(t.size.isApprox(Eigen::Vector3d(0.4, 0.3, 0.1)));
    EXPECT_NEAR(t.baseYaw(), 0.0, 1e-12);  // robot faces Map +x
  }
  EXPECT_EQ(s.grasps.max_grasps, 2);  // the one top-down grasp in both hand orientations
  EXPECT_EQ(s.grasps.yaw_count, 2);
  EXPECT_TRUE(s.robot.urdf.find("data/robots/fetch/fetch.urdf") != std::string::npos);
  EXPECT_EQ(s.robot.torso_height, 0.38);
  ASSERT_EQ(s.tables.size(), 1u);
  EXPECT_EQ(s.tables[0].leg, 0.05);  // the base fits under the bench top
}

TEST(ScenarioLoader, PaperExp1AndFigPath) {
  const Scenario e = loadScenario(test::sourcePath("data/scenarios/paper_exp1.yaml"));
  EXPECT_EQ(e.trays.size(), 4u);
  EXPECT_EQ(e.targetTrayIndices(), (std::vector<int>{0, 1, 3}));
  EXPECT_TRUE(e.has_start && e.has_goal);
  EXPECT_NEAR(e.sigma, 0.1, 1e-12);
  const Scenario f = loadScenario(test::sourcePath("data/scenarios/paper_fig_path.yaml"));
  EXPECT_EQ(f.trays.size(), 5u);
}

TEST(ScenarioLoader, TrayPartsFollowTheFrameConvention) {
  Tray t;
  t.id = "t";
  const auto parts = t.partsInTrayFrame();
  ASSERT_EQ(parts.size(), 5u);
  // Floor: top surface at z = 0, 0.01 thick; walls: tops at 0.1 - 0.01 = 0.09.
  EXPECT_NEAR(parts[0].X_MapBox.translation().z() + 0.5 * parts[0].size.z(), 0.0, 1e-12);
  for (int i = 1; i < 5; ++i) {
    EXPECT_NEAR(parts[i].X_MapBox.translation().z() + 0.5 * parts[i].size.z(), 0.09, 1e-12);
    EXPECT_NEAR(parts[i].X_MapBox.translation().z() - 0.5 * parts[i].size.z(), -0.01, 1e-12);
  }
  // Outer extent 0.4 x 0.3.
  EXPECT_NEAR(parts[2].X_MapBox.translation().x() + 0.5 * parts[2].size.x(), 0.2, 1e-12);
  EXPECT_NEAR(parts[4].X_MapBox.translation().y() + 0.5 * parts[4].size.y(), 0.15, 1e-12);
}

class BadScenario : public ::testing::Test {
 protected:
  std::string dir = test::makeTempDir("bad_scenario");
  std::string urdf = test::sourcePath("data/robots/fetch/fetch.urdf");
  std::string good(const std::string& tray_extra = "", const std::string& top_extra = "") {
    return "robot: {urdf: " + urdf + "}\n" + top_extra +
           "trays:\n  - id: t1\n    pose: [1, 0, 0.5, 0, 0, 0]\n" + tray_extra +
           "    objects:\n      - {id: a, pose: [0, 0, 0.02], size: [0.04, 0.04, 0.04]}\n";
  }
  std::string error(const std::string& yaml) {
    const std::string path = dir + "/s.yaml";
    std::ofstream(path) << yaml;
    try {
      loadScenario(path);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(BadScenario, GoodOneLoads) { EXPECT_EQ(error(good()), ""); }

TEST_F(BadScenario, MissingField) {
  const std::string e = error("robot: {urdf: " + urdf + "}\ntrays:\n  - id: t1\n");
  EXPECT_NE(e.find("s.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("trays[0].pose"), std::string::npos) << e;
  EXPECT_NE(e.find("missing"), std::string::npos) << e;
}

TEST_F(BadScenario, NegativeSize) {
  const std::string e = error(good("    size: [0.4, -0.3, 0.1]\n"));
  EXPECT_NE(e.find("trays[0].size"), std::string::npos) << e;
  EXPECT_NE(e.find("positive"), std::string::npos) << e;
  EXPECT_NE(e.find("-0.3"), std::string::npos) << e;
}

TEST_F(BadScenario, UnknownTrayId) {
  const std::string e = error(good("", "target_trays: [t1, t7]\n"));
  EXPECT_NE(e.find("target_trays[1]"), std::string::npos) << e;
  EXPECT_NE(e.find("\"t7\""), std::string::npos) << e;
}

TEST_F(BadScenario, TargetTrayListedTwice) {
  const std::string e = error(good("", "target_trays: [t1, t1]\n"));
  EXPECT_NE(e.find("s.yaml: target_trays[1]: expected each tray listed once, got \"t1\" again"),
            std::string::npos)
      << e;
}

TEST_F(BadScenario, OverlappingTraysAreRefusedTouchingOnesLoad) {
  // t1: 0.4 x 0.3 x 0.1 m at (1, 0, 0.5), its body z in [0.49, 0.59]; a second tray t2 of the same
  // size at `pose`.
  const auto with = [&](const std::string& pose) {
    return error(good() + "  - id: t2\n    pose: " + pose + "\n");
  };
  EXPECT_EQ(with("[1.4, 0, 0.5, 0, 0, 0]"), "");  // side by side, touching
  EXPECT_EQ(with("[1, 0, 0.6, 0, 0, 0]"), "");    // stacked, touching
  // Turned 45 degrees 0.5 m away: the bounding spheres meet (0.255 m each), the boxes do not
  // (t2 reaches x = 1.5 - 0.247 > 1.2).
  EXPECT_EQ(with("[1.5, 0, 0.5, 0, 0, 0.7853981634]"), "");
  const std::string e = with("[1.35, 0, 0.5, 0, 0, 0]");
  EXPECT_NE(e.find("s.yaml: trays[1]: expected a tray apart from every other (trays may touch), "
                   "got \"t2\" overlapping trays[0] \"t1\" by 0.050 m"),
            std::string::npos)
      << e;
  EXPECT_NE(with("[1, 0, 0.5, 0, 0, 0]").find("by 0.100 m"), std::string::npos);  // a copy
}

// trayPenetration against hand-derived depths, under several world frames (the same rigid motion
// applied to both trays leaves the depth unchanged).
TEST(TrayPenetration, HandDerivedDepthsInSeveralWorldFrames) {
  Tray a, b;  // 0.4 x 0.3 x 0.1 m, body z in [-0.01, 0.09]
  const auto place = [](double x, double y, double z, double yaw) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(x, y, z);
    X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return X;
  };
  struct Case {
    Eigen::Isometry3d X_b;
    double depth;
  };
  const Case cases[] = {
      {place(0.35, 0, 0, 0), 0.05},        // overlap 0.05 in x
      {place(0.3, 0, 0, M_PI / 2), 0.05},  // turned: half extents 0.15 in x, 0.2 in y
      {place(0, 0.25, 0, 0), 0.05},        // overlap 0.05 in y
      {place(0, 0, 0.08, 0), 0.02},        // stacked 0.02 too low
      {place(0.5, 0, 0, 0), -0.1},         // 0.1 apart in x
      {place(0, 0, 0, 0), 0.1},            // the same pose: the height is the least overlap
  };
  const Eigen::Isometry3d frames[] = {
      Eigen::Isometry3d::Identity(), place(3, -2, 0.7, 1.0),
      Eigen::Isometry3d(Eigen::Translation3d(0.1, 0.2, 0.3) *
                        Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()))};
  for (const Eigen::Isometry3d& W : frames)
    for (const Case& c : cases) {
      a.X_MapTray = W;
      b.X_MapTray = W * c.X_b;
      EXPECT_NEAR(trayPenetration(a, b), c.depth, 1e-9) << c.X_b.translation().transpose();
      EXPECT_NEAR(trayPenetration(b, a), c.depth, 1e-9);
    }
}

TEST_F(BadScenario, TableLongerThanAnyHall) {
  // A table size is bounded like every other length (1000 m), so that no floor map is sized from
  // an overflowing extent (1e300 made its bounds infinite).
  const std::string bench = "tables:\n  - {id: bench, pose: [1, 0, 0.45], size: [";
  EXPECT_EQ(error(good("", bench + "1000, 3.5]}\n")), "");
  for (const char* size : {"1000.5", "1e300"}) {
    const std::string e = error(good("", bench + size + ", 3.5]}\n"));
    EXPECT_NE(e.find("s.yaml: tables[0].size: expected two positive numbers [length, width] of "
                     "at most 1000 m, got [" +
                     std::string(size) + ", 3.5]"),
              std::string::npos)
        << e;
  }
}

TEST_F(BadScenario, UnknownTargetObject) {
  const std::string e = error(good("    targets: [zz]\n"));
  EXPECT_NE(e.find("trays[0].targets[0]"), std::string::npos) << e;
  EXPECT_NE(e.find("\"zz\""), std::string::npos) << e;
}

TEST_F(BadScenario, UnreadableOctomap) {
  std::ofstream(dir + "/env.bt") << "this is not an octree\n";
  const std::string e = error(good("", "octomap: env.bt\n"));
  EXPECT_NE(e.find("octomap"), std::string::npos) << e;
  EXPECT_NE(e.find("OctoMap"), std::string::npos) << e;
  const std::string missing = error(good("", "octomap: nowhere.bt\n"));
  EXPECT_NE(missing.find("nowhere.bt"), std::string::npos) << missing;
  EXPECT_NE(missing.find("readable"), std::string::npos) << missing;
}

TEST_F(BadScenario, UnknownKeyWrongTypeMalformedAndMissingFile) {
  EXPECT_NE(error(good("    colour: red\n")).find("unknown key \"colour\""), std::string::npos);
  EXPECT_NE(error(good("", "sigma: lots\n")).find("sigma: expected a number, got lots"),
            std::string::npos);
  EXPECT_NE(error("trays: [1, 2\n").find("malformed YAML"), std::string::npos);
  try {
    loadScenario(dir + "/does_not_exist.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("does_not_exist.yaml"), std::string::npos);
  }
}

TEST_F(BadScenario, ObjectOutsideItsTrayAndDuplicateIds) {
  const std::string outside =
      error("robot: {urdf: " + urdf +
            "}\ntrays:\n  - id: t1\n    pose: [1, 0, 0.5]\n    objects:\n"
            "      - {id: a, pose: [0.5, 0, 0.02], size: [0.04, 0.04, 0.04]}\n");
  EXPECT_NE(outside.find("trays[0].objects[0].pose"), std::string::npos) << outside;
  const std::string dup = error("robot: {urdf: " + urdf +
                                "}\ntrays:\n  - {id: t1, pose: [1, 0, 0.5]}\n"
                                "  - {id: t1, pose: [2, 0, 0.5]}\n");
  EXPECT_NE(dup.find("trays[1].id"), std::string::npos) << dup;
}

}  // namespace
}  // namespace baseplan::scene

namespace baseplan::scene {
namespace {

// paper_exp1.yaml with every tray's twelve object lines replaced by the grid shorthand.
std::string exp1AsGrid() {
  std::ifstream in(test::sourcePath("data/scenarios/paper_exp1.yaml"));
  std::string out, line;
  bool in_objects = false;
  while (std::getline(in, line)) {
    if (line == "    objects:") {
      in_objects = true;
      out += line + "\n      - grid: {rows: 3, columns: 4, pitch: [0.08, 0.09], "
                    "first: [-0.12, -0.09, 0.025], size: [0.04, 0.06, 0.05]}\n";
      continue;
    }
    if (in_objects && line.rfind("      - {id: o", 0) == 0) continue;
    in_objects = false;
    out += line + "\n";
  }
  return out;
}

TEST(ObjectGrid, ExpandsRowByRowWithHandWrittenDoubles) {
  const Scenario s = loadScenarioFromString(
      "robot: {urdf: " + test::sourcePath("data/robots/fetch/fetch.urdf") +
          "}\ntrays:\n  - id: t\n    pose: [1, 0, 0.5]\n    objects:\n"
          "      - {id: x, pose: [0, 0.12, 0.02], size: [0.03, 0.03, 0.03]}\n"
          "      - grid: {rows: 2, columns: 3, pitch: [0.08, 0.09], first: [-0.12, -0.09, 0.025],"
          " size: [0.04, 0.06, 0.05], id_prefix: p, first_number: 0}\n",
      "/");
  const auto& o = s.trays.at(0).objects;
  ASSERT_EQ(o.size(), 7u);
  EXPECT_EQ(o[0].id, "x");
  // Row 0: x = -0.12, -0.04, 0.04 at y = -0.09; row 1 at y = 0.00; the doubles "-0.04" parses to.
  const std::vector<std::tuple<std::string, double, double>> want = {
      {"p0", -0.12, -0.09}, {"p1", -0.04, -0.09}, {"p2", 0.04, -0.09},
      {"p3", -0.12, 0.00},  {"p4", -0.04, 0.00},  {"p5", 0.04, 0.00}};
  for (std::size_t k = 0; k < want.size(); ++k) {
    EXPECT_EQ(o[k + 1].id, std::get<0>(want[k]));
    EXPECT_EQ(o[k + 1].X_TrayObject.translation().x(), std::get<1>(want[k])) << k;
    EXPECT_EQ(o[k + 1].X_TrayObject.translation().y(), std::get<2>(want[k])) << k;
    EXPECT_EQ(o[k + 1].X_TrayObject.translation().z(), 0.025);
    EXPECT_EQ(o[k + 1].size, Eigen::Vector3d(0.04, 0.06, 0.05));
  }
  // Without the rounding the second column would not be the hand-written -0.04.
  EXPECT_NE(-0.12 + 0.08, -0.04);
}

TEST(ObjectGrid, PaperExp1WrittenAsGridsIsTheSameScenario) {
  const std::string grid_yaml = exp1AsGrid();
  ASSERT_EQ(std::count(grid_yaml.begin(), grid_yaml.end(), '\n') + 44,
            [] {
              std::ifstream in(test::sourcePath("data/scenarios/paper_exp1.yaml"));
              std::string l;
              long n = 0;
              while (std::getline(in, l)) ++n;
              return n;
            }())
      << "four trays of twelve lines each, one line per grid";
  const Scenario a = loadScenario(test::sourcePath("data/scenarios/paper_exp1.yaml"));
  const Scenario b =
      loadScenarioFromString(grid_yaml, test::sourcePath("data/scenarios"), "exp1 grid");
  ASSERT_EQ(a.trays.size(), b.trays.size());
  for (std::size_t t = 0; t < a.trays.size(); ++t) {
    ASSERT_EQ(a.trays[t].objects.size(), 12u);
    ASSERT_EQ(b.trays[t].objects.size(), 12u);
    for (std::size_t k = 0; k < 12; ++k) {
      const TrayObject &x = a.trays[t].objects[k], &y = b.trays[t].objects[k];
      EXPECT_EQ(x.id, y.id);
      EXPECT_TRUE(x.X_TrayObject.matrix() == y.X_TrayObject.matrix()) << t << " " << k;
      EXPECT_EQ(x.size, y.size);
      EXPECT_EQ(x.solid, y.solid);
    }
  }
}

TEST_F(BadScenario, BadGridsAreRefused) {
  const std::string zero = error(
      "robot: {urdf: " + urdf + "}\ntrays:\n  - id: t1\n    pose: [1, 0, 0.5]\n    objects:\n"
      "      - grid: {rows: 0, columns: 4, pitch: [0.08, 0.09], first: [0, 0, 0.02], size: [0.04, "
      "0.04, 0.04]}\n");
  EXPECT_NE(zero.find("trays[0].objects[0].grid.rows"), std::string::npos) << zero;
  const std::string typo = error(
      "robot: {urdf: " + urdf + "}\ntrays:\n  - id: t1\n    pose: [1, 0, 0.5]\n    objects:\n"
      "      - grid: {rows: 2, colums: 4, pitch: [0.08, 0.09], first: [0, 0, 0.02], size: [0.04, "
      "0.04, 0.04]}\n");
  EXPECT_NE(typo.find("colums"), std::string::npos) << typo;
  const std::string pitch = error(
      "robot: {urdf: " + urdf + "}\ntrays:\n  - id: t1\n    pose: [1, 0, 0.5]\n    objects:\n"
      "      - grid: {rows: 2, columns: 2, pitch: [0.08], first: [0, 0, 0.02], size: [0.04, "
      "0.04, 0.04]}\n");
  EXPECT_NE(pitch.find("grid.pitch"), std::string::npos) << pitch;
}

}  // namespace
}  // namespace baseplan::scene
