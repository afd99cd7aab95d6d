// Every tool, one table: --help exits 0 and states the exit codes; an unknown option or a missing
// required argument exits 2; a missing or unreadable input file exits 3 with a message naming the
// file; a bad value of an option exits 3 (or 2 where it is a usage error) naming the option. The
// tools' paths come from the build (APP_DIR).
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "app_runner.h"
#include "test_utils/test_paths.h"

namespace baseplan::test {
namespace {

struct Case {
  std::string tool;
  std::string args;      ///< after the tool's path
  int exit_code;         ///< expected
  std::string mentions;  ///< expected in stderr ("" : anything)
};

std::string app(const std::string& tool) { return std::string(APP_DIR) + "/" + tool; }

const std::vector<std::string>& tools() {
  static const std::vector<std::string> t = {
      "build_reachability_db", "query_reachability", "compute_regions", "plan_scenario",
      "plan_session",          "record_session",     "tray_design",     "random_schemes",
      "fit_cuboids",           "graspability_overlay", "generate_allowed_collisions"};
  return t;
}

TEST(ExitCodes, HelpExitsZeroAndStatesTheExitCodes) {
  for (const std::string& tool : tools()) {
    const AppRun run = runApp(app(tool) + " --help");
    EXPECT_EQ(run.exit_code, 0) << tool;
    EXPECT_NE(run.out.find("Exit codes: 0 success"), std::string::npos) << tool << ": " << run.out;
    EXPECT_NE(run.out.find("3 bad input"), std::string::npos) << tool;
  }
}

TEST(ExitCodes, UnknownOptionAndMissingArgumentAreUsageErrors) {
  for (const std::string& tool : tools()) {
    EXPECT_EQ(runApp(app(tool) + " --no-such-option 1").exit_code, 2) << tool;
    EXPECT_EQ(runApp(app(tool)).exit_code, 2) << tool << " without its required arguments";
  }
}

TEST(ExitCodes, BadInputNamesTheFileOrOption) {
  const std::string dir = makeTempDir("baseplan_exit_codes");
  const std::string missing = dir + "/missing.yaml";
  const std::string garbage = dir + "/garbage.yaml";
  std::ofstream(garbage) << "trays: [unclosed\n";
  const std::string urdf = sourcePath("data/robots/fetch/fetch.urdf");
  const std::string scenario = sourcePath("data/scenarios/paper_exp1.yaml");
  const std::string out = dir + "/out";
  const std::vector<Case> cases = {
      {"build_reachability_db", "--urdf " + missing + " --out " + out + "/db.bpdb", 3, missing},
      {"build_reachability_db", "--urdf " + urdf + " --out " + out + "/db.bpdb --step -1", 3,
       "joint_step"},
      {"query_reachability", "--db " + missing + " --urdf " + urdf + " --pose 0.7 0 0.9 0 0 0", 3,
       missing},
      {"compute_regions", "--scenario " + missing + " --out " + out, 3, missing},
      {"compute_regions", "--scenario " + garbage + " --out " + out, 3, garbage},
      {"compute_regions", "--scenario " + scenario + " --out " + out + " --db " + missing, 3,
       missing},
      {"plan_scenario", "--scenario " + missing + " --out " + out, 3, missing},
      {"plan_scenario", "--scenario " + scenario + " --out " + out + " --grid-step 0", 2,
       "--grid-step"},
      {"plan_session", missing + " --out " + out, 3, missing},
      {"record_session", "--scenario " + missing + " --out " + out, 3, missing},
      {"tray_design", "--scenario " + missing, 3, missing},
      {"tray_design", "--scenario " + scenario + " --step 0", 2, "--step"},
      {"random_schemes", "--scenario " + scenario + " --db " + missing + " --out " + out, 3,
       missing},
      {"random_schemes", "--scenario " + scenario + " --db x --out " + out + " --levels 0.5", 3,
       "--levels"},
      {"fit_cuboids", "--depth " + missing + " --width 640 --height 480 --fx 500 --fy 500 --cx 320 "
                      "--cy 240",
       3, missing},
      {"fit_cuboids", "--depth " + missing + " --intrinsics " + missing, 3, missing},
      {"graspability_overlay", "--depth " + missing + " --intr " + missing + " --out " + out +
                                   "/o.png",
       3, missing},
      {"generate_allowed_collisions", "--urdf " + missing + " --out " + out + "/a.yaml", 3,
       missing},
  };
  for (const Case& c : cases) {
    const AppRun run = runApp(app(c.tool) + " " + c.args);
    EXPECT_EQ(run.exit_code, c.exit_code) << c.tool << " " << c.args << "\n" << run.err;
    EXPECT_NE(run.err.find(c.mentions), std::string::npos)
        << c.tool << " " << c.args << ": stderr does not name " << c.mentions << ":\n"
        << run.err;
  }
}

}  // namespace
}  // namespace baseplan::test
