// Base regions on small synthetic scenes with known answers, on a coarse reachability database
// (joint step 0.6 rad, voxels 0.2 m / 0.5 rad) and a coarse base grid (0.05 m), so that the whole
// binary runs in seconds. Most tests use the IK query with the voxel neighbourhood
// (DbIkQuery(db, true)): on this coarse database single voxels give regions of a few cells only.
#include <gtest/gtest.h>

#include <octomap/OcTree.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "baseplan/common/pose.h"
#include "baseplan/ik/analytic_ik.h"
#include "baseplan/ik/ceres_refine.h"
#include "baseplan/ik/db_ik_query.h"
#include "baseplan/reach/reachability_db.h"
#include "baseplan/ik/refined_ik.h"
#include "baseplan/pipeline/scenario_regions.h"
#include "baseplan/region/region_builder.h"
#include "baseplan/robot/kinematics.h"
#include "baseplan/scene/collision_scene.h"
#include "test_utils/bench_scene.h"
#include "test_utils/test_paths.h"

namespace baseplan::region {
namespace {

using scene::Scenario;

struct Shared {
  std::shared_ptr<const robot::RobotModel> model;
  std::shared_ptr<const reach::ReachabilityDb> db;
  std::shared_ptr<const ik::DbIkQuery> ik;        // voxel neighbourhood
  std::shared_ptr<const ik::DbIkQuery> ik_voxel;  // single voxel (the paper's query)
  std::shared_ptr<const ik::DbIkQuery> ik_near;   // the 32 near neighbours (refinement fallback)
  std::shared_ptr<const ik::RefinedIk> ik_refined;  // voxel + near neighbours, refined to grasps
};

const Shared& shared() {
  static const Shared s = [] {
    Shared out;
    out.model = robot::RobotModel::fromUrdfFile(test::sourcePath("data/robots/fetch/fetch.urdf"));
    reach::DbBuildOptions o;
    o.joint_step = 0.6;
    o.voxels.xyz_resolution = 0.2;
    o.voxels.rpy_resolution = 0.5;
    out.db = reach::ReachabilityDb::build(out.model, o);
    out.ik = std::make_shared<ik::DbIkQuery>(out.db, true);
    out.ik_voxel = std::make_shared<ik::DbIkQuery>(out.db, false);
    out.ik_near =
        std::make_shared<ik::DbIkQuery>(out.db, ik::DbIkQuery::Voxels::kNearNeighbours);
    out.ik_refined = std::make_shared<ik::RefinedIk>(out.ik_voxel, out.model,
                                                     ik::RefinedIkOptions{}, out.ik_near);
    return out;
  }();
  return s;
}

// One tray on a solid bench (top 0.55 m, front face at x = 0.45) with two boxes, robot facing +x.
Scenario benchScenario() { return test::benchScenario({0.0}, 2.0); }

struct Run {
  std::shared_ptr<const scene::CollisionScene> checker;
  RegionProblem problem;
  RegionSet regions;
};

RegionOptions coarseOptions(int threads = 0) {
  RegionOptions o;
  o.grid_step = 0.05;
  o.reach_radius = shared().db->maxHorizontalReach();
  o.threads = threads;
  return o;
}

// The region problem of a scenario: its trays as tasks, with model-based grasps.
RegionProblem problemOf(const Scenario& s, std::shared_ptr<const ik::IkSolver> ik,
                        std::shared_ptr<const ConfigurationChecker> checker) {
  RegionProblem problem;
  problem.trays = pipeline::trayTasks(s, scene::modelBasedGrasps(s));
  problem.ik = std::move(ik);
  problem.checker = std::move(checker);
  return problem;
}

std::unique_ptr<Run> compute(const Scenario& s, int threads = 0,
                             std::shared_ptr<const ik::IkSolver> ik = nullptr,
                             bool keep_witnesses = false) {
  auto run = std::make_unique<Run>();
  run->checker = scene::makeCollisionScene(shared().model, s, shared().db->jointGrid().size());
  run->problem = problemOf(s, ik ? ik : shared().ik, run->checker);
  RegionOptions options = coarseOptions(threads);
  options.keep_witnesses = keep_witnesses;
  run->regions = computeRegions(run->problem, options);
  return run;
}

TEST(Regions, BenchTrayIsReachableAndTrayIsTheAndOfItsObjects) {
  const Scenario s = benchScenario();
  const auto run = compute(s);
  const RegionSet& r = run->regions;
  ASSERT_EQ(r.status, RegionStatus::kOk) << r.message;
  ASSERT_EQ(r.objects.size(), 2u);
  const RegionMask both = r.objects[0].mask & r.objects[1].mask;
  EXPECT_EQ(r.trays[0].mask, both);
  EXPECT_GT(both.count(), 0);
  EXPECT_FALSE(r.objects[0].mask == r.objects[1].mask);  // the two objects are 0.16 m apart
  // No graspable cell puts the base (radius 0.29) into the bench (x in [0.45, 1.05], |y| <= 1).
  for (int c = 0; c < r.grid.size(); ++c)
    if (r.objects[0].mask.test(c)) {
      const Eigen::Vector2d p = r.grid.cellCentre(c);
      const Eigen::Vector2d nearest(std::clamp(p.x(), 0.45, 1.05), std::clamp(p.y(), -1.0, 1.0));
      EXPECT_GE((p - nearest).norm(), 0.29 - 1e-9) << p.transpose();
    }
  // Only target o1: the tray's region is o1's, a superset of the two-object region.
  Scenario s1 = s;
  s1.trays[0].target_objects = {"o1"};
  const auto run1 = compute(s1);
  EXPECT_EQ(run1->regions.trays[0].mask, run1->regions.objects[0].mask);
  EXPECT_EQ(run1->regions.objects[0].mask, r.objects[0].mask);
  EXPECT_EQ((run1->regions.trays[0].mask & r.trays[0].mask), r.trays[0].mask);
}

TEST(Regions, ResultsDoNotDependOnThreads) {
  const Scenario s = benchScenario();
  const auto one = compute(s, 1);
  const auto two = compute(s, 2);
  const auto three = compute(s, 3);
  ASSERT_EQ(one->regions.threads, 1);
  for (size_t i = 0; i < one->regions.objects.size(); ++i) {
    EXPECT_EQ(one->regions.objects[i].mask, two->regions.objects[i].mask);
    EXPECT_EQ(one->regions.objects[i].mask, three->regions.objects[i].mask);
  }
  EXPECT_EQ(one->regions.counts.cells, two->regions.counts.cells);
  EXPECT_EQ(one->regions.counts.graspable, three->regions.counts.graspable);
}

TEST(Regions, RefinedResultsDoNotDependOnThreads) {
  // The continuation along grid rows carries state from cell to cell: it must stay per row.
  const Scenario s = benchScenario();
  const auto one = compute(s, 1, shared().ik_refined);
  const auto three = compute(s, 3, shared().ik_refined);
  ASSERT_GT(one->regions.objects[0].mask.count(), 0);
  for (size_t i = 0; i < one->regions.objects.size(); ++i)
    EXPECT_EQ(one->regions.objects[i].mask, three->regions.objects[i].mask);
  EXPECT_EQ(one->regions.counts.candidates, three->regions.counts.candidates);
}

TEST(Regions, GrowingOnlyAddsCellsAndEachHasItsWitness) {
  // Region growing re-tries cells next to a region from their neighbours' configurations: it may
  // add cells, never remove one; the plain query (no continuation) is unchanged by it.
  const Scenario s = benchScenario();
  for (const std::shared_ptr<const ik::IkSolver>& solver :
       {std::shared_ptr<const ik::IkSolver>(shared().ik_refined),
        std::shared_ptr<const ik::IkSolver>(shared().ik)}) {
    auto checker = scene::makeCollisionScene(shared().model, s, shared().db->jointGrid().size());
    const RegionProblem problem = problemOf(s, solver, checker);
    RegionOptions grown = coarseOptions(), plain = coarseOptions();
    plain.grow = false;
    grown.keep_witnesses = true;
    const RegionSet a = computeRegions(problem, plain), b = computeRegions(problem, grown);
    for (size_t i = 0; i < a.objects.size(); ++i) {
      EXPECT_EQ((a.objects[i].mask & b.objects[i].mask), a.objects[i].mask) << solver->name();
      EXPECT_EQ(static_cast<int>(b.objects[i].witnesses.size()), b.objects[i].mask.count());
    }
    EXPECT_EQ(b.counts.graspable - b.counts.grown, a.counts.graspable) << solver->name();
    if (solver.get() == shared().ik.get()) {
      EXPECT_EQ(b.counts.grown, 0u);
    }
  }
}

// A checker that implements only the required part of the interface (base and whole-arm tests):
// the defaults of isSelfCollisionFree, separatesSelfCollision and isTipCollisionFree apply, and
// its isArmCollisionFree ignores the context's tip_checked / self_checked flags (it checks
// everything, passing a context without them to the scene).
class WholeArmChecker final : public ConfigurationChecker {
 public:
  explicit WholeArmChecker(std::shared_ptr<const scene::CollisionScene> inner)
      : inner_(std::move(inner)) {}
  std::unique_ptr<CheckerScratch> makeScratch() const override { return inner_->makeScratch(); }
  bool isBaseCollisionFree(const Eigen::Isometry3d& X_MapBase,
                           CheckerScratch& scratch) const override {
    return inner_->isBaseCollisionFree(X_MapBase, scratch);
  }
  bool isArmCollisionFree(const Eigen::Isometry3d& X_MapBase, const Eigen::VectorXd& q,
                          std::uint32_t config_id, const GraspContext& grasp,
                          CheckerScratch& scratch) const override {
    GraspContext whole;
    whole.target_object = grasp.target_object;
    whole.opening_width = grasp.opening_width;
    return inner_->isArmCollisionFree(X_MapBase, q, config_id, whole, scratch);
  }

