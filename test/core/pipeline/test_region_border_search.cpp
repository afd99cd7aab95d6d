// The border search of region growing (RegionProblem::border_ik, made from
// RegionIkOptions::border_free_joint_step): with a coarse free-joint step the analytic IK misses
// cells whose collision-free free-joint windows fall between its samples. With the border search
//  - every cell of the coarse regions stays (it only adds);
//  - every added (object, cell) has a witness that is an exact, collision-free solution, checked
//    independently of the builder: FK of the witness equals the grasp pose computed here from the
//    tray, object and grasp poses and the cell's base pose (1e-6 m, 1e-6 rad), and the checker's
//    full test (nothing skipped, a fresh scratch) accepts it;
//  - of the cells a fine step finds everywhere, fewer are missing than without it.
// These runs accept exact grasps only (reach tolerance 0, 0); the grasp tolerance at the reach
// limit is tested on its own (GraspToleranceOnlyAddsCellsWithinIt).
// Both scopes (region::BorderScope): every object region's ring, and the default, the tray
// regions' rings; for the latter, brute force over each final tray region's ring (every target
// object searched at every ring cell with the border solver alone, region::objectGraspableAt)
// confirms that no ring cell is reachable for all targets: the tray regions are closed.
// No reachability database is loaded: the analytic IK needs none (DatabaseOptions::needed).
#include <gtest/gtest.h>

#include <cmath>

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

// Exact grasps only unless a grasp tolerance at the reach limit is given (reach_p [m], reach_r
// [rad]; RegionIkOptions::reach_*_tolerance).
Regions compute(const scene::Scenario& scenario, const PlanningResources& resources, double step,
                double border_step, region::BorderScope scope = region::BorderScope::kObjectRegions,
                double reach_p = 0.0, double reach_r = 0.0) {
  RegionIkOptions ik;
  ik.method = RegionIk::kAnalytic;
  ik.free_joint_step = step;
  ik.border_free_joint_step = border_step;
  ik.border_scope = scope;
  ik.reach_position_tolerance = reach_p;
  ik.reach_orientation_tolerance = reach_r;
  Regions run;
  run.context = std::make_shared<ScenarioRegionContext>(scenario, resources, ik);
  region::RegionOptions o;
  o.grid_step = 0.04;
  o.trays = {0, 4};
  o.keep_witnesses = true;
  run.regions = run.context->compute(o);
  return run;
}

// The cell of `to` at the centre of cell c of `from` (same step; -1 when outside `to`). The grids
// of two runs differ when their sampling radii do (the grasp tolerance widens the reach bound).
int cellIn(const grid::BaseGrid& from, int c, const grid::BaseGrid& to) {
  return to.cellAt(from.cellCentre(c));
}
bool hasCell(const grid::RegionMask& mask, int c) { return c >= 0 && mask.test(c); }

// (object, cell) pairs of `a` that `b` lacks (same scenario, trays and step).
int missing(const region::RegionSet& a, const region::RegionSet& b) {
  int n = 0;
  for (size_t o = 0; o < a.objects.size(); ++o)
    for (int c = 0; c < a.grid.size(); ++c)
      n += a.objects[o].mask.test(c) && !hasCell(b.objects[o].mask, cellIn(a.grid, c, b.grid));
  return n;
}

// Tray cells of `a` that `b` lacks.
int missingTrayCells(const region::RegionSet& a, const region::RegionSet& b) {
  int n = 0;
  for (size_t t = 0; t < a.trays.size(); ++t)
    for (int c = 0; c < a.grid.size(); ++c)
      n += a.trays[t].mask.test(c) && !hasCell(b.trays[t].mask, cellIn(a.grid, c, b.grid));
  return n;
}

