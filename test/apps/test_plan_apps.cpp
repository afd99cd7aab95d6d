// plan_scenario and tray_design, end to end on a small bench scenario with a coarse database built
// here (joint step 0.6 rad, voxels 0.2 m / 0.5 rad) and a 0.05 m base grid.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "app_runner.h"
#include "baseplan/reach/reachability_db.h"
#include "baseplan/robot/robot_model.h"
#include "test_utils/test_paths.h"

namespace baseplan::test {
namespace {

using nlohmann::json;

std::string trayYaml(const std::string& id, double y, double z = 0.56) {
  std::string s = "  - id: " + id + "\n    pose: [0.62, " + std::to_string(y) + ", " +
                  std::to_string(z) + ", 0, 0, -1.5707963267948966]\n    objects:\n";
  s += "      - {id: o1, pose: [-0.08, 0.0, 0.025], size: [0.04, 0.06, 0.05]}\n";
  s += "      - {id: o2, pose: [0.08, 0.0, 0.025], size: [0.04, 0.06, 0.05]}\n";
  return s;
}

// Three trays on a bench: 1 and 2 are 0.5 m apart, 3 is 3.75 m further (beyond the coarse
// database's inflated reach from any stop that serves 1 or 2).
std::string scenarioYaml(bool unreachable = false) {
  std::string s =
      "name: small_row\nrobot:\n  urdf: " + sourcePath("data/robots/fetch/fetch.urdf") +
      "\n  allowed_collisions: " + sourcePath("data/robots/fetch/allowed_collisions.yaml") +
      "\n  torso_height: 0.0\n"
      "grasps: {max_opening: 0.1, clearance: 0.01, depth: 0.02, top_down: true, "
      "yaw_count: 1, side: false, max_grasps: 1}\n"
      "tables:\n  - {id: bench, pose: [0.75, 1.5, 0.55], size: [0.6, 8.0], leg: 0}\n";
  if (unreachable) {
    // A tray on a 2.5 m high shelf-top: out of reach from every base position.
    s += "  - {id: high, pose: [0.75, -0.5, 2.50], size: [0.6, 0.6], leg: 0}\ntrays:\n";
    s += trayYaml("tray1", -0.5, 2.51);
  } else {
    s += "trays:\n" + trayYaml("tray1", -0.25) + trayYaml("tray2", 0.25) + trayYaml("tray3", 4.0);
  }
  s += "start: [-0.5, -1.0, 0.0]\ngoal: [-0.5, 4.5, 0.0]\nsigma: 0.05\n";
  return s;
}

class PlanApps : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = makeTempDir("baseplan_plan_apps");
    db_ = dir_ + "/coarse.bpdb";
    const auto model = robot::RobotModel::fromUrdfFile(sourcePath("data/robots/fetch/fetch.urdf"));
    reach::DbBuildOptions o;
    o.joint_step = 0.6;
    o.voxels.xyz_resolution = 0.2;
    o.voxels.rpy_resolution = 0.5;
    reach::ReachabilityDb::build(model, o)->save(db_);
    std::ofstream(dir_ + "/small.yaml") << scenarioYaml();
    std::ofstream(dir_ + "/unreachable.yaml") << scenarioYaml(true);
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }
  static std::string plan(const std::string& scenario, const std::string& args) {
    return std::string(PLAN_APP) + " --scenario " + shellQuote(dir_ + "/" + scenario) + " --db " +
           shellQuote(db_) + " --ik query_neighbourhood --grid-step 0.05 " + args;
  }
  static std::string dir_, db_;
};
std::string PlanApps::dir_, PlanApps::db_;

