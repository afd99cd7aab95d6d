// Why a region is empty (region/region_diagnosis.h). An unreachable object: against a brute-force
// count with an injected IK and checker whose answers follow simple rules, and on the bench scene
// with the real collision scene and the analytic IK (a lid over the tray, a tray out of reach). An
// empty tray region: on hand-made masks with a hand-derived answer.
#include <gtest/gtest.h>

#include <cmath>

#include "baseplan/common/error.h"
#include "baseplan/common/pose.h"
#include "baseplan/ik/analytic_ik.h"
#include "baseplan/pipeline/scenario_regions.h"
#include "baseplan/region/region_builder.h"
#include "baseplan/region/region_diagnosis.h"
#include "baseplan/scene/collision_scene.h"
#include "test_utils/bench_scene.h"
#include "test_utils/fetch_model.h"

namespace baseplan::region {
namespace {

// The rules of the injected solver and checker. The tray sits at Map (1, 0, 0.7); the base faces
// +x (yaw 0) and stands at z = 0.
constexpr double kReach = 0.8;       // the IK has candidates when the grasp is within this (xy)
constexpr double kBaseWallX = 0.3;   // the base collides at cells with x < this
constexpr double kWideGrasp = 0.05;  // the opening width of the grasp whose gripper collides

// Three candidates per reachable grasp, q = (0), (1), (2): the first in self collision, the
// others meeting the scene ("forearm" / "elbow" with "shelf").
class RuleIk final : public ik::IkSolver {
 public:
  bool forEachCandidate(
      const Eigen::Isometry3d& X_RootTip,
      const std::function<bool(const Eigen::VectorXd& q, std::uint32_t id)>& visit) const override {
    if (X_RootTip.translation().head<2>().norm() > kReach) return false;
    for (int k = 0; k < 3; ++k)
      if (visit(Eigen::VectorXd::Constant(1, k), ik::kNoConfigId)) return true;
    return false;
  }
  bool candidatesReachTarget() const override { return true; }
  const char* name() const override { return "rule"; }
};

class RuleScratch final : public validity::CheckerScratch {
 public:
  std::optional<validity::CollisionContact> last;
};

class RuleChecker final : public validity::ConfigurationChecker {
 public:
  std::unique_ptr<validity::CheckerScratch> makeScratch() const override {
    return std::make_unique<RuleScratch>();
  }
  bool isBaseCollisionFree(const Eigen::Isometry3d& X_MapBase,
                           validity::CheckerScratch& scratch) const override {
    return answer(scratch, X_MapBase.translation().x() >= kBaseWallX, "base_link", "wall");
  }
  bool isArmCollisionFree(const Eigen::Isometry3d&, const Eigen::VectorXd& q, std::uint32_t,
                          const validity::GraspContext& grasp,
                          validity::CheckerScratch& scratch) const override {
    if (!grasp.self_checked && q[0] == 0)
      return answer(scratch, false, "upperarm", "shoulder", true);
    return answer(scratch, q[0] == 0, q[0] == 1 ? "forearm" : "elbow", "shelf");
  }
  bool isSelfCollisionFree(const Eigen::VectorXd& q, std::uint32_t,
                           validity::CheckerScratch& scratch) const override {
    return answer(scratch, q[0] != 0, "upperarm", "shoulder", true);
  }
  bool separatesSelfCollision() const override { return true; }
  bool isTipCollisionFree(const Eigen::Isometry3d&, const Eigen::Isometry3d&,
                          const validity::GraspContext& grasp,
                          validity::CheckerScratch& scratch) const override {
    return answer(scratch, grasp.opening_width != kWideGrasp, "gripper", "tray/wall_+x");
  }
  std::optional<validity::CollisionContact> lastCollision(
      const validity::CheckerScratch& scratch) const override {
    return static_cast<const RuleScratch&>(scratch).last;
  }

