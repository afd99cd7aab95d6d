// Region cache: a warm run reads every tray from disk and gives the masks of a cold run; moving
// one tray recomputes that tray and exactly the trays whose recorded dependencies (examined volume,
// primitives hit) involve its old or new geometry — on paper_row9 only the moved tray — and gives
// the masks of a cold run on the moved scenario; a box placed where a tray's free checks looked recomputes that tray; keys react to the
// IK method and the margin, and a corrupt entry is recomputed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include <sys/stat.h>

#include "baseplan/pipeline/region_cache.h"
#include "baseplan/region/region_diagnosis.h"
#include "baseplan/scene/collision_primitives.h"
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
    o.trays = {0, 2, 3, 4, 5};
    return o;
  }
  // Coarse steps (the sweep's and the border search's) keep the runs short; what is tested is the
  // cache, not the regions' completeness.
  static RegionIkOptions analytic() {
    RegionIkOptions ik;
    ik.method = RegionIk::kAnalytic;
    ik.free_joint_step = 0.2;
    ik.border_free_joint_step = 0.01;
    return ik;
  }
  static scene::Scenario* scenario_;
  static PlanningResources* resources_;
};
scene::Scenario* RegionCacheTest::scenario_ = nullptr;
PlanningResources* RegionCacheTest::resources_ = nullptr;

// The trays (indices) whose recorded dependencies (a cold run with record_queries on `context`)
// involve one of `changed` (primitives of the scene before and after a change, Map frame): their
// examined volume meets it, or one of their queries hit it.
std::set<int> traysDependingOn(const ScenarioRegionContext& context, region::RegionOptions o,
                               const std::vector<scene::CollisionPrimitive>& changed) {
  o.record_queries = true;
  const region::RegionSet r = context.compute(o);
  const std::vector<scene::CollisionPrimitive> prims = scene::collisionPrimitives(context.scenario());
  std::set<int> out;
  for (size_t i = 0; i < r.trays.size(); ++i) {
    for (const scene::CollisionPrimitive& p : changed) {
      Eigen::Vector3d lo, hi;
      p.bounds(lo, hi);
      if (r.records[i].meets(lo, hi)) out.insert(r.trays[i].tray);
    }
    for (int k : r.records[i].hits())
      for (const scene::CollisionPrimitive& p : changed)
        if (k < static_cast<int>(prims.size()) && prims[k].id == p.id &&
            prims[k].X_MapPrimitive.isApprox(p.X_MapPrimitive, 0.0))
          out.insert(r.trays[i].tray);
  }
  return out;
}

std::vector<scene::CollisionPrimitive> primitivesOfTray(const scene::Scenario& s, int tray) {
  std::vector<scene::CollisionPrimitive> out;
  for (const scene::CollisionPrimitive& p : scene::collisionPrimitives(s))
    if (p.id.rfind(s.trays[tray].id + "/", 0) == 0) out.push_back(p);
  return out;
}

std::set<int> recomputedTrays(const ScenarioRegionContext& context,
                              const RegionCacheReport& report) {
  std::set<int> out;
  for (const std::string& line : report.recomputed)
    out.insert(context.scenario().trayIndex(line.substr(0, line.find(':'))));
  return out;
}