TEST_F(PlanApps, PlanCoversEveryTrayOnceFromInsideItsIntersection) {
  const std::string out = dir_ + "/all";
  const AppRun run = runApp(plan("small.yaml", "--scheme all --monte-carlo 20 --out " + out));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.err, ::testing::HasSubstr("regions:"));
  // Last line: the stage timings.
  const json t = json::parse(run.lastLine());
  for (const char* k : {"regions_s", "explore_intersections_s", "robust_positions_s",
                        "stop_selection_s", "shortest_path_s"})
    EXPECT_GE(t.at(k).get<double>(), 0.0) << k;
  EXPECT_TRUE(std::filesystem::file_size(out + "/plan.png") > 100);
  std::ifstream in(out + "/plan.json");
  const json p = json::parse(in);
  EXPECT_EQ(p.at("scheme"), "Reg/ALL");
  const auto& grid = p.at("grid");
  const double ox = grid.at("origin")[0], oy = grid.at("origin")[1], step = grid.at("step");
  const int nx = grid.at("nx");
  std::map<int, std::set<int>> masks;  // tray index -> member cells
  for (const auto& m : p.at("round0_tray_masks"))
    masks[m.at("tray").get<int>()] = m.at("cells").get<std::set<int>>();
  ASSERT_EQ(masks.size(), 3u);
  // Every target tray served exactly once; each stop's centre is a member of every served tray's
  // region, and at least sigma (0.05) deep: its neighbours one radius away in x and y are members.
  std::multiset<std::string> served;
  const auto stops = p.at("stops");
  ASSERT_GE(stops.size(), 2u);
  for (const auto& s : stops) {
    const double x = s.at("position")[0], y = s.at("position")[1];
    const double r = s.at("inscribed_radius");
    EXPECT_GE(r, 0.05);
    const auto cell = [&](double px, double py) {
      return static_cast<int>(std::lround((py - oy) / step)) * nx +
             static_cast<int>(std::lround((px - ox) / step));
    };
    for (std::size_t k = 0; k < s.at("trays").size(); ++k) {
      const int tray = s.at("trays")[k];
      served.insert(s.at("tray_ids")[k].get<std::string>());
      EXPECT_EQ(s.at("object_ids")[k], json({"o1", "o2"}));
      const auto& m = masks.at(tray);
      EXPECT_TRUE(m.count(cell(x, y))) << "stop outside tray " << tray;
      for (const auto& d : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
        EXPECT_TRUE(m.count(cell(x + d.first * (r - 1e-9), y + d.second * (r - 1e-9))));
    }
  }
  EXPECT_EQ(served, (std::multiset<std::string>{"tray1", "tray2", "tray3"}));
  // Trays 1 and 2 (0.5 m apart) share a stop, tray 3 has its own: two stops.
  EXPECT_EQ(stops.size(), 2u);
  // The route: start -> stops -> goal; its length is the polyline's.
  const auto poly = p.at("plan").at("polyline");
  EXPECT_NEAR(poly.front()[0].get<double>(), -0.5, 1e-9);
  EXPECT_NEAR(poly.back()[1].get<double>(), 4.5, 1e-9);
  double len = 0;
  for (std::size_t i = 0; i + 1 < poly.size(); ++i)
    len += std::hypot(poly[i + 1][0].get<double>() - poly[i][0].get<double>(),
                      poly[i + 1][1].get<double>() - poly[i][1].get<double>());
  EXPECT_NEAR(p.at("route_length").get<double>(), len, 1e-6);
  // Monte Carlo: the off-grid test agrees with the region at the planned centres.
  const auto& mc = p.at("monte_carlo").at(0);
  EXPECT_EQ(mc.at("trials"), 20);
  for (const auto& s : mc.at("stops")) EXPECT_TRUE(s.at("centre_ok_without_error").get<bool>());
}

