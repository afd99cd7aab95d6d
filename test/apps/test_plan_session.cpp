// plan_session end to end on the bundled demo_regular session (coarse databases): it perceives and
// plans, and every kind of bad session gives its exit code, a message naming the problem and no
// output folder.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "app_runner.h"
#include "test_utils/test_paths.h"

namespace baseplan::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class PlanSession : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = makeTempDir("baseplan_plan_session");
    db_ = dir_ + "/coarse.bpdb";
    foreign_db_ = dir_ + "/foreign.bpdb";
    const std::string urdf = shellQuote(sourcePath("data/robots/fetch/fetch.urdf"));
    const std::string coarse = " --step 0.8 --xyz-res 0.2 --rpy-res 0.5 --quiet --urdf " + urdf;
    // The bundled sessions' robot holds the torso at 0.38 m (their scenario.yaml).
    ASSERT_EQ(
        runApp(std::string(BUILD_DB_APP) + coarse + " --torso 0.38 --out " + shellQuote(db_))
            .exit_code,
        0);
    ASSERT_EQ(
        runApp(std::string(BUILD_DB_APP) + coarse + " --torso 0.2 --out " + shellQuote(foreign_db_))
            .exit_code,
        0);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  // A private copy of the bundled session, to damage.
  std::string copySession(const std::string& name) {
    const std::string to = dir_ + "/" + name;
    fs::remove_all(to);
    fs::copy(sourcePath("data/sessions/demo_regular"), to, fs::copy_options::recursive);
    // The scenario copy refers to the robot by a path relative to data/sessions/demo_regular.
    std::ifstream in(to + "/scenario.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    text = std::regex_replace(text, std::regex(R"((\.\./)+robots/fetch/)"),
                              sourcePath("data/robots/fetch") + "/");
    std::ofstream(to + "/scenario.yaml") << text;
    return to;
  }
  AppRun plan(const std::string& session, const std::string& out, const std::string& db) {
    return runApp(std::string(PLAN_SESSION_APP) + " " + shellQuote(session) + " --out " +
                  shellQuote(out) + " --db " + shellQuote(db) + " --grid-step 0.05 --quiet");
  }
  static std::string dir_, db_, foreign_db_;
};
std::string PlanSession::dir_, PlanSession::db_, PlanSession::foreign_db_;