 private:
  std::shared_ptr<const scene::CollisionScene> inner_;
};

// With the analytic IK (shared candidates, tip tested once per grasp), a checker with only the
// required methods gives the same regions as the collision scene that splits its test.
TEST(Regions, CheckerWithoutSplitTestsGivesTheSameRegions) {
  const Scenario s = benchScenario();
  const auto analytic = std::make_shared<ik::AnalyticIk>(shared().model);
  const auto scene = scene::makeCollisionScene(shared().model, s, 0, 0.0);
  RegionOptions options = coarseOptions(2);
  options.reach_radius = analytic->maxHorizontalReach();
  const RegionSet split = computeRegions(problemOf(s, analytic, scene), options);
  const auto whole = std::make_shared<WholeArmChecker>(scene);
  EXPECT_FALSE(whole->separatesSelfCollision());
  const RegionSet plain = computeRegions(problemOf(s, analytic, whole), options);
  ASSERT_EQ(split.status, RegionStatus::kOk) << split.message;
  EXPECT_GT(split.trays[0].mask.count(), 0);
  ASSERT_EQ(split.objects.size(), plain.objects.size());
  for (size_t o = 0; o < split.objects.size(); ++o)
    EXPECT_EQ(split.objects[o].mask, plain.objects[o].mask) << split.objects[o].object_id;
  EXPECT_EQ(split.trays[0].mask, plain.trays[0].mask);
}

TEST(Regions, ObjectBeyondReachHasAnEmptyRegionAndIsNamed) {
  Scenario s = benchScenario();
  // Tray lifted to 2.0 m: far above what Fetch reaches with the torso down.
  s.tables.clear();
  s.trays[0].X_MapTray.translation().z() = 2.0;
  const auto run = compute(s);
  EXPECT_TRUE(run->regions.objects[0].mask.empty());
  EXPECT_TRUE(run->regions.trays[0].mask.empty());
  EXPECT_EQ(run->regions.status, RegionStatus::kUnreachableObject);
  EXPECT_NE(run->regions.message.find("\"o1\""), std::string::npos) << run->regions.message;
  EXPECT_NE(run->regions.message.find("\"tray1\""), std::string::npos) << run->regions.message;
  EXPECT_EQ(run->regions.counts.candidates, 0u);  // every cell skipped by the voxel test
}

TEST(Regions, WallBetweenRobotAndTrayEmptiesTheCellsBehindIt) {
  const Scenario open = benchScenario();
  Scenario walled = open;
  const double x_wall = -0.2;  // wall face towards the tray at x = -0.2, 2 m tall, across all y
  scene::BoxShape wall;
  wall.id = "wall";
  wall.X_MapBox.translation() = Eigen::Vector3d(x_wall - 0.01, 0, 1.0);
  wall.size = {0.02, 6.0, 2.0};
  walled.boxes.push_back(wall);
  const auto a = compute(open);
  const auto b = compute(walled);
  const RegionSet& ra = a->regions;
  const RegionSet& rb = b->regions;
  int behind_before = 0, far_side = 0;
  for (int c = 0; c < ra.grid.size(); ++c) {
    const double x = ra.grid.cellCentre(c).x();
    for (size_t o = 0; o < ra.objects.size(); ++o) {
      const bool in_a = ra.objects[o].mask.test(c), in_b = rb.objects[o].mask.test(c);
      EXPECT_FALSE(in_b && !in_a) << "a wall can only remove cells";
      if (x < x_wall) {
        behind_before += in_a;
        EXPECT_FALSE(in_b) << "cell behind the wall at x = " << x;
      }
      // Base radius 0.29, torso 0.28 behind base_link: farther than 0.35 from the wall, nothing
      // changes.
      if (x > x_wall + 0.35) {
        EXPECT_EQ(in_a, in_b) << "cell at x = " << x;
        far_side += in_a;
      }
    }
  }
  EXPECT_GT(behind_before, 0);  // the wall did remove reachable cells
  EXPECT_GT(far_side, 0);
}

// The same pillar as a box and as OctoMap voxels (resolution 0.05, the box aligned to the voxels).
TEST(Regions, OctomapObstacleRemovesTheSameCellsAsTheBox) {
  const Scenario open = benchScenario();
  const Eigen::Vector3d lo(-0.10, -0.20, 0.0), hi(0.10, 0.0, 1.0);  // multiples of 0.05
  Scenario boxed = open;
  scene::BoxShape pillar;
  pillar.id = "pillar";
  pillar.X_MapBox.translation() = 0.5 * (lo + hi);
  pillar.size = hi - lo;
  boxed.boxes.push_back(pillar);

  const double res = 0.05;
  octomap::OcTree tree(res);
  for (double x = lo.x() + 0.5 * res; x < hi.x(); x += res)
    for (double y = lo.y() + 0.5 * res; y < hi.y(); y += res)
      for (double z = lo.z() + 0.5 * res; z < hi.z(); z += res) tree.updateNode(x, y, z, true);
  const std::string path = test::makeTempDir("regions_octomap") + "/pillar.bt";
  ASSERT_TRUE(tree.writeBinary(path));
  Scenario mapped = open;
  mapped.octomap = path;

  const auto a = compute(open);
  const auto b = compute(boxed);
  const auto c = compute(mapped);
  int removed = 0;
  for (size_t o = 0; o < a->regions.objects.size(); ++o) {
    EXPECT_EQ(b->regions.objects[o].mask, c->regions.objects[o].mask) << "object " << o;
    removed += a->regions.objects[o].mask.count() - b->regions.objects[o].mask.count();
  }
  EXPECT_GT(removed, 0);  // the pillar stands inside the regions
}

// Elbow height relative to the shoulder-wrist line (base z): > 0 elbow up.
double elbowHeight(const robot::RobotModel& model, const Eigen::VectorXd& q) {
  robot::RobotData data(model);
  robot::forwardKinematics(model, data, q);
  const Eigen::Vector3d s = data.X_RootLink[model.linkIndex("shoulder_lift_link")].translation();
  const Eigen::Vector3d e = data.X_RootLink[model.linkIndex("elbow_flex_link")].translation();
  const Eigen::Vector3d w = data.X_RootLink[model.linkIndex("wrist_flex_link")].translation();
  const Eigen::Vector3d d = (w - s).normalized();
  const Eigen::Vector3d off = (e - s) - (e - s).dot(d) * d;
  return off.z();
}

TEST(Regions, GraspFeasibleOnlyWithTheElbowUpIsFound) {
  const Scenario s = benchScenario();
  const auto run = compute(s);
  const RegionSet& r = run->regions;
  const robot::RobotModel& model = *shared().model;
  auto scratch = run->checker->makeScratch();
  // Find a cell where both elbow-up and elbow-down candidates are collision-free for o1.
  const grasp::Grasp& g = run->problem.trays[0].objects[0].grasps.grasps[0];
  const scene::Tray& tray = s.trays[0];
  const Eigen::Isometry3d X_MapGrasp =
      tray.X_MapTray * tray.objects[0].X_TrayObject * g.X_ObjectGrasp;
  GraspContext context{0, g.opening_width};
  for (int cell = 0; cell < r.grid.size(); ++cell) {
    if (!r.objects[0].mask.test(cell)) continue;
    const Eigen::Vector2d p = r.grid.cellCentre(cell);
    const Eigen::Isometry3d X_MapBase = planarPose(p.x(), p.y(), r.trays[0].yaw);
    std::vector<Eigen::VectorXd> up, down;
    shared().ik->forEachCandidate(
        X_MapBase.inverse() * X_MapGrasp, [&](const Eigen::VectorXd& q, std::uint32_t id) {
          if (run->checker->isArmCollisionFree(X_MapBase, q, id, context, *scratch))
            (elbowHeight(model, q) > 0 ? up : down).push_back(q);
          return false;
        });
    if (up.empty() || down.empty()) continue;
    // A box around every elbow-down candidate's elbow, kept clear of every elbow-up arm.
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
    robot::RobotData data(model);
    for (const auto& q : down) {
      robot::forwardKinematics(model, data, q);
      const Eigen::Vector3d e =
          X_MapBase * data.X_RootLink[model.linkIndex("elbow_flex_link")].translation();
      lo = lo.cwiseMin(e);
      hi = hi.cwiseMax(e);
    }
    Scenario blocked = s;
    scene::BoxShape block;
    block.id = "elbow_block";
    block.X_MapBox.translation() = 0.5 * (lo + hi);
    block.size = (hi - lo) + Eigen::Vector3d::Constant(0.06);
    blocked.boxes.push_back(block);
    const auto checker =
        scene::makeCollisionScene(shared().model, blocked, shared().db->jointGrid().size());
    auto scratch2 = checker->makeScratch();
    int up_free = 0, down_free = 0;
    for (const auto& q : up)
      up_free += checker->isCollisionFree(X_MapBase, q, ik::kNoConfigId, context, *scratch2);
    for (const auto& q : down)
      down_free += checker->isCollisionFree(X_MapBase, q, ik::kNoConfigId, context, *scratch2);
    if (down_free != 0 || up_free == 0) continue;  // this block also hits elbow-up arms: next cell
    // Now only elbow-up configurations work here, and the builder's test finds one.
    RegionProblem problem = run->problem;
    problem.checker = checker;
    GraspWitness witness;
    ASSERT_TRUE(objectGraspableAt(problem, X_MapBase, 0, 0, *scratch2, &witness));
    EXPECT_GT(elbowHeight(model, witness.q), 0.0);
    SUCCEED() << "cell " << cell << ": " << up.size() << " elbow-up, " << down.size()
              << " elbow-down";
    return;
  }
  FAIL() << "no cell with separable elbow-up and elbow-down candidates";
}

// Independent check: refine the chosen configuration to the exact grasp (Ceres), then check the
// refined arm with a fresh, uncached FCL scene. Returns {interior ok, interior, border ok, border}.
std::array<int, 4> independentCheck(const std::shared_ptr<const ik::IkSolver>& ik) {
  const Scenario s = benchScenario();
  const auto run = compute(s, 0, ik);
  const RegionSet& r = run->regions;
  const auto fresh = scene::makeCollisionScene(shared().model, s, 0);
  auto scratch = run->checker->makeScratch();
  auto fresh_scratch = fresh->makeScratch();
  const robot::ArmChain chain(*shared().model);
  std::array<int, 4> n{0, 0, 0, 0};
  for (size_t o = 0; o < r.objects.size(); ++o) {
    const RegionMask& m = r.objects[o].mask;
    for (int c = 0; c < r.grid.size(); ++c) {
      if (!m.test(c)) continue;
      const int ix = r.grid.ix(c), iy = r.grid.iy(c);
      bool is_border = false;
      for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int jx = ix + dx, jy = iy + dy;
        if (jx < 0 || jy < 0 || jx >= r.grid.nx || jy >= r.grid.ny || !m.test(r.grid.index(jx, jy)))
          is_border = true;
      }
      const Eigen::Vector2d p = r.grid.cellCentre(c);
      const Eigen::Isometry3d X_MapBase = planarPose(p.x(), p.y(), r.trays[0].yaw);
      GraspWitness w;
      EXPECT_TRUE(objectGraspableAt(run->problem, X_MapBase, 0, static_cast<int>(o), *scratch, &w));
      const ik::RefineResult refined = ik::refineIk(chain, w.X_BaseGrasp, w.q);
      GraspContext context{
          r.objects[o].global_object,
          run->problem.trays[0].objects[o].grasps.grasps[w.grasp].opening_width};
      const bool ok =
          refined.converged() &&
          (robot::tipPose(*shared().model, refined.q).translation() - w.X_BaseGrasp.translation())
                  .norm() < 1e-4 &&
          fresh->isCollisionFree(X_MapBase, refined.q, ik::kNoConfigId, context, *fresh_scratch);
      n[is_border ? 2 : 0] += ok;
      n[is_border ? 3 : 1] += 1;
    }
  }
  std::printf("independent check (%s): interior %d/%d, border %d/%d, all %.3f\n", ik->name(), n[0],
              n[1], n[2], n[3], double(n[0] + n[2]) / std::max(1, n[1] + n[3]));
  return n;
}

// The IK query is approximate (the paper: "the obtained base positions are not always feasible
// especially for the boundary positions"). The rates on the paper's database are measured in
// test/bench/regions.cpp; here, on the coarse database:
TEST(Regions, SingleVoxelWitnessesAgreeWithAnIndependentCheck) {
  const auto n = independentCheck(shared().ik_voxel);
  ASSERT_GT(n[1] + n[3], 0);
  EXPECT_GE(double(n[0] + n[2]) / (n[1] + n[3]), 0.8);  // 0.2 m voxels: mostly confirmed
}

TEST(Regions, NeighbourhoodWitnessesAgreeLessAndLeastAtTheBorder) {
  const auto n = independentCheck(shared().ik);
  ASSERT_GT(n[1], 0);
  ASSERT_GT(n[3], 0);
  // +-1 voxel (up to 0.4 m off): a minority is confirmed, the interior more often than the border.
  EXPECT_GE(double(n[0] + n[2]) / (n[1] + n[3]), 0.05);
  EXPECT_GT(double(n[0]) / n[1], double(n[2]) / n[3]);
}

// The refined query: every kept witness is an exact solution of its grasp (FK of the robot model,
// not the chain the refinement used), Ceres confirms it as converged from there, and a fresh FCL
// scene finds it collision-free — so the region is exact, unlike the plain query's. And seeded by
// its own witness, the off-grid test at the cell centre says yes.
TEST(Regions, RefinedWitnessesAreExactAndAllAgreeWithTheIndependentCheck) {
  const Scenario s = benchScenario();
  const auto run = compute(s, 0, shared().ik_refined, /*keep_witnesses=*/true);
  const RegionSet& r = run->regions;
  const auto fresh = scene::makeCollisionScene(shared().model, s, 0);
  auto scratch = run->checker->makeScratch();
  auto fresh_scratch = fresh->makeScratch();
  const robot::ArmChain chain(*shared().model);
  int checked = 0, agreed = 0;
  for (const ObjectRegion& o : r.objects) {
    ASSERT_EQ(static_cast<int>(o.witnesses.size()), o.mask.count());
    for (const auto& [cell, w] : o.witnesses) {
      ASSERT_TRUE(o.mask.test(cell));
      const Eigen::Isometry3d X = robot::tipPose(*shared().model, w.q);
      EXPECT_LT((X.translation() - w.X_BaseGrasp.translation()).norm(), 5e-4);
      EXPECT_LT(rotationDistance(X.linear(), w.X_BaseGrasp.linear()), 5e-3);
      const ik::RefineResult refined = ik::refineIk(chain, w.X_BaseGrasp, w.q);
      const Eigen::Vector2d p = r.grid.cellCentre(cell);
      const Eigen::Isometry3d X_MapBase = planarPose(p.x(), p.y(), r.trays[0].yaw);
      const GraspContext context{
          o.global_object,
          run->problem.trays[o.tray].objects[o.object].grasps.grasps[w.grasp].opening_width};
      ++checked;
      agreed += refined.converged() && fresh->isCollisionFree(X_MapBase, refined.q, ik::kNoConfigId,
                                                              context, *fresh_scratch);
      EXPECT_TRUE(
          objectGraspableAt(run->problem, X_MapBase, o.tray, o.object, *scratch, nullptr, &w));
    }
  }
  ASSERT_GT(checked, 20);
  std::printf("independent check (query_refined): %d/%d\n", agreed, checked);
  // Refinement from the DLS tolerance (0.5 mm) to Ceres' (1e-6 m) moves the arm by well under a
  // millimetre: at most a stray grazing contact may flip.
  EXPECT_GE(agreed, checked - 1);
}

}  // namespace
}  // namespace baseplan::region
