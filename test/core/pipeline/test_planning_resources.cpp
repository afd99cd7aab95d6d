// loadPlanningResources: a missing cache file is built once and saved, then loaded; a file for
// another robot is refused (never rebuilt over); an in-memory build without a path.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "baseplan/common/error.h"
#include "baseplan/pipeline/planning_resources.h"
#include "test_utils/fetch_model.h"
#include "test_utils/test_paths.h"

namespace baseplan::pipeline {
namespace {

using ::testing::HasSubstr;

std::shared_ptr<const robot::RobotModel> fetch(double torso = 0.0) {
  return test::fetchWithTorso(torso);
}

DatabaseOptions coarse(const std::string& path) {
  DatabaseOptions o;
  o.path = path;
  o.build_if_missing = true;
  o.joint_step = 0.6;
  o.xyz_resolution = 0.2;
  o.rpy_resolution = 0.5;
  return o;
}

TEST(PlanningResources, BuildsAMissingCacheFileThenLoadsIt) {
  const std::string dir = test::makeTempDir("baseplan_cache");
  const std::string path = dir + "/sub/fetch.bpdb";
  std::vector<std::string> notices;
  DatabaseOptions o = coarse(path);
  o.notice = [&](const std::string& s) { notices.push_back(s); };
  const PlanningResources first = loadPlanningResources(fetch(), o);
  EXPECT_TRUE(first.db_built);
  EXPECT_TRUE(std::filesystem::exists(path));
  const PlanningResources second = loadPlanningResources(fetch(), o);
  EXPECT_FALSE(second.db_built);
  EXPECT_EQ(second.db->voxelKeys(), first.db->voxelKeys());
  ASSERT_EQ(notices.size(), 2u);
  EXPECT_THAT(notices[0], HasSubstr("not found"));
  EXPECT_THAT(notices[1], HasSubstr("loading"));
  // A database for another robot is refused, not rebuilt over.
  EXPECT_THROW(loadPlanningResources(fetch(0.2), o), InputError);
  // Without build_if_missing a missing file is an error, not a build.
  DatabaseOptions strict = coarse(dir + "/other.bpdb");
  strict.build_if_missing = false;
  EXPECT_THROW(loadPlanningResources(fetch(), strict), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir + "/other.bpdb"));
  std::filesystem::remove_all(dir);
}

TEST(PlanningResources, WithoutAPathBuildsInMemoryAndRefusesBadOptions) {
  DatabaseOptions o = coarse("");
  const PlanningResources r = loadPlanningResources(fetch(), o);
  EXPECT_TRUE(r.db_built);
  EXPECT_GT(r.db->poseCount(), 0u);
  o.joint_step = 0;
  EXPECT_THROW(loadPlanningResources(fetch(), o), InputError);
  EXPECT_THROW(loadPlanningResources(std::shared_ptr<const robot::RobotModel>(), coarse("")),
               InputError);
}

}  // namespace
}  // namespace baseplan::pipeline
