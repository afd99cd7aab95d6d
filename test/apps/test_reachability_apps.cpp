// build_reachability_db and query_reachability, end to end on a coarse database.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app_runner.h"
#include "baseplan/common/pose.h"
#include "baseplan/common/error.h"
#include "baseplan/reach/joint_grid.h"
#include "baseplan/reach/reachability_db.h"
#include "baseplan/reach/voxel_grid.h"
#include "baseplan/robot/kinematics.h"
#include "test_utils/test_paths.h"

namespace baseplan::test {
namespace {

using ::testing::HasSubstr;

class ReachabilityApps : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = makeTempDir("baseplan_apps");
    db_ = dir_ + "/coarse.bpdb";
    build_ = runApp(std::string(BUILD_DB_APP) + " --urdf " + shellQuote(urdf()) +
                    " --step 0.8 --xyz-res 0.2 --rpy-res 0.5 --quiet --out " + shellQuote(db_));
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }
  static std::string urdf() { return sourcePath("data/robots/fetch/fetch.urdf"); }
  static std::string query(const std::string& args) {
    return std::string(QUERY_APP) + " --urdf " + shellQuote(urdf()) + " --db " + shellQuote(db_) +
           " " + args;
  }
  static std::string dir_, db_;
  static AppRun build_;
};
std::string ReachabilityApps::dir_, ReachabilityApps::db_;
AppRun ReachabilityApps::build_;

TEST_F(ReachabilityApps, BuildPrintsItsFiguresLast) {
  ASSERT_EQ(build_.exit_code, 0) << build_.err;
  const auto line = nlohmann::json::parse(build_.lastLine());
  // 5 4 8 6 8 6 8 samples at 0.8 rad.
  EXPECT_EQ(line.at("poses").get<long>(), 5L * 4 * 8 * 6 * 8 * 6 * 8);
  EXPECT_GT(line.at("voxels").get<long>(), 1000);
  EXPECT_EQ(line.at("bytes").get<std::uintmax_t>(), std::filesystem::file_size(db_));
  EXPECT_GT(line.at("peak_rss_mb").get<double>(), 0.0);
  EXPECT_GE(line.at("seconds").get<double>(), 0.0);
}

TEST_F(ReachabilityApps, DatabaseOptionsHaveTheOtherToolsNamesAndTheOldOnesAsAliases) {
  // --db-step/--db-xyz/--db-rpy (the names compute_regions & co. use) build the same file as the
  // older --step/--xyz-res/--rpy-res the suite's database was built with.
  ASSERT_EQ(build_.exit_code, 0) << build_.err;
  const std::string again = dir_ + "/coarse_new_names.bpdb";
  const AppRun run = runApp(std::string(BUILD_DB_APP) + " --urdf " + shellQuote(urdf()) +
                            " --db-step 0.8 --db-xyz 0.2 --db-rpy 0.5 --quiet --out " +
                            shellQuote(again));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  auto bytes = [](const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  };
  const std::string a = bytes(db_), b = bytes(again);
  EXPECT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b) << a.size() << " vs " << b.size() << " bytes";
  const AppRun help = runApp(std::string(BUILD_DB_APP) + " --help");
  for (const char* name : {"--db-step,--step", "--db-xyz,--xyz-res", "--db-rpy,--rpy-res"})
    EXPECT_THAT(help.out, HasSubstr(name));
}

TEST_F(ReachabilityApps, QueryReturnsConfigurationsInsideTheVoxel) {
  ASSERT_EQ(build_.exit_code, 0) << build_.err;
  // A pose the grid reaches exactly: the FK of one of its configurations, which the query must
  // return.
  const auto model = robot::RobotModel::fromUrdfFile(urdf());
  const reach::JointGrid grid = reach::JointGrid::forModel(*model, 0.8);
  const reach::ConfigIndex index = 123457;
  const Pose6 target = fromIsometry(robot::tipPose(*model, grid.decode(index)));
  char pose[256];
  std::snprintf(pose, sizeof pose, "--pose %.17g %.17g %.17g %.17g %.17g %.17g --refine", target.x,
                target.y, target.z, target.roll, target.pitch, target.yaw);
  const AppRun run = runApp(query(pose));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto out = nlohmann::json::parse(run.out);
  EXPECT_EQ(out.at("frame"), "base_link");
  EXPECT_EQ(out.at("joint_names").size(), 7u);
  ASSERT_GT(out.at("count").get<int>(), 0);
  reach::VoxelGrid voxels;
  voxels.xyz_resolution = 0.2;
  voxels.rpy_resolution = 0.5;
  reach::VoxelCoords v;
  for (int d = 0; d < 6; ++d) v.c[d] = out.at("voxel").at("coords")[d].get<int>();
  EXPECT_EQ(v.c, voxels.coordsOf(target).c);
  bool found = false;
  for (const auto& c : out.at("configurations")) {
    found = found || c.at("index").get<reach::ConfigIndex>() == index;
    const auto p = c.at("fk_pose").get<std::array<double, 6>>();
    EXPECT_TRUE(voxels.contains(v, Pose6::fromArray(p)));
    const auto& refined = c.at("refined");
    if (refined.at("status") == "converged") {
      EXPECT_LT(refined.at("position_error").get<double>(), 1e-6);
    }
  }
  EXPECT_TRUE(found) << "the configuration whose pose was queried is missing";
}

