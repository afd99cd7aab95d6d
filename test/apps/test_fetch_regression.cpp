// Today's Fetch scenarios and sessions give the plans they gave before the robot became
// configuration (issue 16): paper_exp1 through plan_scenario and the bundled demo_regular session
// through plan_session, compared with the plans main (34b813d) wrote, kept in
// test/apps/expected/fetch_plans_main.json (how they were made is in its _comment).
// main had no border search and no grasp tolerance at the reach limit (issue 14 made both the
// default later): both runs pass --border-step 0 --reach-tolerance 0,0, so that what is compared is
// the robot's configuration, not the regions' completeness.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app_runner.h"
#include "test_utils/test_paths.h"

namespace baseplan::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json readJson(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  return json::parse(in);
}

// The fields the reference keeps, compared: positions and radii to 1e-12 m, counts exactly.
void expectSameStops(const json& expected, const json& stops, const std::string& what) {
  ASSERT_EQ(stops.size(), expected.size()) << what;
  for (size_t i = 0; i < stops.size(); ++i) {
    const std::string w = what + " stop " + std::to_string(i);
    EXPECT_NEAR(stops[i]["position"][0].get<double>(), expected[i]["position"][0].get<double>(),
                1e-12)
        << w;
    EXPECT_NEAR(stops[i]["position"][1].get<double>(), expected[i]["position"][1].get<double>(),
                1e-12)
        << w;
    EXPECT_EQ(stops[i]["trays"], expected[i]["trays"]) << w;
    EXPECT_EQ(stops[i]["cell_count"], expected[i]["cell_count"]) << w;
    EXPECT_NEAR(stops[i]["inscribed_radius"].get<double>(),
                expected[i]["inscribed_radius"].get<double>(), 1e-12)
        << w;
  }
}

class FetchRegression : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = makeTempDir("baseplan_fetch_regression");
    ::setenv("BASEPLAN_CACHE_DIR", (dir_ + "/cache").c_str(), 1);
    expected_ = readJson(sourcePath("test/apps/expected/fetch_plans_main.json"));
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string dir_;
  json expected_;
};

TEST_F(FetchRegression, PaperExp1GivesMainsPlan) {
  const AppRun run = runApp(std::string(PLAN_APP) + " --scenario " +
                            shellQuote(sourcePath("data/scenarios/paper_exp1.yaml")) +
                            " --no-cache --border-step 0 --reach-tolerance 0,0 --out " +
                            shellQuote(dir_ + "/exp1"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json plan = readJson(dir_ + "/exp1/plan.json");
  const json& want = expected_["paper_exp1"];
  expectSameStops(want["stops"], plan["plan"]["stops"], "paper_exp1");
  EXPECT_NEAR(plan["plan"]["route_length"].get<double>(), want["route_length"].get<double>(),
              1e-12);
  const json& masks = plan["round0_tray_masks"];
  ASSERT_EQ(masks.size(), want["tray_masks"].size());
  for (size_t i = 0; i < masks.size(); ++i) {
    std::uint64_t sum = 0;
    for (const auto& c : masks[i]["cells"]) sum += c.get<std::uint64_t>();
    EXPECT_EQ(masks[i]["name"], want["tray_masks"][i]["name"]);
    EXPECT_EQ(masks[i]["cells"].size(), want["tray_masks"][i]["count"].get<size_t>()) << i;
    EXPECT_EQ(sum, want["tray_masks"][i]["sum"].get<std::uint64_t>()) << i;
  }
}

TEST_F(FetchRegression, DemoRegularSessionGivesMainsPlan) {
  const std::string urdf = shellQuote(sourcePath("data/robots/fetch/fetch.urdf"));
  const std::string db = dir_ + "/coarse.bpdb";
  ASSERT_EQ(runApp(std::string(BUILD_DB_APP) + " --urdf " + urdf +
                   " --torso 0.38 --step 0.8 --xyz-res 0.2 --rpy-res 0.5 --quiet --out " +
                   shellQuote(db))
                .exit_code,
            0);
  const AppRun run =
      runApp(std::string(PLAN_SESSION_APP) + " " +
             shellQuote(sourcePath("data/sessions/demo_regular")) + " --db " + shellQuote(db) +
             " --border-step 0 --reach-tolerance 0,0 --quiet --out " + shellQuote(dir_ + "/demo"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json plan = readJson(dir_ + "/demo/plan.json");
  // The plan document (docs/schema/plan.schema.json) lists a static scheme's plan once, where
  // main listed its 12 identical rounds: each of main's rounds is compared with it.
  const json& rounds = plan["rounds"];
  const json& want = expected_["demo_regular"]["rounds"];
  const bool is_static = plan["static"].get<bool>();
  ASSERT_EQ(rounds.size(), is_static ? 1u : want.size());
  for (size_t r = 0; r < want.size(); ++r) {
    const json& got = rounds[is_static ? 0 : r]["plan"];
    expectSameStops(want[r]["stops"], got["stops"], "demo_regular round " + std::to_string(r));
    EXPECT_NEAR(got["route_length"].get<double>(), want[r]["route_length"].get<double>(), 1e-12);
  }
}

}  // namespace
}  // namespace baseplan::test
