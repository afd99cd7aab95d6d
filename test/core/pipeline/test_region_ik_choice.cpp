// chooseRegionIk: the analytic IK on an arm with its structure (Fetch), the fall-back to
// query_refined with the reason on an arm without it (Fetch with its wrist roll moved off the
// forearm line by 1 cm), and the line the tools print for the database methods.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "baseplan/pipeline/region_ik.h"
#include "test_utils/fetch_model.h"
#include "test_utils/test_paths.h"

namespace baseplan::pipeline {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;


TEST(RegionIkChoice, AnalyticOnFetchNamesItsJoints) {
  const auto model = test::fetchWithTorso(0.0);
  const RegionIkChoice c = chooseRegionIk(*model, RegionIk::kAnalytic);
  EXPECT_EQ(c.method, RegionIk::kAnalytic);
  EXPECT_FALSE(c.fell_back);
  EXPECT_THAT(c.line, StartsWith("IK: analytic (closed form on fetch's arm, base_link -> "
                                 "gripper_link: free joint shoulder_pan_joint, shoulder "
                                 "shoulder_lift_joint/upperarm_roll_joint, elbow elbow_flex_joint"));
}

TEST(RegionIkChoice, FallsBackToTheDatabaseWithoutASphericalWrist) {
  const std::string moved = ::baseplan::test::fetchUrdfWithWristMoved();
  ASSERT_FALSE(moved.empty());
  const auto model = robot::RobotModel::fromUrdfString(moved, {}, "moved_wrist.urdf");
  const RegionIkChoice c = chooseRegionIk(*model, RegionIk::kAnalytic);
  EXPECT_EQ(c.method, RegionIk::kQueryRefined);
  EXPECT_TRUE(c.fell_back);
  EXPECT_THAT(c.line, StartsWith("IK: query_refined (the analytic IK does not apply to fetch's arm"));
  EXPECT_THAT(c.line, HasSubstr("spherical wrist"));
  EXPECT_THAT(c.line, HasSubstr("falling back to the reachability database"));
  EXPECT_TRUE(regionIkNeedsDatabase(c.method));
}

TEST(RegionIkChoice, DatabaseMethodsAreKept) {
  const auto model = test::fetchWithTorso(0.0);
  for (RegionIk ik : {RegionIk::kQuery, RegionIk::kQueryRefined, RegionIk::kKdl}) {
    const RegionIkChoice c = chooseRegionIk(*model, ik);
    EXPECT_EQ(c.method, ik);
    EXPECT_FALSE(c.fell_back);
    EXPECT_THAT(c.line, StartsWith(std::string("IK: ") + toString(ik) + " (fetch's arm"));
  }
}

}  // namespace
}  // namespace baseplan::pipeline
