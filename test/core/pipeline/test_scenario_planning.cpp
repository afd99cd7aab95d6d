// Scenario -> regions -> plan (the pipeline module) on small bench scenes with a coarse
// database (joint step 0.6 rad, voxels 0.2 m / 0.5 rad, the voxel-neighbourhood IK query) and a
// 0.05 m base grid, so the binary runs in seconds.
#include <gtest/gtest.h>

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>

#include "baseplan/common/error.h"
#include "baseplan/pipeline/scenario_plan.h"
#include "baseplan/pipeline/scenario_regions.h"
#include "baseplan/pipeline/region_spacing_sweep.h"
#include "test_utils/bench_scene.h"
#include "test_utils/test_paths.h"

namespace baseplan::pipeline {
namespace {

using plan::Plan;
using plan::Scheme;
using plan::SchemeResult;
using plan::FloorFootprint;
using plan::FloorMap;
using plan::TrayMask;

const PlanningResources& resources() {
  static const PlanningResources r = [] {
    scene::Scenario s;
    s.robot.urdf = test::sourcePath("data/robots/fetch/fetch.urdf");
    DatabaseOptions o;  // in-memory: 0.6 rad, 0.2 m, 0.5 rad
    return loadPlanningResources(s, o);
  }();
  return r;
}

scene::Scenario benchScenario(const std::vector<double>& tray_y) {
  scene::Scenario s = test::benchScenario(tray_y, 4.0);
  s.sigma = 0.05;
  return s;
}

region::RegionOptions coarse() {
  region::RegionOptions o;
  o.grid_step = 0.05;
  return o;
}

// Point-in-rectangle (axis-aligned) test with a tolerance.
bool insideRect(const Eigen::Vector2d& p, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  return p.x() > lo.x() && p.x() < hi.x() && p.y() > lo.y() && p.y() < hi.y();
}

TEST(ScenarioPlanning, RouteGoesAroundAWallBetweenTwoTrays) {
  // Two trays 1.4 m apart (two stops) and a wall on the floor between them, from x = -1.2 to the
  // bench front (x = 0.45), 1 m high: the only way from one stop to the other is around its end.
  scene::Scenario s = benchScenario({-0.7, 0.7});
  scene::BoxShape wall;
  wall.id = "wall";
  wall.X_MapBox.translation() = Eigen::Vector3d(-0.375, 0.0, 0.5);
  wall.size = {1.65, 0.04, 1.0};
  s.boxes.push_back(wall);
  s.has_start = s.has_goal = true;
  s.start = {-0.2, -1.6, 0};
  s.goal = {-0.2, 1.6, 0};
  const ScenarioRegionContext ctx(s, resources(), RegionIkOptions{RegionIk::kQueryNeighbourhood});
  const region::RegionSet regions = ctx.compute(coarse());
  ASSERT_EQ(regions.status, region::RegionStatus::kOk) << regions.message;
  ScenarioPlanOptions po;
  const ScenarioPlan sp = planScenario(s, regions, po);
  ASSERT_EQ(sp.status, SchemeResult::Status::kOk) << sp.message;
  const Plan& plan = sp.rounds.at(0).plan;
  ASSERT_EQ(plan.stops.size(), 2u);
  ASSERT_GE(plan.polyline.size(), 2u);
  EXPECT_TRUE(plan.polyline.front().isApprox(Eigen::Vector2d(-0.2, -1.6)));
  EXPECT_TRUE(plan.polyline.back().isApprox(Eigen::Vector2d(-0.2, 1.6)));
  // The wall's footprint: no point of the travelled polyline lies in it (sampled every 5 mm).
  const Eigen::Vector2d lo(-1.2, -0.02), hi(0.45, 0.02);
  double length = 0;
  bool went_around = false;
  for (std::size_t i = 0; i + 1 < plan.polyline.size(); ++i) {
    const Eigen::Vector2d a = plan.polyline[i], b = plan.polyline[i + 1];
    length += (b - a).norm();
    const int n = std::max(1, static_cast<int>((b - a).norm() / 0.005));
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / n);
      EXPECT_FALSE(insideRect(p, lo, hi))
          << "segment " << i << " crosses the wall at " << p.transpose();
      if (std::abs(p.y()) < 0.05 && p.x() < -1.2) went_around = true;
    }
  }
  EXPECT_TRUE(went_around);
  EXPECT_NEAR(plan.route_length, length, 1e-6);
  // Longer than the straight-line route through the wall.
  ScenarioPlanOptions straight = po;
  straight.straight_line = true;
  const ScenarioPlan sl = planScenario(s, regions, straight);
  EXPECT_GT(plan.route_length, sl.rounds.at(0).plan.route_length + 1.0);
  // The floor map blocks the wall's inflated footprint and leaves the aisle free.
  ASSERT_TRUE(sp.floor);
  EXPECT_FALSE(sp.floor->isFree(Eigen::Vector2d(-0.6, 0.25)));  // 0.25 m from the wall
  EXPECT_TRUE(sp.floor->isFree(Eigen::Vector2d(-0.6, 0.40)));
  EXPECT_FALSE(sp.floor->isFree(Eigen::Vector2d(0.20, -1.0)));  // 0.25 m from the bench

