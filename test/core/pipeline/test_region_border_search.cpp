// The border search of region growing (RegionProblem::border_ik, made from
// RegionIkOptions::border_free_joint_step): with a coarse free-joint step the analytic IK misses
// cells whose collision-free free-joint windows fall between its samples. With the border search
//  - every cell of the coarse regions stays (it only adds);
//  - every added (object, cell) has a witness that is an exact, collision-free solution, checked
//    independently of the builder: FK of the witness equals the grasp pose computed here from the
//    tray, object and grasp poses and the cell's base pose (1e-6 m, 1e-6 rad), and the checker's
//    full test (nothing skipped, a fresh scratch) accepts it;
//  - of the cells a fine step finds everywhere, fewer are missing than without it.
// No reachability database is loaded: the analytic IK needs none (DatabaseOptions::needed).
#include <gtest/gtest.h>

#include "baseplan/common/pose.h"
#include "baseplan/pipeline/scenario_regions.h"
#include "baseplan/robot/kinematics.h"
#include "baseplan/scene/scenario_loader.h"
#include "test_utils/test_paths.h"

namespace baseplan::pipeline {
namespace {

struct Regions {
  region::RegionSet regions;
  std::shared_ptr<const ScenarioRegionContext> context;
};

Regions compute(const scene::Scenario& scenario, const PlanningResources& resources, double step,
            double border_step) {
  RegionIkOptions ik;
  ik.method = RegionIk::kAnalytic;
  ik.free_joint_step = step;
  ik.border_free_joint_step = border_step;
  Regions run;
  run.context = std::make_shared<ScenarioRegionContext>(scenario, resources, ik);
  region::RegionOptions o;
  o.grid_step = 0.04;
  o.trays = {0, 4};
  o.keep_witnesses = true;
  run.regions = run.context->compute(o);
  return run;
}

// (object, cell) pairs of `a` that `b` lacks (same grid: same scenario, trays and step).
int missing(const region::RegionSet& a, const region::RegionSet& b) {
  int n = 0;
  for (size_t o = 0; o < a.objects.size(); ++o)
    for (int c = 0; c < a.grid.size(); ++c) n += a.objects[o].mask.test(c) && !b.objects[o].mask.test(c);
  return n;
}

TEST(RegionBorderSearch, AddsOnlyExactCollisionFreeCellsAndRecoversFineStepCells) {
  const scene::Scenario scenario =
      scene::loadScenario(::baseplan::test::sourcePath("data/scenarios/paper_row9.yaml"));
  DatabaseOptions d;
  d.needed = false;
  const PlanningResources resources = loadPlanningResources(scenario, d);
  ASSERT_EQ(resources.db, nullptr);

  const Regions coarse = compute(scenario, resources, 0.4, 0.0);
  const Regions bordered = compute(scenario, resources, 0.4, 0.05);
  const Regions fine = compute(scenario, resources, 0.05, 0.0);
  ASSERT_EQ(coarse.regions.grid.size(), bordered.regions.grid.size());
  ASSERT_EQ(coarse.regions.grid.size(), fine.regions.grid.size());
  ASSERT_EQ(coarse.regions.objects.size(), bordered.regions.objects.size());
  EXPECT_EQ(coarse.regions.counts.border_searches, 0u);
  EXPECT_GT(bordered.regions.counts.border_searches, 0u);
  EXPECT_GT(bordered.regions.counts.border_found, 0u);
  EXPECT_LE(bordered.regions.counts.border_found, bordered.regions.counts.border_searches);

  // Only adds.
  EXPECT_EQ(missing(coarse.regions, bordered.regions), 0);

  // Every added cell: exact and collision-free, checked here.
  const region::RegionProblem& p = bordered.context->problem();
  const auto& checker = bordered.context->checker();
  auto scratch = checker.makeScratch();
  const robot::RobotModel& model = *resources.model;
  int added = 0;
  for (size_t o = 0; o < bordered.regions.objects.size(); ++o) {
    const region::ObjectRegion& orr = bordered.regions.objects[o];
    const region::ObjectTask& task = p.trays[orr.tray].objects[orr.object];
    for (const auto& [cell, w] : orr.witnesses) {
      if (coarse.regions.objects[o].mask.test(cell)) continue;
      ++added;
      const region::TrayRegion* tr = nullptr;
      for (const auto& t : bordered.regions.trays)
        if (t.tray == orr.tray) tr = &t;
      ASSERT_NE(tr, nullptr);
      const Eigen::Vector2d xy = bordered.regions.grid.cellCentre(cell);
      const Eigen::Isometry3d X_MapBase = region::basePose(p, xy.x(), xy.y(), tr->yaw);
      ASSERT_GE(w.grasp, 0);
      const Eigen::Isometry3d X_BaseGrasp = X_MapBase.inverse() * p.trays[orr.tray].X_MapTray *
                                            task.X_TrayObject *
                                            task.grasps.grasps[w.grasp].X_ObjectGrasp;
      const Eigen::Isometry3d fk = robot::tipPose(model, w.q);
      EXPECT_LT((fk.translation() - X_BaseGrasp.translation()).norm(), 1e-6)
          << orr.object_id << " cell " << cell;
      EXPECT_LT(Eigen::AngleAxisd(fk.linear().transpose() * X_BaseGrasp.linear()).angle(), 1e-6)
          << orr.object_id << " cell " << cell;
      validity::GraspContext context;
      context.target_object = task.global_index;
      context.opening_width = task.grasps.grasps[w.grasp].opening_width;
      EXPECT_TRUE(checker.isBaseCollisionFree(X_MapBase, *scratch));
      EXPECT_TRUE(checker.isArmCollisionFree(X_MapBase, w.q, ik::kNoConfigId, context, *scratch))
          << orr.object_id << " cell " << cell;
    }
  }
  EXPECT_GT(added, 0);

  // Closer to the fine step's regions.
  const int without = missing(fine.regions, coarse.regions);
  const int with = missing(fine.regions, bordered.regions);
  EXPECT_GT(without, 0);
  EXPECT_LT(with, without);
  std::printf("(object, cell) pairs of the 0.05 rad regions missing at 0.4 rad: %d without the "
              "border search, %d with it (0.05 rad); %d added, %llu border searches\n",
              without, with, added,
              static_cast<unsigned long long>(bordered.regions.counts.border_searches));
}

}  // namespace
}  // namespace baseplan::pipeline