 private:
  static bool answer(validity::CheckerScratch& scratch, bool free, const char* link,
                     const char* other, bool self = false) {
    auto& s = static_cast<RuleScratch&>(scratch);
    if (free)
      s.last.reset();
    else
      s.last = validity::CollisionContact{link, other, self};
    return free;
  }
};

RegionProblem ruleProblem() {
  RegionProblem p;
  p.ik = std::make_shared<RuleIk>();
  p.checker = std::make_shared<RuleChecker>();
  TrayTask tray;
  tray.id = "tray";
  tray.X_MapTray.translation() = Eigen::Vector3d(1.0, 0.0, 0.7);
  ObjectTask object;
  object.id = "part";
  object.global_index = 0;
  for (double width : {0.03, kWideGrasp}) {
    grasp::Grasp g;
    g.opening_width = width;
    object.grasps.grasps.push_back(g);
  }
  tray.objects.push_back(object);
  tray.target_objects = {0};
  p.trays.push_back(tray);
  return p;
}

RegionOptions ruleOptions() {
  RegionOptions o;
  o.grid_step = 0.1;
  o.reach_radius = 1.2;
  o.threads = 1;
  return o;
}

TEST(UnreachableObject, CountsEveryRejectionAsABruteForceCountOfTheRules) {
  const RegionProblem problem = ruleProblem();
  RegionSet regions = computeRegions(problem, ruleOptions());
  ASSERT_EQ(regions.status, RegionStatus::kUnreachableObject) << regions.message;
  ASSERT_EQ(firstUnreachableObject(regions), &regions.objects[0]);

  // Brute force over the sampling area by the rules: the wide grasp never reaches the IK.
  int cells = 0, base_blocked = 0, with_ik = 0;
  for (int c = 0; c < regions.grid.size(); ++c) {
    if (!regions.trays[0].domain.test(c)) continue;
    ++cells;
    const Eigen::Vector2d xy = regions.grid.cellCentre(c);
    if (xy.x() < kBaseWallX) {
      ++base_blocked;
      continue;
    }
    with_ik += (Eigen::Vector2d(1.0, 0.0) - xy).norm() <= kReach ? 1 : 0;
  }
  ASSERT_GT(base_blocked, 0);
  ASSERT_GT(with_ik, 0);
  ASSERT_LT(with_ik, cells - base_blocked);

  UnreachableObjectOptions all;
  all.max_cells = cells;
  const UnreachableObjectDiagnosis d = diagnoseUnreachableObject(problem, regions, 0, 0, all);
  EXPECT_EQ(d.tray_id, "tray");
  EXPECT_EQ(d.object_id, "part");
  EXPECT_EQ(d.grasps, 2);
  EXPECT_EQ(d.grasps_tip_blocked, 1);
  ASSERT_EQ(d.tip_contacts.size(), 1u);
  EXPECT_EQ(d.tip_contacts[0].contact.link, "gripper");
  EXPECT_EQ(d.tip_contacts[0].count, 1u);
  EXPECT_EQ(d.cells, cells);
  EXPECT_EQ(d.cells_base_blocked, base_blocked);
  ASSERT_EQ(d.base_contacts.size(), 1u);
  EXPECT_EQ(d.base_contacts[0].count, static_cast<std::uint64_t>(base_blocked));
  EXPECT_EQ(d.pairs, static_cast<std::uint64_t>(cells - base_blocked));  // one grasp per cell
  EXPECT_EQ(d.pairs_without_ik, static_cast<std::uint64_t>(cells - base_blocked - with_ik));
  EXPECT_EQ(d.cells_with_ik, with_ik);
  EXPECT_EQ(d.candidates, 3u * with_ik);
  EXPECT_EQ(d.self_collisions, static_cast<std::uint64_t>(with_ik));
  EXPECT_EQ(d.free_candidates, 0u);
  ASSERT_EQ(d.arm_contacts.size(), 3u);  // self, forearm and elbow, one each per reachable cell
  for (const RejectionCount& r : d.arm_contacts)
    EXPECT_EQ(r.count, static_cast<std::uint64_t>(with_ik)) << r.contact.link;

  const std::string why = d.explanation();
  EXPECT_NE(why.find("at 1 of its 2 grasps the gripper itself collides (gripper with "
                     "tray/wall_+x (1 grasp))"),
            std::string::npos)
      << why;
  EXPECT_NE(why.find("every configuration collides"), std::string::npos) << why;
  EXPECT_NE(why.find("forearm with shelf 33 %"), std::string::npos) << why;
  EXPECT_NE(why.find("self collision upperarm / shoulder 33 %"), std::string::npos) << why;

  // The message gains the explanation; a sample of the area tests at most max_cells cells.
  explainEmptyRegions(problem, regions);
  EXPECT_NE(regions.message.find("; why: at 1 of its 2 grasps"), std::string::npos)
      << regions.message;
  UnreachableObjectOptions few;
  few.max_cells = 7;
  EXPECT_LE(diagnoseUnreachableObject(problem, regions, 0, 0, few).cells, 7);
  few.max_cells = 0;
  EXPECT_THROW(diagnoseUnreachableObject(problem, regions, 0, 0, few), InputError);
  EXPECT_THROW(diagnoseUnreachableObject(problem, regions, 0, 1), InputError);
  EXPECT_THROW(diagnoseUnreachableObject(problem, regions, 1, 0), InputError);
}

// A tray of three targets on a row of five cells 0.1 m apart: A reaches cells 0-1, B 3-4, C 1-3.
TEST(EmptyTrayRegion, NamesTheBestPartialCoverAndTheTargetsFarthestApart) {
  RegionSet r;
  r.grid.step = 0.1;
  r.grid.nx = 5;
  r.grid.ny = 1;
  TrayRegion tray;
  tray.tray = 0;
  tray.tray_id = "t";
  tray.target_objects = {0, 1, 2};
  tray.domain = RegionMask(5);
  for (int c = 0; c < 5; ++c) tray.domain.set(c);
  r.trays.push_back(tray);
  const std::vector<std::pair<const char*, std::vector<int>>> objects = {
      {"A", {0, 1}}, {"B", {3, 4}}, {"C", {1, 2, 3}}};
  for (size_t o = 0; o < objects.size(); ++o) {
    ObjectRegion orr;
    orr.tray = 0;
    orr.object = static_cast<int>(o);
    orr.tray_id = "t";
    orr.object_id = objects[o].first;
    orr.mask = RegionMask(5);
    for (int c : objects[o].second) orr.mask.set(c);
    r.objects.push_back(orr);
  }
  updateTrayRegions(r);
  ASSERT_EQ(r.status, RegionStatus::kEmptyTrayRegion);
  const EmptyTrayRegionDiagnosis d = diagnoseEmptyTrayRegion(r, 0);
  EXPECT_EQ(d.targets, 3);
  EXPECT_EQ(d.most_from_one, 2);  // cells 1 (A, C) and 3 (B, C); the lower index is named
  EXPECT_EQ(d.best_objects, (std::vector<std::string>{"A", "C"}));
  EXPECT_NEAR(d.best_cell.x(), 0.1, 1e-12);
  EXPECT_EQ(d.apart_a, "A");  // the only pair sharing no cell: closest cells 1 and 3
  EXPECT_EQ(d.apart_b, "B");
  EXPECT_NEAR(d.apart_distance, 0.2, 1e-12);
  const RegionProblem unused = ruleProblem();  // the tray diagnosis reads masks only
  explainEmptyRegions(unused, r);
  EXPECT_NE(r.message.find("; why: one base position reaches at most 2 of its 3 targets (A, C "
                           "from (0.10, 0.00)); A and B share no base position"),
            std::string::npos)
      << r.message;
  // Every two sharing a cell, no cell for all three: said so, no pair named.
  r.objects[1].mask.set(1, false);
  r.objects[1].mask.set(2);  // B: 2-4, meets A nowhere
  r.objects[0].mask.set(2);  // A: 0-2 now meets B at 2, and C
  r.objects[2].mask = RegionMask(5);
  r.objects[2].mask.set(0);
  r.objects[2].mask.set(4);  // C: 0 and 4: meets A at 0, B at 4
  updateTrayRegions(r);
  ASSERT_EQ(r.status, RegionStatus::kEmptyTrayRegion);
  const EmptyTrayRegionDiagnosis e = diagnoseEmptyTrayRegion(r, 0);
  EXPECT_EQ(e.most_from_one, 2);
  EXPECT_TRUE(e.apart_a.empty());
  EXPECT_NE(e.explanation().find("every two of them share base positions"), std::string::npos)
      << e.explanation();
  EXPECT_THROW(diagnoseEmptyTrayRegion(r, 1), InputError);
}

// Regions of the bench scene (one tray, Fetch, analytic IK, 0.05 m grid).
struct BenchRun {
  std::shared_ptr<const scene::CollisionScene> checker;
  RegionProblem problem;
  RegionSet regions;
};

BenchRun benchRegions(const scene::Scenario& s) {
  static const auto model = test::fetchWithTorso(0.0);
  static const auto analytic = std::make_shared<ik::AnalyticIk>(model);
  BenchRun run;
  run.checker = scene::makeCollisionScene(model, s, 0, 0.0);
  run.problem.trays = pipeline::trayTasks(s, scene::modelBasedGrasps(s));
  run.problem.ik = analytic;
  run.problem.checker = run.checker;
  RegionOptions o;
  o.grid_step = 0.05;
  o.reach_radius = analytic->maxHorizontalReach();
  run.regions = computeRegions(run.problem, o);
  return run;
}

TEST(UnreachableObject, ALidOverTheTrayIsNamedAsWhatTheGripperMeets) {
  scene::Scenario s = test::benchScenario({0.0}, 2.0);
  // A 2 cm plate 1 cm above the parts' tops (Map z 0.61), over the whole tray.
  scene::BoxShape lid;
  lid.id = "lid";
  lid.X_MapBox.translation() = Eigen::Vector3d(0.62, 0.0, 0.63);
  lid.size = {0.4, 0.5, 0.02};
  s.boxes.push_back(lid);
  BenchRun run = benchRegions(s);
  ASSERT_EQ(run.regions.status, RegionStatus::kUnreachableObject) << run.regions.message;
  const ObjectRegion* o = firstUnreachableObject(run.regions);
  ASSERT_NE(o, nullptr);
  const UnreachableObjectDiagnosis d =
      diagnoseUnreachableObject(run.problem, run.regions, o->tray, o->object);
  EXPECT_EQ(d.grasps_tip_blocked, d.grasps);
  ASSERT_FALSE(d.tip_contacts.empty());
  EXPECT_EQ(d.tip_contacts[0].contact.other, "lid");
  explainEmptyRegions(run.problem, run.regions);
  EXPECT_NE(run.regions.message.find("the gripper itself collides, whatever the arm does"),
            std::string::npos)
      << run.regions.message;
  EXPECT_NE(run.regions.message.find("with lid"), std::string::npos) << run.regions.message;
}

TEST(UnreachableObject, ATrayOutOfReachIsSaidToBeOutOfReach) {
  scene::Scenario s = test::benchScenario({0.0}, 2.0);
  s.tables.clear();
  s.trays[0].X_MapTray.translation().z() = 2.0;  // far above Fetch's reach with the torso down
  BenchRun run = benchRegions(s);
  ASSERT_EQ(run.regions.status, RegionStatus::kUnreachableObject);
  explainEmptyRegions(run.problem, run.regions);
  EXPECT_NE(run.regions.message.find("out of the arm's reach (grasps at z = 2."), std::string::npos)
      << run.regions.message;
  const UnreachableObjectDiagnosis d = diagnoseUnreachableObject(run.problem, run.regions, 0, 0);
  EXPECT_EQ(d.cells_with_ik, 0);
  EXPECT_EQ(d.candidates, 0u);
  EXPECT_GT(d.cells, 0);
}

}  // namespace
}  // namespace baseplan::region