  // A stated start or goal the base cannot stand on is bad input naming what is in the way: 0.03 m
  // from the wall (0.27 m from a free cell, beyond the 0.15 m snap radius), or on the bench.
  s.source = "wall.yaml";
  EXPECT_EQ(floorObstaclesAt(s, {-0.6, 0.05}), std::vector<std::string>{"boxes[0] \"wall\""});
  EXPECT_EQ(floorObstaclesAt(s, {0.75, 1.6}), std::vector<std::string>{"tables[0] \"bench\""});
  EXPECT_TRUE(floorObstaclesAt(s, {-0.6, 0.40}).empty());
  const auto refusal = [&](const Eigen::Vector3d& start, const Eigen::Vector3d& goal) {
    scene::Scenario t = s;
    t.start = start;
    t.goal = goal;
    try {
      planScenario(t, regions, po);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::string m = refusal({-0.6, 0.05, 0}, s.goal);
  EXPECT_EQ(m.rfind("wall.yaml: start: expected a floor position the base can stand on (its centre "
                    "at least 0.3 m from every floor obstacle, or within 0.15 m of such a "
                    "position), got (-0.6, 0.05), too close to boxes[0] \"wall\"",
                    0),
            0u)
      << m;
  m = refusal(s.start, {0.75, 1.6, 0});
  EXPECT_NE(m.find("wall.yaml: goal: "), std::string::npos) << m;
  EXPECT_NE(m.find("too close to tables[0] \"bench\""), std::string::npos) << m;
  // 0.18 m from the wall: the route snaps to a free cell 0.12 m away, as before.
  EXPECT_EQ(refusal({-0.6, 0.2, 0}, s.goal), "");
}

TEST(ScenarioPlanning, UpdateSchemesUseTheObjectMasksAndThePairingOrder) {
  const scene::Scenario s = benchScenario({-0.25, 0.25});
  const ScenarioRegionContext ctx(s, resources(), RegionIkOptions{RegionIk::kQueryNeighbourhood});
  const region::RegionSet regions = ctx.compute(coarse());
  ASSERT_EQ(regions.status, region::RegionStatus::kOk) << regions.message;
  std::vector<std::vector<int>> idx;
  const auto trays = trayObjectMasks(s, regions, &idx);
  ASSERT_EQ(trays.size(), 2u);
  for (std::size_t t = 0; t < 2; ++t) {
    EXPECT_EQ(trays[t].tray_id, static_cast<int>(t));
    EXPECT_EQ(idx[t], (std::vector<int>{0, 1}));
    // The tray region is the AND of the object masks.
    EXPECT_EQ(trays[t].object_masks[0] & trays[t].object_masks[1], regions.trays[t].mask);
  }
  // Same layout in both trays: the pairing order is the identity.
  const auto order = scenarioPairingOrder(s, trays, idx);
  EXPECT_EQ(order, (std::vector<std::vector<int>>{{0, 1}, {0, 1}}));
  // The objects (in-tray indices) round `round` of scheme `sc` plans with, derived by hand.
  const auto roundObjects = [](Scheme sc, int round) {
    if (sc == Scheme::kRegAll) return std::vector<int>{0, 1};
    if (sc == Scheme::kRegUpdateR) return round == 0 ? std::vector<int>{0, 1} : std::vector<int>{1};
    return std::vector<int>{round};
  };
  double robustness[3];
  int k = 0;
  for (Scheme sc : {Scheme::kRegAll, Scheme::kRegUpdateR, Scheme::kRegUpdateT}) {
    ScenarioPlanOptions po;
    po.scheme = sc;
    const ScenarioPlan sp = planScenario(s, regions, po);
    ASSERT_NE(sp.status, SchemeResult::Status::kNoPlan) << sp.message;
    EXPECT_EQ(sp.rounds.size(), 2u);
    robustness[k++] = sp.average_robustness;
    // Every stop's centre is a member cell of every served tray's round mask.
    for (const auto& r : sp.rounds)
      for (const auto& stop : r.plan.stops)
        for (std::size_t j = 0; j < stop.trays.size(); ++j) {
          const auto& tray = sp.trays.at(stop.trays[j]);
          grid::RegionMask m(regions.grid.size(), true);
          for (int o : roundObjects(sc, r.round)) m &= tray.object_masks[o];
          const Eigen::Vector2d c = stop.position;
          const int ix = static_cast<int>(std::lround((c.x() - regions.grid.origin_x) / 0.05));
          const int iy = static_cast<int>(std::lround((c.y() - regions.grid.origin_y) / 0.05));
          EXPECT_TRUE(m.test(regions.grid.index(ix, iy))) << plan::toString(sc) << " round " << r.round;
        }
    // roundTrayMasks: per tray the AND of that round's objects, with the tray's base yaw and
    // those objects (a Python user plans with them; they once came with yaw 0 and no objects).
    // The bench's base yaw is 0 (the robot faces Map +x): give each tray another one, so that a
    // yaw dropped on the way fails.
    ScenarioPlan turned = sp;
    for (std::size_t t = 0; t < turned.trays.size(); ++t) turned.trays[t].yaw = 0.4 + 0.5 * t;
    for (int round = 0; round < 2; ++round) {
      const std::vector<TrayMask> masks = roundTrayMasks(turned, round);
      ASSERT_EQ(masks.size(), 2u) << plan::toString(sc) << " round " << round;
      const std::vector<int> objs = roundObjects(sc, round);
      for (std::size_t t = 0; t < 2; ++t) {
        grid::RegionMask m(regions.grid.size(), true);
        for (int o : objs) m &= trays[t].object_masks[o];
        EXPECT_EQ(masks[t].tray_id, static_cast<int>(t));
        EXPECT_EQ(masks[t].mask, m) << plan::toString(sc) << " round " << round;
        EXPECT_EQ(masks[t].objects, objs) << plan::toString(sc) << " round " << round;
        EXPECT_DOUBLE_EQ(masks[t].yaw, 0.4 + 0.5 * t);
      }
    }
  }
  // trayMasks: the computed trays' masks with their base yaw (again turned away from 0).
  region::RegionSet turned = regions;
  for (std::size_t t = 0; t < turned.trays.size(); ++t) turned.trays[t].yaw = -0.3 - 0.5 * t;
  const std::vector<TrayMask> computed = trayMasks(turned);
  ASSERT_EQ(computed.size(), 2u);
  for (std::size_t t = 0; t < 2; ++t) {
    EXPECT_EQ(computed[t].tray_id, regions.trays[t].tray);
    EXPECT_EQ(computed[t].mask, regions.trays[t].mask);
    EXPECT_DOUBLE_EQ(computed[t].yaw, -0.3 - 0.5 * t);
    EXPECT_TRUE(computed[t].objects.empty());
  }
  // Fewer objects per round can only enlarge the regions: ALL <= updateR (round 0 is the same).
  EXPECT_LE(robustness[0], robustness[1] + 1e-12);
  // A bad scheme name is an input error.
  EXPECT_THROW(plan::parseRegularScheme("updateX"), InputError);
  EXPECT_EQ(plan::parseRegularScheme("UPDATER"), Scheme::kRegUpdateR);
}

TEST(ScenarioPlanning, ScenarioTaskChoosesRuleObjectiveAndTimesAndOverridesWin) {
  plan::PlanOptions o;
  scene::PlanningTask t;
  applyPlanningTask(t, o);  // nothing set: the planner's defaults
  EXPECT_EQ(o.intersections.rule, plan::AcceptanceRule::kRadius);
  EXPECT_EQ(o.selection.objective, plan::StopObjective::kShortestRoute);
  t.rule = "probability";
  t.p_min = 0.9;
  t.placement = "max_probability";
  t.placement_margin = 0.01;
  t.objective = "expected_time";
  t.plan_p_min = 0.5;
  t.base_speed = 0.8;
  t.stop_overhead = 10;
  t.recovery_time = 40;
  applyPlanningTask(t, o);
  EXPECT_EQ(o.intersections.rule, plan::AcceptanceRule::kProbability);
  EXPECT_DOUBLE_EQ(o.intersections.p_min, 0.9);
  EXPECT_EQ(o.intersections.placement, plan::StopPlacement::kMaxProbability);
  EXPECT_DOUBLE_EQ(o.intersections.placement_margin, 0.01);
  EXPECT_EQ(o.selection.objective, plan::StopObjective::kExpectedTime);
  EXPECT_DOUBLE_EQ(o.selection.plan_p_min, 0.5);
  EXPECT_DOUBLE_EQ(o.selection.time.base_speed, 0.8);
  EXPECT_DOUBLE_EQ(o.selection.time.stop_overhead, 10);
  EXPECT_DOUBLE_EQ(o.selection.time.recovery_time, 40);
  scene::PlanningTask bad;
  bad.objective = "cheapest";
  EXPECT_THROW(applyPlanningTask(bad, o), InputError);

  // Through planScenario: the scenario's task, then the options' overrides.
  scene::Scenario s = benchScenario({-0.25, 0.25});
  s.task.rule = "probability";
  s.task.p_min = 0.5;
  s.task.recovery_time = 99;
  const ScenarioRegionContext ctx(s, resources(), RegionIkOptions{RegionIk::kQueryNeighbourhood});
  const region::RegionSet regions = ctx.compute(coarse());
  ScenarioPlanOptions po;
  po.straight_line = true;
  po.task.recovery_time = 5;
  const ScenarioPlan sp = planScenario(s, regions, po);
  ASSERT_NE(sp.status, SchemeResult::Status::kNoPlan) << sp.message;
  const Plan& p = sp.rounds.at(0).plan;
  EXPECT_EQ(p.rule, plan::AcceptanceRule::kProbability);
  EXPECT_DOUBLE_EQ(p.p_min, 0.5);
  EXPECT_DOUBLE_EQ(p.time.recovery_time, 5);  // the override wins over the scenario's 99
  for (const auto& st : p.stops) EXPECT_GE(st.p_success, 0.5);
}

TEST(ScenarioPlanning, PartitionRobustnessOfHandMadeSquares) {
  // 21 x 21 cells of 0.1 m. Tray 1: columns 0..10, tray 2: columns 6..20, tray 3: all. The AND of
  // 1 and 2 is columns 6..10 (5 wide): the centre column is 3 cells from the first non-member,
  // radius 0.1 * (3 - 1/2) = 0.25. Tray 3 alone: 11 cells to the grid edge (outside counts as
  // non-member), radius 0.1 * (11 - 1/2) = 1.05. Mean of the two groups: 0.65.
  grid::BaseGrid g;
  g.step = 0.1;
  g.nx = g.ny = 21;
  std::vector<TrayMask> masks(3);
  for (int t = 0; t < 3; ++t) {
    masks[t].tray_id = t + 1;
    masks[t].mask = grid::RegionMask(g.size());
  }
  for (int c = 0; c < g.size(); ++c) {
    if (g.ix(c) <= 10) masks[0].mask.set(c);
    if (g.ix(c) >= 6) masks[1].mask.set(c);
    masks[2].mask.set(c);
  }
  EXPECT_NEAR(partitionRobustness(g, masks, {{1, 2}, {3}}), 0.5 * (0.25 + 1.05), 1e-9);
  // A group of absent trays is skipped; a disjoint pair counts 0.
  EXPECT_NEAR(partitionRobustness(g, masks, {{1, 2}, {7}}), 0.25, 1e-9);
  masks[1].mask = grid::RegionMask(g.size());
  EXPECT_NEAR(partitionRobustness(g, masks, {{1, 2}}), 0.0, 1e-12);
}

TEST(ScenarioPlanning, OffGridPredicateAgreesWithTheRegionAtCellCentres) {
  const scene::Scenario s = benchScenario({0.0});
  const ScenarioRegionContext ctx(s, resources(), RegionIkOptions{RegionIk::kQueryNeighbourhood});
  const region::RegionSet regions = ctx.compute(coarse());
  ASSERT_EQ(regions.status, region::RegionStatus::kOk) << regions.message;
  const auto pred = ctx.graspablePredicate();
  const auto& o = regions.objects.at(0);
  int checked = 0;
  // Inside the sampled domain the off-grid test at a cell centre is the region's cell test (outside
  // it the region is not sampled, hence empty, while the robot may still reach).
  for (int c = 0; c < regions.grid.size(); c += 7) {
    if (!regions.trays[0].domain.test(c)) continue;
    EXPECT_EQ(pred(regions.grid.cellCentre(c), regions.trays[0].yaw, 0, 0), o.mask.test(c)) << c;
    ++checked;
  }
  EXPECT_GT(checked, 20);
  EXPECT_THROW(pred(Eigen::Vector2d(0, 0), 0.0, 5, 0), InputError);
}

TEST(ScenarioPlanning, OctomapColumnsBetweenFloorAndRobotHeight) {
  const std::string dir = test::makeTempDir("baseplan_scenario_planning");
  octomap::OcTree tree(0.05);
  tree.updateNode(octomap::point3d(1.025, 2.025, -0.025f), true);  // floor voxel, centre below 0.02
  tree.updateNode(octomap::point3d(1.525, 2.025, 0.525f), true);   // body height: blocks
  tree.updateNode(octomap::point3d(1.525, 2.025, 0.775f), true);   // same column: one point
  tree.updateNode(octomap::point3d(2.025, 2.025, 1.525f), true);   // above the robot: ignored
  tree.updateNode(octomap::point3d(2.525, 2.025, 0.525f), false);  // free
  ASSERT_TRUE(tree.writeBinary(dir + "/t.bt"));
  const auto pts = octomapFloorPoints(dir + "/t.bt", 0.02, 1.10);
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_NEAR(pts[0].x(), 1.525, 1e-6);
  EXPECT_NEAR(pts[0].y(), 2.025, 1e-6);
  EXPECT_THROW(octomapFloorPoints(dir + "/missing.bt", 0.02, 1.1), InputError);
}

TEST(ScenarioPlanning, FootprintKeepsBodyHeightObstaclesOnly) {
  scene::Scenario s = benchScenario({0.0});
  scene::BoxShape mat, pillar;
  mat.id = "mat";  // 1 cm thick floor mat: below 0.02 m, the base drives over it
  mat.X_MapBox.translation() = Eigen::Vector3d(-1, 0, 0.005);
  mat.size = {1, 1, 0.01};
  pillar.id = "pillar";
  pillar.X_MapBox =
      Eigen::Translation3d(-2, 1, 0.5) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ());
  pillar.size = {0.2, 0.4, 1.0};
  s.boxes = {mat, pillar};
  scene::CylinderShape lamp;
  lamp.id = "lamp";
  lamp.X_MapCylinder.translation() = Eigen::Vector3d(-2, -1, 0.3);
  lamp.radius = 0.1;
  lamp.length = 0.6;
  s.cylinders = {lamp};
  const FloorFootprint fp = scenarioFootprint(s);
  // bench + pillar + tray (the mat is dropped).
  ASSERT_EQ(fp.rects.size(), 3u);
  EXPECT_NEAR(fp.rects[1].yaw, 0.3, 1e-12);
  EXPECT_TRUE(fp.rects[1].half_extents.isApprox(Eigen::Vector2d(0.1, 0.2)));
  ASSERT_EQ(fp.circles.size(), 1u);
  EXPECT_NEAR(fp.circles[0].radius, 0.1, 1e-12);
  ScenarioFloorOptions no_trays;
  no_trays.include_trays = false;
  EXPECT_EQ(scenarioFootprint(s, no_trays).rects.size(), 2u);
}

// A base grid 1.5 m x 1 m at 0.05 m in front of the bench (x -1.0 .. 0.5, y -0.5 .. 0.5).
grid::BaseGrid aisleGrid() {
  grid::BaseGrid g;
  g.origin_x = -1.0;
  g.origin_y = -0.5;
  g.step = 0.05;
  g.nx = 30;
  g.ny = 20;
  return g;
}

// A bench top 0.55 m high and 0.03 m thick, 0.6 x 2 m, its front edge at x = 0.45, on legs of this
// size (0: a solid block).
scene::Table benchWithFrontAt045(double leg) {
  scene::Table bench;
  bench.id = "bench";
  bench.X_MapTable.translation() = Eigen::Vector3d(0.75, 0, 0.55);
  bench.size = {0.6, 2.0};
  bench.thickness = 0.03;
  bench.leg = leg;
  return bench;
}

TEST(ScenarioPlanning, TableWithKickSpaceBlocksItsLegsAndTheUpperBodyOnly) {
  // The bench on 0.05 m legs; the base (0.30 m inflation) may go under the top until its centre is
  // upper_body_radius (0.10 m) from the edge.
  scene::Scenario s;
  s.tables = {benchWithFrontAt045(0.05)};
  const ScenarioFloorOptions options;
  const FloorFootprint fp = scenarioFootprint(s, options);
  ASSERT_EQ(fp.rects.size(), 5u);  // the shrunk top and four legs
  FloorMap map = FloorMap::fromFootprint(fp, {}, 1.0, options.map);
  map.addFootprint(fp);
  EXPECT_TRUE(map.isFree({0.0, 0.0}));
  EXPECT_TRUE(map.isFree({0.32, 0.0}));    // 0.13 m from the edge, under the top
  EXPECT_FALSE(map.isFree({0.38, 0.0}));   // 0.07 m from the edge: the torso would hit it
  EXPECT_FALSE(map.isFree({0.45, 0.99}));  // beside a leg (centre (0.475, 0.975))
  // A tray standing on that top (bottom 0.55 m) blocks the upper body only, as the top does.
  scene::Tray tray;
  tray.id = "tray1";
  tray.X_MapTray = Eigen::Translation3d(0.62, 0, 0.56) *
                   Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitZ());  // front at x = 0.47
  s.trays = {tray};
  FloorMap with_tray = FloorMap::fromFootprint(scenarioFootprint(s, options), {}, 1.0, options.map);
  with_tray.addFootprint(scenarioFootprint(s, options));
  EXPECT_TRUE(with_tray.isFree({0.32, 0.0}));   // 0.15 m from the tray's front
  EXPECT_FALSE(with_tray.isFree({0.40, 0.0}));  // 0.07 m
  s.trays.clear();
  // The same bench as a solid block keeps the base radius from its face.
  s.tables[0].leg = 0;
  FloorMap solid = FloorMap::fromFootprint(scenarioFootprint(s, options), {}, 1.0, options.map);
  solid.addFootprint(scenarioFootprint(s, options));
  EXPECT_TRUE(solid.isFree({0.12, 0.0}));
  EXPECT_FALSE(solid.isFree({0.18, 0.0}));
}