TEST_F(RegionCacheTest, WarmRunReadsEveryTrayAndMovingOneRecomputesWhatDependedOnIt) {
  RegionCacheOptions cache;
  cache.dir = ::baseplan::test::makeTempDir("region_cache");
  const ScenarioRegionContext context(*scenario_, *resources_, analytic());
  const region::RegionSet cold = context.compute(options());
  ASSERT_EQ(cold.status, region::RegionStatus::kOk) << cold.message;

  RegionCacheReport first, second;
  const region::RegionSet a = computeRegionsCached(context, options(), cache, &first);
  EXPECT_EQ(first.trays_computed, 5);
  EXPECT_EQ(first.trays_from_cache, 0);
  EXPECT_EQ(first.recomputed.size(), 5u);
  expectSameMasks(cold, a);
  const region::RegionSet b = computeRegionsCached(context, options(), cache, &second);
  EXPECT_EQ(second.trays_computed, 0);
  EXPECT_EQ(second.trays_from_cache, 5);
  expectSameMasks(cold, b);

  // tray5 (index 4, mid-row) moved by 5 cm along the bench: its own key changes; every other tray
  // is recomputed exactly when its recorded dependencies meet tray5's old or new primitives.
  scene::Scenario moved = *scenario_;
  moved.trays[4].X_MapTray.translation().y() += 0.05;
  const ScenarioRegionContext moved_context(moved, *resources_, analytic());
  EXPECT_NE(trayRegionKey(context, options(), 4), trayRegionKey(moved_context, options(), 4));
  for (int t : {0, 2, 3, 5, 8})
    EXPECT_EQ(trayRegionKey(context, options(), t), trayRegionKey(moved_context, options(), t));
  std::vector<scene::CollisionPrimitive> changed = primitivesOfTray(*scenario_, 4);
  for (const auto& p : primitivesOfTray(moved, 4)) changed.push_back(p);
  region::RegionOptions others = options();
  others.trays = {0, 2, 3, 5};
  std::set<int> expected = traysDependingOn(context, others, changed);
  expected.insert(4);
  RegionCacheReport third;
  const region::RegionSet c = computeRegionsCached(moved_context, options(), cache, &third);
  EXPECT_EQ(recomputedTrays(moved_context, third), expected);
  EXPECT_EQ(third.trays_computed, static_cast<int>(expected.size()));
  EXPECT_TRUE(expected.count(0) == 0) << "tray1, 2 m away, depends on tray5";
  // Its neighbours, 0.1 m away, did not depend on it either: where their queries collided with a
  // tray part and with the bench, the bench was recorded (collision_primitives.h).
  EXPECT_EQ(expected, std::set<int>{4});
  expectSameMasks(moved_context.compute(options()), c);

  // A box dropped on the floor in front of tray1, where the robot stands: tray1's free base
  // checks examined that volume, so tray1 is recomputed (and equals a cold run).
  scene::Scenario boxed = moved;
  scene::BoxShape box;
  box.id = "crate";
  box.X_MapBox.translation() = Eigen::Vector3d(0.1, -2.0, 0.1);
  box.size = Eigen::Vector3d(0.2, 0.2, 0.2);
  boxed.boxes.push_back(box);
  const ScenarioRegionContext boxed_context(boxed, *resources_, analytic());
  RegionCacheReport fourth;
  const region::RegionSet d = computeRegionsCached(boxed_context, options(), cache, &fourth);
  EXPECT_EQ(recomputedTrays(boxed_context, fourth).count(0), 1u);
  for (const std::string& line : fourth.recomputed) {
    if (line.rfind("tray1:", 0) == 0) {
      EXPECT_NE(line.find("crate"), std::string::npos) << line;
    }
  }
  expectSameMasks(boxed_context.compute(options()), d);
}

// An object no base position reaches is explained the same whether its tray's regions were
// computed or read from the cache: the diagnosis runs on the regions afterwards.
TEST_F(RegionCacheTest, AnUnreachableObjectIsExplainedTheSameFromTheCache) {
  // A 2 cm lid 1 cm above the parts of tray index 2, over the whole tray.
  scene::Scenario lidded = *scenario_;
  const scene::Tray& tray = lidded.trays[2];
  double top = 0.0;
  for (const scene::TrayObject& o : tray.objects)
    top = std::max(top, o.X_TrayObject.translation().z() + 0.5 * o.size.z());
  scene::BoxShape lid;
  lid.id = "lid";
  lid.X_MapBox = tray.X_MapTray * Eigen::Translation3d(0, 0, top + 0.02);
  lid.size = {tray.size.x(), tray.size.y(), 0.02};
  lidded.boxes.push_back(lid);
  const ScenarioRegionContext context(lidded, *resources_, analytic());
  RegionCacheOptions cache;
  cache.dir = ::baseplan::test::makeTempDir("region_cache_why");
  region::RegionSet cold = context.compute(options());
  ASSERT_EQ(cold.status, region::RegionStatus::kUnreachableObject) << cold.message;
  region::explainEmptyRegions(context.problem(), cold);
  RegionCacheReport first, second;
  region::RegionSet computed = computeRegionsCached(context, options(), cache, &first);
  region::RegionSet read = computeRegionsCached(context, options(), cache, &second);
  ASSERT_EQ(first.trays_computed, 5);
  ASSERT_EQ(second.trays_from_cache, 5);
  region::explainEmptyRegions(context.problem(), computed);
  region::explainEmptyRegions(context.problem(), read);
  EXPECT_NE(cold.message.find("in tray \"" + tray.id + "\""), std::string::npos) << cold.message;
  EXPECT_NE(cold.message.find("; why: "), std::string::npos) << cold.message;
  EXPECT_NE(cold.message.find(" with lid"), std::string::npos) << cold.message;
  EXPECT_EQ(computed.message, cold.message);
  EXPECT_EQ(read.message, cold.message);
}