// Every (object, cell) of `bordered` that `coarse` lacks: its witness is an exact, collision-free
// solution (FK against the grasp pose computed here, within tol_p [m] and tol_r [rad]; the
// checker's full test). Returns how many; `inexact` (when given) counts those whose FK position is
// more than 1e-6 m from the grasp.
int expectAddedCellsExact(const Regions& bordered, const Regions& coarse,
                          const PlanningResources& resources, double tol_p = 1e-6,
                          double tol_r = 1e-6, int* inexact = nullptr) {
  const region::RegionProblem& p = bordered.context->problem();
  const auto& checker = bordered.context->checker();
  auto scratch = checker.makeScratch();
  const robot::RobotModel& model = *resources.model;
  int added = 0;
  for (size_t o = 0; o < bordered.regions.objects.size(); ++o) {
    const region::ObjectRegion& orr = bordered.regions.objects[o];
    const region::ObjectTask& task = p.trays[orr.tray].objects[orr.object];
    for (const auto& [cell, w] : orr.witnesses) {
      if (hasCell(coarse.regions.objects[o].mask,
                  cellIn(bordered.regions.grid, cell, coarse.regions.grid)))
        continue;
      ++added;
      const region::TrayRegion* tr = nullptr;
      for (const auto& t : bordered.regions.trays)
        if (t.tray == orr.tray) tr = &t;
      if (tr == nullptr) {
        ADD_FAILURE() << "no tray region for " << orr.tray_id;
        return added;
      }
      const Eigen::Vector2d xy = bordered.regions.grid.cellCentre(cell);
      const Eigen::Isometry3d X_MapBase = region::basePose(p, xy.x(), xy.y(), tr->yaw);
      EXPECT_GE(w.grasp, 0);
      if (w.grasp < 0) continue;
      const Eigen::Isometry3d X_BaseGrasp = X_MapBase.inverse() * p.trays[orr.tray].X_MapTray *
                                            task.X_TrayObject *
                                            task.grasps.grasps[w.grasp].X_ObjectGrasp;
      const Eigen::Isometry3d fk = robot::tipPose(model, w.q);
      const double position_error = (fk.translation() - X_BaseGrasp.translation()).norm();
      EXPECT_LT(position_error, tol_p) << orr.object_id << " cell " << cell;
      if (inexact) *inexact += position_error > 1e-6;
      EXPECT_LT(Eigen::AngleAxisd(fk.linear().transpose() * X_BaseGrasp.linear()).angle(), tol_r)
          << orr.object_id << " cell " << cell;
      validity::GraspContext context;
      context.target_object = task.global_index;
      context.opening_width = task.grasps.grasps[w.grasp].opening_width;
      EXPECT_TRUE(checker.isBaseCollisionFree(X_MapBase, *scratch));
      EXPECT_TRUE(checker.isArmCollisionFree(X_MapBase, w.q, ik::kNoConfigId, context, *scratch))
          << orr.object_id << " cell " << cell;
    }
  }
  return added;
}

struct Fixture {
  scene::Scenario scenario;
  PlanningResources resources;
};

Fixture loadRow9() {
  Fixture f;
  f.scenario = scene::loadScenario(::baseplan::test::sourcePath("data/scenarios/paper_row9.yaml"));
  DatabaseOptions d;
  d.needed = false;
  f.resources = loadPlanningResources(f.scenario, d);
  return f;
}