TEST_F(PlanApps, UpdateTPlansOneRoundPerObject) {
  const AppRun run = runApp(plan("small.yaml", "--scheme updateT --out " + dir_ + "/t"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::ifstream in(dir_ + "/t/plan.json");
  const json p = json::parse(in);
  EXPECT_EQ(p.at("scheme"), "Reg/updateT");
  ASSERT_EQ(p.at("rounds").size(), 2u);
  for (const auto& r : p.at("rounds")) {
    const int round = r.at("round");
    for (const auto& s : r.at("plan").at("stops"))
      for (const auto& objs : s.at("object_ids"))  // identity pairing order: o1, then o2
        EXPECT_EQ(objs, json({round == 0 ? "o1" : "o2"}));
  }
}

TEST_F(PlanApps, UpdateStopsStaticKeepsReg_ALLsStopCount) {
  const AppRun all = runApp(plan("small.yaml", "--scheme all --out " + dir_ + "/sa"));
  ASSERT_EQ(all.exit_code, 0) << all.err;
  const AppRun run =
      runApp(plan("small.yaml", "--scheme updateT --update-stops static --out " + dir_ + "/st"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::ifstream in_all(dir_ + "/sa/plan.json"), in(dir_ + "/st/plan.json");
  const json a = json::parse(in_all), p = json::parse(in);
  EXPECT_EQ(p.at("update_stops"), "static");
  const size_t budget = a.at("rounds")[0].at("plan").at("stops").size();
  EXPECT_EQ(p.at("stop_budget"), budget);
  for (const auto& r : p.at("rounds")) {
    EXPECT_LE(r.at("plan").at("stops").size(), budget);
    EXPECT_GE(r.at("robustness").get<double>(), a.at("rounds")[0].at("robustness").get<double>());
  }
  // A value outside an option's choices is bad input (3), as every refused value (cli/cli.h).
  EXPECT_EQ(runApp(plan("small.yaml", "--update-stops most --out " + dir_ + "/x")).exit_code, 3);
}

// plan.json holds no wall-clock time (the Monte Carlo seconds and stage timings are in
// timings.json): two runs, and 1 or 2 threads, give the same bytes.
TEST_F(PlanApps, PlanJsonIsByteIdenticalAcrossRunsAndThreads) {
  auto slurp = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string args = "--scheme updateR --monte-carlo 20 --threads ";
  ASSERT_EQ(runApp(plan("small.yaml", args + "1 --out " + dir_ + "/d1")).exit_code, 0);
  ASSERT_EQ(runApp(plan("small.yaml", args + "1 --out " + dir_ + "/d2")).exit_code, 0);
  ASSERT_EQ(runApp(plan("small.yaml", args + "2 --out " + dir_ + "/d3")).exit_code, 0);
  const std::string a = slurp(dir_ + "/d1/plan.json");
  EXPECT_EQ(a, slurp(dir_ + "/d2/plan.json"));
  EXPECT_EQ(a, slurp(dir_ + "/d3/plan.json"));
  EXPECT_EQ(a.find("timings"), std::string::npos);
  EXPECT_EQ(a.find("\"seconds\""), std::string::npos);
  const json t = json::parse(slurp(dir_ + "/d1/timings.json"));
  EXPECT_EQ(t.at("monte_carlo_s").size(), json::parse(a).at("monte_carlo").size());
  EXPECT_GE(t.at("regions_s").get<double>(), 0.0);
}

TEST_F(PlanApps, ExitCodes) {
  EXPECT_EQ(runApp(std::string(PLAN_APP) + " --help").exit_code, 0);
  EXPECT_EQ(runApp(std::string(PLAN_APP)).exit_code, 2);  // --scenario and --out missing
  EXPECT_EQ(runApp(plan("small.yaml", "--scheme best --out " + dir_ + "/x")).exit_code, 3);
  EXPECT_EQ(runApp(plan("small.yaml", "--grid-step -1 --out " + dir_ + "/x")).exit_code, 3);
  const AppRun missing = runApp(plan("missing.yaml", "--out " + dir_ + "/x"));
  EXPECT_EQ(missing.exit_code, 3);
  EXPECT_THAT(missing.err, ::testing::HasSubstr("error:"));
  const AppRun nodb =
      runApp(std::string(PLAN_APP) + " --scenario " + shellQuote(dir_ + "/small.yaml") + " --db " +
             shellQuote(dir_ + "/nothing.bpdb") + " --out " + dir_ + "/x");
  EXPECT_EQ(nodb.exit_code, 3);
  const AppRun none = runApp(plan("unreachable.yaml", "--out " + dir_ + "/u"));
  EXPECT_EQ(none.exit_code, 4) << none.err;
  EXPECT_EQ(runApp(std::string(TRAY_DESIGN_APP) + " --scenario x --step 0").exit_code, 3);
}

TEST_F(PlanApps, TrayDesignFindsTheLargestRobustSpacing) {
  const AppRun run = runApp(std::string(TRAY_DESIGN_APP) + " --scenario " +
                            shellQuote(dir_ + "/small.yaml") + " --db " + shellQuote(db_) +
                            " --tray tray1 --ik query_neighbourhood --grid-step 0.05 --from 0.5 "
                            "--to 2.5 --step 2.0");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json j = json::parse(run.lastLine());
  ASSERT_EQ(j.at("rows").size(), 2u);
  const auto& near = j.at("rows")[0];
  const auto& far = j.at("rows")[1];
  EXPECT_GE(near.at("radius").get<double>(), 0.05);
  EXPECT_EQ(far.at("cells_both"), 0);
  EXPECT_DOUBLE_EQ(j.at("largest_spacing").get<double>(), 0.5);
}

// random_schemes' status follows plan_session's rule: "partial" exactly when a round leaves a
// tray out or the levels the scheme plans on dropped grasp groups (Rand/ALL: the full level;
// Rand/updateR: every level), and the drops are listed.
void expectStatusByPlanSessionsRule(const json& j) {
  for (const char* scheme : {"Rand/ALL", "Rand/updateR"}) {
    const json& r = j[scheme];
    bool uncovered = false;
    for (const auto& why : r["uncovered_per_round"]) uncovered = uncovered || !why.empty();
    size_t level_drops = 0;
    for (size_t l = 0; l < j["levels"].size(); ++l)
      if (l == 0 || std::string(scheme) == "Rand/updateR")
        level_drops += j["levels"][l]["dropped"].size();
    EXPECT_EQ(r["dropped"].size(), level_drops) << scheme;
    const std::string want = r["stops_per_round"].empty() ? "no_plan"
                             : (uncovered || level_drops > 0) ? "partial"
                                                               : "planned";
    EXPECT_EQ(r["status"], want) << scheme << ": " << r.dump();
    for (const auto& d : r["dropped"]) {
      EXPECT_EQ(d["kind"], "grasp_groups");
      EXPECT_EQ(d["count"].get<size_t>(), d["object_ids"].size());
      EXPECT_FALSE(d["reason"].get<std::string>().empty());
    }
  }
}

TEST_F(PlanApps, RandomSchemesPlanTheBinsOfEveryFillLevel) {
  // The three trays as random bins at two fill levels. Rand/ALL plans on the full level's bin
  // regions with plan::runRandomScheme; the plan_session pipeline planned the same masks (the AND
  // of the bin's grasp groups) with the regular ALL scheme: the two must agree.
  const std::string out = dir_ + "/random";
  const AppRun run =
      runApp(std::string(RANDOM_SCHEMES_APP) + " --scenario " + shellQuote(dir_ + "/small.yaml") +
             " --db " + shellQuote(db_) + " --out " + shellQuote(out) +
             " --levels 1,0.5 --parts 16 --captures 2 --grid-step 0.05"
             " --ik query_neighbourhood");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json j = json::parse(run.lastLine());
  ASSERT_EQ(j["levels"].size(), 2u);
  EXPECT_TRUE(std::filesystem::exists(out + "/level_100/session.yaml"));
  EXPECT_TRUE(std::filesystem::exists(out + "/level_50/session.yaml"));
  EXPECT_NEAR(j["Rand/ALL"]["average_robustness"].get<double>(),
              j["levels"][0]["static_plan_robustness"].get<double>(), 1e-9);
  // Two objects per tray: two rounds; the first on the full level, the second on the half one.
  ASSERT_EQ(j["Rand/updateR"]["robustness_per_round"].size(), 2u);
  EXPECT_NEAR(j["Rand/updateR"]["robustness_per_round"][0].get<double>(),
              j["Rand/ALL"]["average_robustness"].get<double>(), 1e-9);
  EXPECT_GT(j["Rand/ALL"]["average_robustness"].get<double>(), 0.0);
  // Per round, the trays left out and why: none in a complete plan, a reason each otherwise.
  ASSERT_EQ(j["Rand/updateR"]["uncovered_per_round"].size(), 2u);
  for (const auto& why : j["Rand/updateR"]["uncovered_per_round"])
    for (const auto& m : why) EXPECT_FALSE(m.get<std::string>().empty());
  if (j["Rand/ALL"]["message"].get<std::string>().empty()) {
    EXPECT_TRUE(j["Rand/ALL"]["uncovered_per_round"][0].empty());
  }
  expectStatusByPlanSessionsRule(j);
  // Bad levels: usage of the input, exit 3 with the field named.
  const AppRun bad =
      runApp(std::string(RANDOM_SCHEMES_APP) + " --scenario " + shellQuote(dir_ + "/small.yaml") +
             " --db " + shellQuote(db_) + " --out " + shellQuote(out + "_bad") + " --levels 0.5,1");
  EXPECT_EQ(bad.exit_code, 3);
  EXPECT_THAT(bad.err, ::testing::HasSubstr("--levels"));
}


TEST_F(PlanApps, RandomSchemesIsPartialWhenGraspGroupsAreDropped) {
  // paper_exp1's bins, one capture per level: grasp groups against the far walls are reachable
  // from no base position (plan_session drops them). The schemes must not say "planned".
  const std::string out = dir_ + "/random_exp1";
  const std::string exp1 = ::baseplan::test::sourcePath("data/scenarios/paper_exp1.yaml");
  const AppRun run = runApp(std::string(RANDOM_SCHEMES_APP) + " --scenario " + shellQuote(exp1) +
                            " --out " + shellQuote(out) +
                            " --levels 1,0.5 --parts 12 --captures 1 --grid-step 0.05 --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json j = json::parse(run.lastLine());
  ASSERT_FALSE(j["levels"][0]["dropped"].empty()) << "this case is meant to drop grasp groups";
  expectStatusByPlanSessionsRule(j);
  EXPECT_EQ(j["Rand/ALL"]["status"], "partial");
  EXPECT_EQ(j["Rand/updateR"]["status"], "partial");
  // The full level's drops are the ones plan_session finds on that recorded session.
  const std::string again = dir_ + "/random_exp1_level_100_plan";
  const AppRun session = runApp(std::string(PLAN_SESSION_APP) + " " +
                                shellQuote(out + "/level_100") + " --out " + shellQuote(again) +
                                " --grid-step 0.05 --no-cache --quiet");
  ASSERT_EQ(session.exit_code, 0) << session.err;
  std::ifstream plan_file(again + "/plan.json");
  const json plan = json::parse(plan_file);
  json session_drops = json::array(), scheme_drops = json::array();
  for (const auto& d : plan["dropped"])
    if (d["kind"] == "grasp_groups") session_drops.push_back({d["tray_id"], d["object_ids"]});
  for (const auto& d : j["Rand/ALL"]["dropped"])
    scheme_drops.push_back({d["tray_id"], d["object_ids"]});
  EXPECT_EQ(scheme_drops, session_drops);
  EXPECT_EQ(j["levels"][0]["dropped"].size(), session_drops.size());
  std::cerr << "Rand/ALL " << j["Rand/ALL"]["status"] << " with " << session_drops.size()
            << " drop(s); Rand/updateR " << j["Rand/updateR"]["status"] << " with "
            << j["Rand/updateR"]["dropped"].size() << "\n";
}

}  // namespace
}  // namespace baseplan::test