TEST_F(ReachabilityApps, UsageAndInputErrorsHaveTheirExitCodes) {
  EXPECT_EQ(runApp(std::string(BUILD_DB_APP) + " --help").exit_code, 0);
  EXPECT_EQ(runApp(std::string(QUERY_APP) + " --help").exit_code, 0);
  EXPECT_EQ(runApp(std::string(BUILD_DB_APP) + " --step").exit_code, 2);
  EXPECT_EQ(runApp(query("--pose 1 2 3")).exit_code, 2);
  const AppRun missing = runApp(std::string(QUERY_APP) + " --db /nonexistent.bpdb --urdf " +
                                shellQuote(urdf()) + " --pose 0.6 0 0.8 0 0.5 0.5");
  EXPECT_EQ(missing.exit_code, 3);
  EXPECT_THAT(missing.err, HasSubstr("/nonexistent.bpdb: file: expected a regular reachability database file, got no such file"));
  const AppRun foreign = runApp(query("--torso 0.2 --pose 0.6 0 0.8 0 0.5 0.5"));
  EXPECT_EQ(foreign.exit_code, 3);
  EXPECT_THAT(foreign.err, HasSubstr("built for another robot"));
  const AppRun bad_step = runApp(std::string(BUILD_DB_APP) + " --urdf " + shellQuote(urdf()) +
                                 " --step -1 --out " + shellQuote(dir_ + "/x.bpdb"));
  EXPECT_EQ(bad_step.exit_code, 3);
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/x.bpdb"));
}


// --robot R without --urdf builds for the URDF R's urdf: key names; --urdf overrides it; the log
// names the file and who named it. Reference: which robot model each database loads with (the
// file records the URDF's hash; ReachabilityDb::load refuses another URDF's model).
TEST(ReachabilityAppsRobot, TheUrdfComesFromTheRobotsDescriptionUnlessGiven) {
  namespace fs = std::filesystem;
  const std::string dir = makeTempDir("baseplan_apps_robot");
  const std::string fetch = sourcePath("data/robots/fetch/fetch.urdf");
  // Another URDF text (a trailing comment): the same chain, another URDF hash.
  const std::string other = dir + "/other.urdf";
  {
    std::ifstream in(fetch);
    std::ofstream out(other);
    out << in.rdbuf() << "<!-- another copy -->\n";
  }
  std::string keys;
  {
    std::ifstream in(sourcePath("data/robots/fetch/robot.yaml"));
    std::string line;
    while (std::getline(in, line))
      if (line.rfind("urdf:", 0) != 0 && line.rfind("allowed_collisions:", 0) != 0) keys += line + "\n";
  }
  const std::string robot = dir + "/robot.yaml";
  std::ofstream(robot) << "urdf: other.urdf\n" << keys;
  const std::string build = std::string(BUILD_DB_APP) + " --step 0.8 --xyz-res 0.2 --rpy-res 0.5";
  robot::RobotModelOptions torso0;
  torso0.fixed_joint_values["torso_lift_joint"] = 0.0;
  const auto model_other = robot::RobotModel::fromUrdfFile(other, torso0);
  const auto model_fetch = robot::RobotModel::fromUrdfFile(fetch, torso0);
  ASSERT_NE(model_other->hash(), model_fetch->hash());

  const AppRun by_key = runApp(build + " --robot " + shellQuote(robot) + " --out " +
                               shellQuote(dir + "/key.bpdb"));
  ASSERT_EQ(by_key.exit_code, 0) << by_key.err;
  EXPECT_THAT(by_key.err, HasSubstr("URDF: " + other + " (from " + robot + " (urdf:))"));
  EXPECT_NO_THROW(reach::ReachabilityDb::load(dir + "/key.bpdb", model_other));
  EXPECT_THROW(reach::ReachabilityDb::load(dir + "/key.bpdb", model_fetch), InputError);

  const AppRun by_flag = runApp(build + " --robot " + shellQuote(robot) + " --urdf " +
                                shellQuote(fetch) + " --out " + shellQuote(dir + "/flag.bpdb"));
  ASSERT_EQ(by_flag.exit_code, 0) << by_flag.err;
  EXPECT_THAT(by_flag.err, HasSubstr("URDF: " + fetch + " (from --urdf)"));
  EXPECT_NO_THROW(reach::ReachabilityDb::load(dir + "/flag.bpdb", model_fetch));
  EXPECT_THROW(reach::ReachabilityDb::load(dir + "/flag.bpdb", model_other), InputError);

  const AppRun neither = runApp(build + " --quiet --out " + shellQuote(dir + "/none.bpdb"));
  EXPECT_EQ(neither.exit_code, 3);
  EXPECT_THAT(neither.err, HasSubstr("--urdf: expected a URDF file (or --robot naming a "
                                     "description with a urdf: key), got none"));
  EXPECT_FALSE(fs::exists(dir + "/none.bpdb"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace baseplan::test