TEST(RegionBorderSearch, AddsOnlyExactCollisionFreeCellsAndRecoversFineStepCells) {
  const Fixture f = loadRow9();
  const scene::Scenario& scenario = f.scenario;
  const PlanningResources& resources = f.resources;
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
  const int added = expectAddedCellsExact(bordered, coarse, resources);
  EXPECT_GT(added, 0);

  // The off-grid test (region::objectGraspableAt, the Monte Carlo arrivals' test) accepts every
  // added cell at its centre, without a seed: it searches with the border solver too. So does the
  // execution check's predicate, which runs that search at the cells in or next to a region.
  {
    const region::RegionProblem& p = bordered.context->problem();
    auto scratch = p.checker->makeScratch();
    // Its seeds without their witnesses: no continuation, the cell's own witness would decide.
    region::RegionSet masks_only = bordered.regions;
    for (region::ObjectRegion& o : masks_only.objects) o.witnesses.clear();
    const plan::GraspablePredicate predicate = bordered.context->graspablePredicate(&masks_only);
    int tested = 0, refused = 0, refused_by_predicate = 0;
    for (size_t o = 0; o < bordered.regions.objects.size(); ++o) {
      const region::ObjectRegion& orr = bordered.regions.objects[o];
      const double yaw = p.trays[orr.tray].base_yaw;
      for (int c = 0; c < bordered.regions.grid.size(); ++c) {
        if (!orr.mask.test(c) || coarse.regions.objects[o].mask.test(c)) continue;
        const Eigen::Vector2d xy = bordered.regions.grid.cellCentre(c);
        ++tested;
        refused += !region::objectGraspableAt(p, region::basePose(p, xy.x(), xy.y(), yaw), orr.tray,
                                              orr.object, *scratch);
        refused_by_predicate += !predicate(xy, yaw, orr.tray, orr.object);
      }
    }
    EXPECT_EQ(tested, added);
    EXPECT_EQ(refused, 0) << "of " << tested << " cells the border search added";
    EXPECT_EQ(refused_by_predicate, 0) << "of " << tested << " cells the border search added";
  }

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

// The grasp tolerance at the reach limit (the defaults, 0.5 mm and 5 mrad) only adds cells, and
// every (object, cell) it adds has a collision-free witness whose tip is within it of the grasp
// (checked here as above) and that is not exact (else the exact run would have the cell).
TEST(RegionBorderSearch, GraspToleranceOnlyAddsCellsWithinIt) {
  const Fixture f = loadRow9();
  const RegionIkOptions defaults;
  const Regions exact =
      compute(f.scenario, f.resources, 0.05, 0.01, region::BorderScope::kTrayRegions);
  const Regions tolerant =
      compute(f.scenario, f.resources, 0.05, 0.01, region::BorderScope::kTrayRegions,
              defaults.reach_position_tolerance, defaults.reach_orientation_tolerance);
  EXPECT_EQ(missing(exact.regions, tolerant.regions), 0);
  EXPECT_EQ(missingTrayCells(exact.regions, tolerant.regions), 0);
  int inexact = 0;
  const int added =
      expectAddedCellsExact(tolerant, exact, f.resources, defaults.reach_position_tolerance + 1e-6,
                            defaults.reach_orientation_tolerance + 1e-6, &inexact);
  EXPECT_GT(added, 0);
  EXPECT_EQ(inexact, added);
  std::printf("grasp tolerance: %d (object, cell) pairs added\n", added);
}

TEST(RegionBorderSearch, TrayScopeClosesEveryTrayRegionAndAddsOnlyExactCells) {
  const Fixture f = loadRow9();
  const Regions coarse = compute(f.scenario, f.resources, 0.4, 0.0);
  const Regions bordered =
      compute(f.scenario, f.resources, 0.4, 0.05, region::BorderScope::kTrayRegions);
  const Regions by_object =
      compute(f.scenario, f.resources, 0.4, 0.05, region::BorderScope::kObjectRegions);
  const Regions fine = compute(f.scenario, f.resources, 0.05, 0.0);
  ASSERT_EQ(coarse.regions.grid.size(), bordered.regions.grid.size());
  EXPECT_GT(bordered.regions.counts.border_found, 0u);
  // Fewer searches than the object scope's (a failing ring cell costs one object's search).
  EXPECT_LT(bordered.regions.counts.border_searches, by_object.regions.counts.border_searches);

  EXPECT_EQ(missing(coarse.regions, bordered.regions), 0);
  EXPECT_EQ(missingTrayCells(coarse.regions, bordered.regions), 0);
  EXPECT_GT(expectAddedCellsExact(bordered, coarse, f.resources), 0);

  // Closed: at every cell next to a tray region (in its domain, outside it) some target object is
  // not graspable by the border solver's full search (asked here cell by cell, no ring logic, no
  // shared candidates, no continuation).
  region::RegionProblem brute = bordered.context->problem();
  brute.ik = brute.border_ik;
  ASSERT_NE(brute.ik, nullptr);
  auto scratch = brute.checker->makeScratch();
  const region::BaseGrid& grid = bordered.regions.grid;
  int ring = 0;
  for (const region::TrayRegion& tr : bordered.regions.trays) {
    for (int c = 0; c < grid.size(); ++c) {
      if (tr.mask.test(c) || !tr.domain.test(c)) continue;
      const int ix = grid.ix(c), iy = grid.iy(c);
      const bool next_to = (ix > 0 && tr.mask.test(grid.index(ix - 1, iy))) ||
                           (ix + 1 < grid.nx && tr.mask.test(grid.index(ix + 1, iy))) ||
                           (iy > 0 && tr.mask.test(grid.index(ix, iy - 1))) ||
                           (iy + 1 < grid.ny && tr.mask.test(grid.index(ix, iy + 1)));
      if (!next_to) continue;
      ++ring;
      const Eigen::Vector2d xy = grid.cellCentre(c);
      const Eigen::Isometry3d X_MapBase = region::basePose(brute, xy.x(), xy.y(), tr.yaw);
      bool all = true;
      for (int o : tr.target_objects) {
        const region::ObjectRegion* orr = bordered.regions.object(tr.tray, o);
        ASSERT_NE(orr, nullptr);
        if (orr->mask.test(c)) continue;
        if (!region::objectGraspableAt(brute, X_MapBase, tr.tray, o, *scratch)) {
          all = false;
          break;
        }
      }
      EXPECT_FALSE(all) << tr.tray_id << ": ring cell " << c << " is reachable for every target";
    }
  }
  EXPECT_GT(ring, 0);

  // Closer to the fine step's tray regions.
  const int without = missingTrayCells(fine.regions, coarse.regions);
  const int with = missingTrayCells(fine.regions, bordered.regions);
  EXPECT_GT(without, 0);
  EXPECT_LT(with, without);
  std::printf("tray cells of the 0.05 rad regions missing at 0.4 rad: %d without the border "
              "search, %d with it (tray scope, 0.05 rad; %llu searches, the object scope %llu); "
              "%d ring cells checked closed\n",
              without, with,
              static_cast<unsigned long long>(bordered.regions.counts.border_searches),
              static_cast<unsigned long long>(by_object.regions.counts.border_searches), ring);
}

}  // namespace
}  // namespace baseplan::pipeline