TEST_F(PlanSession, PerceivesEveryTrayAndWritesTheReport) {
  const std::string session = copySession("ok");
  const std::string out = dir_ + "/out_ok";
  const AppRun run = plan(session, out, db_);
  // A coarse database may not find a robust plan: 0 (planned) or 4 (no feasible plan), never else.
  ASSERT_TRUE(run.exit_code == 0 || run.exit_code == 4) << run.exit_code << "\n" << run.err;
  for (const char* f : {"plan.json", "timings.json", "plan.png", "report.html", ".baseplan-result"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  const auto j = nlohmann::json::parse(std::ifstream(out + "/plan.json"));
  ASSERT_EQ(j.at("perception").size(), 4u);
  for (const auto& t : j.at("perception")) {
    EXPECT_TRUE(t.at("ok").get<bool>()) << t.at("message");
    // The tags put each tray within 1 cm and 1 degree of its nominal (here: true) pose.
    EXPECT_LT(t.at("correction_m").get<double>(), 0.01);
    EXPECT_LT(t.at("correction_rad").get<double>(), 1.0 * M_PI / 180);
    EXPECT_EQ(t.at("boxes").size(), 12u) << t.at("tray");  // paper_exp1: 12 boxes per tray
  }
  EXPECT_TRUE(fs::exists(out + "/overlays"));
  const auto line = nlohmann::json::parse(run.lastLine());
  // 0 for a plan (planned, or partial with what is dropped listed), 4 for none.
  EXPECT_EQ(line.at("status") == "planned" || line.at("status") == "partial", run.exit_code == 0);
  EXPECT_EQ(j.at("status"), line.at("status"));
  EXPECT_EQ(j.at("status") == "partial", !j.at("dropped").empty());
  // The unified plan document: the session's trays, the stops with poses, and the waypoints.
  EXPECT_EQ(j.at("format"), "baseplan.plan");
  EXPECT_EQ(j.at("session"), "demo_regular");
  EXPECT_EQ(j.at("trays").size(), 4u);
  for (const auto& s : j.at("stops")) EXPECT_EQ(s.at("frame_id"), "map");
  if (!j.at("rounds").empty()) {
    EXPECT_TRUE(fs::exists(out + "/waypoints.yaml"));
  }
  // Human text on stderr, stdout holds the JSON line only.
  EXPECT_EQ(run.out.find("plan for"), std::string::npos) << run.out;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// plan.json holds no wall-clock time: the same session gives the same bytes on every run and with
// 1 or 2 threads; the timings are in timings.json beside it. The folder of a previous result is
// replaced; one with a file the tool did not write is refused and kept.
TEST_F(PlanSession, PlanJsonIsByteIdenticalAcrossRunsAndThreads) {
  const std::string session = copySession("det");
  auto run = [&](const std::string& out, int threads) {
    return runApp(std::string(PLAN_SESSION_APP) + " " + shellQuote(session) + " --out " +
                  shellQuote(out) + " --db " + shellQuote(db_) + " --grid-step 0.05 --quiet " +
                  "--threads " + std::to_string(threads));
  };
  const std::string a = dir_ + "/det_a", b = dir_ + "/det_b", c = dir_ + "/det_c";
  const AppRun ra = run(a, 1), rb = run(b, 1), rc = run(c, 2);
  for (const AppRun* r : {&ra, &rb, &rc}) ASSERT_TRUE(r->exit_code == 0 || r->exit_code == 4) << r->err;
  const std::string plan_a = slurp(a + "/plan.json");
  EXPECT_EQ(plan_a, slurp(b + "/plan.json")) << "two runs with 1 thread differ";
  EXPECT_EQ(plan_a, slurp(c + "/plan.json")) << "1 and 2 threads differ";
  const auto j = nlohmann::json::parse(plan_a);
  EXPECT_FALSE(j.contains("timings_s"));
  EXPECT_EQ(plan_a.find("\"seconds\""), std::string::npos);
  EXPECT_EQ(plan_a.find("timings"), std::string::npos);
  const auto t = nlohmann::json::parse(slurp(a + "/timings.json"));
  EXPECT_GE(t.at("seconds").at("perception").get<double>(), 0.0);
  // timings.json times every round; plan.json lists a static scheme's plan once (round 0).
  EXPECT_EQ(j.at("rounds").size(),
            j.at("static").get<bool>() ? 1u : t.at("scheme_stages_s").at("rounds").size());
  // The stdout line keeps its timings.
  EXPECT_TRUE(nlohmann::json::parse(ra.lastLine()).at("seconds").contains("total"));
  // A previous result is replaced (a run into "a" again), a foreign file makes it refused.
  ASSERT_EQ(run(a, 2).exit_code, ra.exit_code);
  EXPECT_EQ(slurp(a + "/plan.json"), plan_a);
  std::ofstream(a + "/notes.txt") << "mine";
  const AppRun refused = run(a, 1);
  EXPECT_EQ(refused.exit_code, 3);
  EXPECT_THAT(refused.err, HasSubstr("notes.txt"));
  EXPECT_THAT(refused.err, HasSubstr("--force"));
  EXPECT_EQ(slurp(a + "/plan.json"), plan_a);
  EXPECT_EQ(slurp(a + "/notes.txt"), "mine");
}

TEST_F(PlanSession, BadSessionsGiveTheirExitCodeAndLeaveNoOutput) {
  struct Case {
    std::string name, expected;
    std::function<void(const std::string&)> damage;
    bool foreign_db = false, truncated_db = false;
  };
  const std::vector<Case> cases = {
      {"missing_file", "tray1/tags.png",
       [](const std::string& s) { fs::remove(s + "/tray1/tags.png"); }},
      {"wrong_size", "expected 640 x 480",
       [](const std::string& s) {
         cv::imwrite(s + "/tray2/depth_0.png", cv::Mat(40, 30, CV_16UC1, cv::Scalar(800)));
       }},
      {"unknown_tray", "trayX",
       [](const std::string& s) {
         std::ifstream in(s + "/session.yaml");
         std::string text((std::istreambuf_iterator<char>(in)), {});
         text = std::regex_replace(text, std::regex("tray: tray3"), "tray: trayX");
         std::ofstream(s + "/session.yaml") << text;
       }},
      {"foreign_db", "built for another robot", [](const std::string&) {}, true},
      {"truncated_db", "truncated", [](const std::string&) {}, false, true},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string session = copySession(c.name);
    c.damage(session);
    std::string db = db_;
    if (c.foreign_db) db = foreign_db_;
    if (c.truncated_db) {
      db = dir_ + "/truncated.bpdb";
      fs::copy_file(db_, db, fs::copy_options::overwrite_existing);
      fs::resize_file(db, fs::file_size(db) / 2);
    }
    const std::string out = dir_ + "/out_" + c.name;
    const AppRun run = plan(session, out, db);
    EXPECT_EQ(run.exit_code, 3) << run.err;
    EXPECT_THAT(run.err, HasSubstr(c.expected));
    EXPECT_FALSE(fs::exists(out)) << "an output folder was left behind";
  }
  EXPECT_EQ(runApp(std::string(PLAN_SESSION_APP) + " --help").exit_code, 0);
  EXPECT_EQ(runApp(std::string(PLAN_SESSION_APP)).exit_code, 2);
}

}  // namespace
}  // namespace baseplan::test