TEST_F(RegionCacheTest, KeysFollowTheIkMethodAndTheMarginAndACorruptEntryIsRecomputed) {
  const ScenarioRegionContext analytic_context(*scenario_, *resources_, analytic());
  RegionIkOptions refined;
  refined.method = RegionIk::kQueryRefined;
  const ScenarioRegionContext refined_context(*scenario_, *resources_, refined);
  EXPECT_NE(trayRegionKey(analytic_context, options(), 0),
            trayRegionKey(refined_context, options(), 0));
  // The grasp tolerance at the reach limit, each of its two values.
  for (int which = 0; which < 2; ++which) {
    RegionIkOptions exact = analytic();
    (which == 0 ? exact.reach_position_tolerance : exact.reach_orientation_tolerance) = 0;
    const ScenarioRegionContext c(*scenario_, *resources_, exact);
    EXPECT_NE(trayRegionKey(analytic_context, options(), 0), trayRegionKey(c, options(), 0));
  }
  scene::Scenario padded = *scenario_;
  padded.robot.padding += 0.001;
  const ScenarioRegionContext padded_context(padded, *resources_, analytic());
  EXPECT_NE(trayRegionKey(analytic_context, options(), 0),
            trayRegionKey(padded_context, options(), 0));
  // The gripper: which joints open, their closed gap, the tool frame's axes (the IK's targets).
  scene::Scenario one_finger = *scenario_;
  one_finger.robot.gripper.finger_joints = std::vector<std::string>{"l_gripper_finger_joint"};
  scene::Scenario gap = *scenario_;
  gap.robot.gripper.closed_gap += 0.001;
  scene::Scenario axes = *scenario_;
  axes.robot.gripper.closing_axis = -axes.robot.gripper.closing_axis;
  for (const scene::Scenario* changed : {&one_finger, &gap, &axes}) {
    const ScenarioRegionContext c(*changed, *resources_, analytic());
    EXPECT_NE(trayRegionKey(analytic_context, options(), 0), trayRegionKey(c, options(), 0));
  }
  const ScenarioRegionContext same(scene::Scenario(*scenario_), *resources_, analytic());
  EXPECT_EQ(trayRegionKey(analytic_context, options(), 0), trayRegionKey(same, options(), 0));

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

TEST_F(RegionCacheTest, ACacheThatCannotBeReadOrWrittenCostsTimeNotThePlan) {
  const ScenarioRegionContext context(*scenario_, *resources_, analytic());
  region::RegionOptions two = options();
  two.trays = {0, 2};
  const region::RegionSet reference = context.compute(two);
  const std::string key0 = trayRegionKey(context, two, 0), key2 = trayRegionKey(context, two, 2);
  RegionCacheOptions cache;
  RegionCacheReport report;
  // The cache's regions folder is a regular file: nothing can be stored, the regions stand.
  cache.dir = ::baseplan::test::makeTempDir("region_cache_file");
  std::ofstream(cache.dir + "/regions") << "not a folder";
  expectSameMasks(reference, computeRegionsCached(context, two, cache, &report));
  ASSERT_EQ(report.store_failures.size(), 1u);
  EXPECT_NE(report.store_failures[0].find("cannot create the region cache folder"),
            std::string::npos)
      << report.store_failures[0];
  // Tray 0's entry is a folder and tray 2's a FIFO (which would block a reader): both are
  // recomputed, the FIFO is replaced by the entry, the folder stays and is reported.
  cache.dir = ::baseplan::test::makeTempDir("region_cache_odd_entries");
  const std::string regions = cache.dir + "/regions/";
  std::filesystem::create_directories(regions + key0 + ".bpreg");
  ASSERT_EQ(::mkfifo((regions + key2 + ".bpreg").c_str(), 0600), 0);
  expectSameMasks(reference, computeRegionsCached(context, two, cache, &report));
  EXPECT_EQ(report.trays_computed, 2);
  ASSERT_EQ(report.recomputed.size(), 2u);
  EXPECT_NE(report.recomputed[0].find("not a regular file"), std::string::npos);
  EXPECT_NE(report.recomputed[1].find("not a regular file"), std::string::npos);
  ASSERT_EQ(report.store_failures.size(), 1u);
  EXPECT_EQ(
      report.store_failures[0].rfind("tray " + context.problem().trays[0].id + " not stored: ", 0),
      0u)
      << report.store_failures[0];
  EXPECT_TRUE(std::filesystem::is_directory(regions + key0 + ".bpreg"));
  EXPECT_TRUE(std::filesystem::is_regular_file(regions + key2 + ".bpreg"));
  // The next run reads tray 2 from the cache.
  computeRegionsCached(context, two, cache, &report);
  EXPECT_EQ(report.trays_from_cache, 1);
}

}  // namespace
}  // namespace baseplan::pipeline
