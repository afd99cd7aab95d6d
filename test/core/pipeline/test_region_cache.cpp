// Region cache: a warm run reads every tray from disk and gives the masks of a cold run; moving
// one tray recomputes the trays whose key covers it (that tray at least, never a tray whose key
// is unchanged) and gives the masks of a cold run on the moved scenario; keys react to the IK
// method and the margin, and a corrupt entry is recomputed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "baseplan/pipeline/region_cache.h"
#include "baseplan/scene/scenario_loader.h"
#include "test_utils/test_paths.h"

namespace baseplan::pipeline {
namespace {

// Same cells (by lattice position) in every tray and object mask.
void expectSameMasks(const region::RegionSet& a, const region::RegionSet& b) {
  ASSERT_EQ(a.trays.size(), b.trays.size());
  ASSERT_EQ(a.objects.size(), b.objects.size());
  const auto cells = [](const region::RegionSet& r, const grid::RegionMask& m) {
    std::set<std::pair<long, long>> out;
    for (int c = 0; c < m.size(); ++c)
      if (m.test(c)) {
        const Eigen::Vector2d p = r.grid.cellCentre(c);
        out.insert({std::lround(p.x() / r.grid.step), std::lround(p.y() / r.grid.step)});
      }
    return out;
  };
  for (size_t t = 0; t < a.trays.size(); ++t) {
    EXPECT_EQ(a.trays[t].tray_id, b.trays[t].tray_id);
    EXPECT_EQ(cells(a, a.trays[t].mask), cells(b, b.trays[t].mask)) << a.trays[t].tray_id;
    EXPECT_EQ(cells(a, a.trays[t].domain), cells(b, b.trays[t].domain)) << a.trays[t].tray_id;
  }
  for (size_t o = 0; o < a.objects.size(); ++o)
    EXPECT_EQ(cells(a, a.objects[o].mask), cells(b, b.objects[o].mask))
        << a.objects[o].tray_id << "/" << a.objects[o].object_id;
  EXPECT_EQ(a.status, b.status);
}

class RegionCacheTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = new scene::Scenario(
        scene::loadScenario(::baseplan::test::sourcePath("data/scenarios/paper_row9.yaml")));
    DatabaseOptions d;
    d.joint_step = 1.0;
    d.xyz_resolution = 0.2;
    d.rpy_resolution = 0.6;
    resources_ = new PlanningResources(loadPlanningResources(*scenario_, d));
  }
  static region::RegionOptions options() {
    region::RegionOptions o;
    o.grid_step = 0.06;
    o.trays = {0, 1, 2, 8};
    return o;
  }
  static RegionIkOptions analytic() {
    RegionIkOptions ik;
    ik.method = RegionIk::kAnalytic;
    ik.free_joint_step = 0.2;
    return ik;
  }
  static scene::Scenario* scenario_;
  static PlanningResources* resources_;
};
scene::Scenario* RegionCacheTest::scenario_ = nullptr;
PlanningResources* RegionCacheTest::resources_ = nullptr;

TEST_F(RegionCacheTest, WarmRunReadsEveryTrayAndMovingOneRecomputesOnlyChangedKeys) {
  RegionCacheOptions cache;
  cache.dir = ::baseplan::test::makeTempDir("region_cache");
  const ScenarioRegionContext context(*scenario_, *resources_, analytic());
  const region::RegionSet cold = context.compute(options());
  ASSERT_EQ(cold.status, region::RegionStatus::kOk) << cold.message;

  RegionCacheReport first, second;
  const region::RegionSet a = computeRegionsCached(context, options(), cache, &first);
  EXPECT_EQ(first.trays_computed, 4);
  EXPECT_EQ(first.trays_from_cache, 0);
  expectSameMasks(cold, a);
  const region::RegionSet b = computeRegionsCached(context, options(), cache, &second);
  EXPECT_EQ(second.trays_computed, 0);
  EXPECT_EQ(second.trays_from_cache, 4);
  expectSameMasks(cold, b);

  // tray9 (index 8) moved by 5 cm along the bench: its key changes, tray1 and tray2 (4 m and
  // 3.5 m away, beyond twice the reach) keep theirs.
  scene::Scenario moved = *scenario_;
  moved.trays[8].X_MapTray.translation().y() -= 0.05;
  const ScenarioRegionContext moved_context(moved, *resources_, analytic());
  for (int t : {0, 1})
    EXPECT_EQ(trayRegionKey(context, options(), t), trayRegionKey(moved_context, options(), t));
  EXPECT_NE(trayRegionKey(context, options(), 8), trayRegionKey(moved_context, options(), 8));
  RegionCacheReport third;
  const region::RegionSet c = computeRegionsCached(moved_context, options(), cache, &third);
  EXPECT_GE(third.trays_computed, 1);
  EXPECT_GE(third.trays_from_cache, 2);
  expectSameMasks(moved_context.compute(options()), c);
}

TEST_F(RegionCacheTest, KeysFollowTheIkMethodAndTheMarginAndACorruptEntryIsRecomputed) {
  const ScenarioRegionContext analytic_context(*scenario_, *resources_, analytic());
  RegionIkOptions refined;
  refined.method = RegionIk::kQueryRefined;
  const ScenarioRegionContext refined_context(*scenario_, *resources_, refined);
  EXPECT_NE(trayRegionKey(analytic_context, options(), 0),
            trayRegionKey(refined_context, options(), 0));
  scene::Scenario padded = *scenario_;
  padded.robot.padding += 0.001;
  const ScenarioRegionContext padded_context(padded, *resources_, analytic());
  EXPECT_NE(trayRegionKey(analytic_context, options(), 0),
            trayRegionKey(padded_context, options(), 0));

  RegionCacheOptions cache;
  cache.dir = ::baseplan::test::makeTempDir("region_cache_corrupt");
  region::RegionOptions one = options();
  one.trays = {0};
  RegionCacheReport report;
  const region::RegionSet cold = computeRegionsCached(analytic_context, one, cache, &report);
  const std::string entry = cache.dir + "/regions/" + trayRegionKey(analytic_context, one, 0) + ".bpreg";
  ASSERT_TRUE(std::filesystem::exists(entry));
  std::filesystem::resize_file(entry, 20);  // truncated
  const region::RegionSet again = computeRegionsCached(analytic_context, one, cache, &report);
  EXPECT_EQ(report.trays_computed, 1);
  expectSameMasks(cold, again);
}

}  // namespace
}  // namespace baseplan::pipeline
