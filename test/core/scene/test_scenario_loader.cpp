// Scenario loading: the paper's scenarios load with the stated layout; bad files give errors naming
// file, field, expected and got.
#include <gtest/gtest.h>

#include <fstream>

#include "baseplan/common/error.h"
#include "baseplan/scene/scenario_loader.h"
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