TEST(ScenarioPlanning, TheRobotsFootprintSizesTheFloorUnlessTheOptionsDo) {
  // A solid bench (no kick space) whose front is at x = 0.45, and a box 1.2-1.5 m high in the
  // aisle. The floor map keeps the base radius from the bench's face: Fetch's 0.30 m by default,
  // the robot's footprint.radius when the scenario states one, options.base_radius over both; the
  // box blocks only a robot taller than its underside.
  scene::Scenario s;
  s.tables = {benchWithFrontAt045(0)};
  scene::BoxShape high;
  high.id = "high";
  high.X_MapBox.translation() = Eigen::Vector3d(-0.5, 0, 1.35);
  high.size = {0.1, 0.1, 0.3};
  s.boxes = {high};
  const grid::BaseGrid g = aisleGrid();
  const auto free = [&](const ScenarioFloorOptions& o, double x, double y = 0.0) {
    return scenarioFloorMap(s, g, o)->isFree({x, y});
  };
  const ScenarioFloorOptions from_robot;
  EXPECT_TRUE(free(from_robot, 0.12));   // 0.33 m from the face
  EXPECT_FALSE(free(from_robot, 0.18));  // 0.27 m
  EXPECT_TRUE(free(from_robot, -0.5));   // under the box: Fetch is 1.10 m tall
  s.robot.footprint.radius = 0.10;       // e.g. an arm on a slim column
  s.robot.footprint.height = 1.6;
  EXPECT_TRUE(free(from_robot, 0.32));   // 0.13 m
  EXPECT_FALSE(free(from_robot, 0.38));  // 0.07 m
  EXPECT_FALSE(free(from_robot, -0.5));  // the box is below its 1.6 m
  ScenarioFloorOptions given;
  given.base_radius = 0.20;
  given.robot_height = 1.0;
  EXPECT_TRUE(free(given, 0.22));   // 0.23 m
  EXPECT_FALSE(free(given, 0.28));  // 0.17 m
  EXPECT_TRUE(free(given, -0.5));
  EXPECT_EQ(resolveFloorOptions(s, given).map.inflation_radius, 0.20);
  EXPECT_EQ(resolveFloorOptions(s, from_robot).map.inflation_radius, 0.10);
  // A bad footprint or option is refused, naming it.
  s.robot.footprint.radius = -1;
  try {
    scenarioFloorMap(s, g, from_robot);
    ADD_FAILURE() << "a negative footprint radius was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.footprint.radius"), std::string::npos) << e.what();
  }
  s.robot.footprint.radius = 0.3;
  given.base_radius = -0.1;
  EXPECT_THROW(scenarioFloorMap(s, g, given), InputError);
}

TEST(ScenarioPlanning, AFloorMapTooLargeIsRefusedNamingWhatWidensIt) {
  // 5e7 cells at 0.05 m is about a 354 m square. The base grid is 1.5 m x 1 m; a 300 m bench
  // keeps the map within it (301 m + 2 m margin: about 3.7e7 cells), a box 400 m away does not.
  scene::Scenario s;
  s.source = "hall.yaml";
  s.tables = {benchWithFrontAt045(0)};
  s.tables[0].size = {0.6, 300.0};
  const grid::BaseGrid g = aisleGrid();
  EXPECT_NO_THROW(scenarioFloorMap(s, g));
  scene::BoxShape crate;
  crate.id = "crate";
  crate.X_MapBox.translation() = Eigen::Vector3d(400.0, 0, 0.5);
  crate.size = {1.0, 1.0, 1.0};
  s.boxes = {crate};
  try {
    scenarioFloorMap(s, g);
    ADD_FAILURE() << "a map of 400 m x 301 m at 0.05 m was built";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("hall.yaml: floor map: expected at most 50000000 cells", 0), 0u) << m;
    // The box's footprint reaches 400.7 m, the grid ends at 0.525 m.
    EXPECT_NE(m.find("boxes[0] \"crate\" reaches farthest beyond the base grid (400.2"),
              std::string::npos)
        << m;
  }
  // The same box within reach of the map is fine: nothing else changed.
  s.boxes[0].X_MapBox.translation().x() = 3.0;
  EXPECT_NO_THROW(scenarioFloorMap(s, g));
}

TEST(ScenarioPlanning, MoreTargetTraysThanOnePlanHoldsAreRefusedAtOnce) {
  scene::Scenario s = test::benchScenario(std::vector<double>(plan::kMaxPlanTrays, 0.0), 4.0);
  s.source = "many.yaml";
  for (int i = 0; i < plan::kMaxPlanTrays; ++i) s.trays[i].id = "t" + std::to_string(i);
  EXPECT_NO_THROW(requirePlannableTargets(s));
  s.trays.push_back(s.trays.back());
  s.trays.back().id = "extra";
  try {
    requirePlannableTargets(s);
    ADD_FAILURE() << "65 target trays were taken";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("many.yaml: target_trays: expected at most 64 trays in one plan", 0), 0u)
        << m;
    EXPECT_NE(m.find("got 65 (none listed: every tray of the scenario)"), std::string::npos) << m;
  }
  s.target_trays = {"t0", "extra"};  // two of them: one plan
  EXPECT_NO_THROW(requirePlannableTargets(s));
}

TEST(ScenarioPlanning, TraySpacingSweepWithRecomputedRegions) {
  // Two copies of the bench tray: close together their regions overlap widely, 2.4 m apart they
  // cannot (the coarse database's voxels reach at most about 1.2 m from the base axis).
  const scene::Scenario s = benchScenario({-1.2});
  RegionSpacingSweepOptions o;
  o.sigma = 0.05;
  o.spacings = {2.4, 0.45};  // sorted by the sweep
  o.regions = coarse();
  o.ik.method = RegionIk::kQueryNeighbourhood;
  const RegionSpacingSweep r = sweepRegionSpacing(s, 0, resources(), o);
  ASSERT_EQ(r.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(r.rows[0].spacing, 0.45);
  EXPECT_GE(r.rows[0].radius, 0.05);
  EXPECT_GT(r.rows[0].cells_both, 0);
  EXPECT_LE(r.rows[0].cells_both, std::min(r.rows[0].cells_a, r.rows[0].cells_b));
  EXPECT_EQ(r.rows[1].cells_both, 0);
  EXPECT_EQ(r.rows[1].radius, 0.0);
  EXPECT_DOUBLE_EQ(r.largest_spacing, 0.45);
  // A bad tray index is an input error.
  EXPECT_THROW(sweepRegionSpacing(s, 3, resources(), o), InputError);
}

}  // namespace
}  // namespace baseplan::pipeline
