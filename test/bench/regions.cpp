// Region generation on paper_row9 (9 trays x 12 objects x 1 top-down grasp in its two hand
// orientations) at 0.02 m, with the IK query over the paper-resolution database (single voxel, as
// the paper, and with the voxel neighbourhood), with the refined query (query_refined: database
// seeds refined to the exact grasp by damped least squares, continuation along grid rows; the
// default of the apps) and with KDL's LMA IK solver instead, side by side in one run. After the
// timed runs it prints, per method, each tray's region area and the time ratio to the IK query, and
// the agreement of an independent check (witness_check.h: Ceres refinement of the chosen
// configuration to the exact grasp, FK, FCL; or the configuration's own FK within the grasp
// tolerance, FCL) on a sample of interior and border cells.
//
// Environment:
//   BASEPLAN_PAPER_DB      database file for the scenario's torso height 0.38 m (default
//                          /work/main/build-db/fetch_paper_t038.bpdb: build_reachability_db --torso
//                          0.38)
//   BASEPLAN_KDL_ATTEMPTS  KDL LMA solves per grasp at most (default 5)
//   BASEPLAN_BENCH_TRAYS   number of trays for the slower methods (query_nbhd, kdl; default all 9);
//                          the single-voxel and refined queries always compute all 9. Times are
//                          compared per tray.
//   BASEPLAN_CHECK_CELLS   cells per method for the independent check (default 200)
//   BASEPLAN_PADDING       collision margin [m] of every method's scene (default 0: as before the
//                          margin existed, so that masks compare with the older methods')
//   BASEPLAN_BASE_HEIGHT   base_link above the floor [m] (default 0, as before issue 14)
//   BASEPLAN_FREE_STEP     analytic: free-joint sample spacing [rad] (default 0.05)
//   BASEPLAN_BORDER_STEP   analytic_border: the border search's free-joint spacing [rad] (default
//                          RegionIkOptions::border_free_joint_step)
//
// analytic: the closed-form IK (ik/analytic_ik.h) over the free joint every 0.05 rad, the tip-rigid
// links checked once per grasp, continuation and growing as query_refined; its sampling radius is
// the chain's reach bound. analytic_border: the same plus the border search of the tools' default
// (RegionProblem::border_ik: cells next to a region that continuation does not reach searched once
// at BASEPLAN_BORDER_STEP, on the rings of the tray regions, region::BorderScope::kTrayRegions);
// analytic_border_objects: the same on the rings of every object's region (kObjectRegions). After
// the table, per tray: the cells only query_refined has and the cells only analytic has, each of
// the latter confirmed (or not) by the independent check on its witness (witness_check.h).
// analytic_border_whole_arm: analytic_border with the tip pre-test off (the solver says its
// candidates do not reach the target, ik::IkSolver::candidatesReachTarget, so every candidate is
// checked whole, the gripper included, as before stop 27 for every robot): the pre-test's share of
// the time, and the same masks (printed after the table).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <string>

#include "baseplan/common/pose.h"
#include "baseplan/ik/analytic_ik.h"
#include "baseplan/ik/ceres_refine.h"
#include "baseplan/ik/db_ik_query.h"
#include "baseplan/ik/filtered_ik.h"
#include "baseplan/ik/kdl_ik_solver.h"
#include "baseplan/ik/prefiltered_ik.h"
#include "baseplan/ik/refined_ik.h"
#include "baseplan/pipeline/scenario_regions.h"
#include "baseplan/reach/reachability_db.h"
#include "baseplan/region/region_builder.h"
#include "baseplan/robot/kinematics.h"
#include "baseplan/scene/collision_scene.h"
#include "baseplan/scene/scenario_loader.h"
#include "witness_check.h"

namespace bp = baseplan;

namespace {

std::string env(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? v : fallback;
}

struct Setup {
  bp::scene::Scenario scenario;
  std::shared_ptr<const bp::robot::RobotModel> model;
  std::shared_ptr<const bp::reach::ReachabilityDb> db;
  std::shared_ptr<const bp::ik::DbIkQuery> query, neighbourhood, near;
  std::shared_ptr<const bp::ik::RefinedIk> refined;
  std::shared_ptr<const bp::ik::KdlIkSolver> kdl;
  std::shared_ptr<const bp::ik::PrefilteredIk> kdl_prefiltered;
  std::shared_ptr<const bp::ik::AnalyticIk> analytic, analytic_border;
  double padding = 0.0, base_height = 0.0;
  std::vector<bp::region::TrayTask> tasks;
  std::vector<int> trays, all_trays;
};

Setup& setup() {
  static Setup s = [] {
    Setup out;
    out.scenario = bp::scene::loadScenario(std::string(BASEPLAN_SOURCE_DIR) +
                                           "/data/scenarios/paper_row9.yaml");
    out.model = bp::scene::loadScenarioRobot(out.scenario);
    out.db = bp::reach::ReachabilityDb::load(
        env("BASEPLAN_PAPER_DB", "/work/main/build-db/fetch_paper_t038.bpdb"), out.model);
    out.query = std::make_shared<bp::ik::DbIkQuery>(out.db, false);
    out.neighbourhood = std::make_shared<bp::ik::DbIkQuery>(out.db, true);
    out.near = std::make_shared<bp::ik::DbIkQuery>(
        out.db, bp::ik::DbIkQuery::Voxels::kNearNeighbours);
    out.refined = std::make_shared<bp::ik::RefinedIk>(out.query, out.model,
                                                      bp::ik::RefinedIkOptions{}, out.near);
    bp::ik::KdlIkOptions ko;
    ko.max_attempts = std::stoi(env("BASEPLAN_KDL_ATTEMPTS", "5"));
    out.kdl = std::make_shared<bp::ik::KdlIkSolver>(out.model, ko);
    // KDL solves only where the database's voxel neighbourhood is non-empty.
    out.kdl_prefiltered = std::make_shared<bp::ik::PrefilteredIk>(out.kdl, out.neighbourhood);
    bp::ik::AnalyticIkOptions ao;
    ao.free_joint_step = std::stod(env("BASEPLAN_FREE_STEP", "0.05"));
    out.analytic = std::make_shared<bp::ik::AnalyticIk>(out.model, ao);
    ao.free_joint_step =
        std::stod(env("BASEPLAN_BORDER_STEP",
                      std::to_string(bp::pipeline::RegionIkOptions{}.border_free_joint_step)));
    out.analytic_border = std::make_shared<bp::ik::AnalyticIk>(out.model, ao);
    out.padding = std::stod(env("BASEPLAN_PADDING", "0"));
    out.base_height = std::stod(env("BASEPLAN_BASE_HEIGHT", "0"));
    out.tasks = bp::pipeline::trayTasks(out.scenario, bp::scene::modelBasedGrasps(out.scenario));
    const int n = std::stoi(env("BASEPLAN_BENCH_TRAYS", "9"));
    for (int t = 0; t < static_cast<int>(out.scenario.trays.size()); ++t) {
      out.all_trays.push_back(t);
      if (t < n) out.trays.push_back(t);
    }
    std::fprintf(stderr, "database: %llu poses, %llu voxels, reach %.3f m\n",
                 static_cast<unsigned long long>(out.db->poseCount()),
                 static_cast<unsigned long long>(out.db->voxelCount()),
                 out.db->maxHorizontalReach());
    return out;
  }();
  return s;
}

// The analytic IK as it is, but saying that its candidates do not reach the target: the region
// builder then checks the links rigid with the tip with every candidate instead of once per grasp.
class WithoutTipPretest final : public bp::ik::IkSolver {
 public:
  explicit WithoutTipPretest(std::shared_ptr<const bp::ik::IkSolver> inner)
      : inner_(std::move(inner)) {}
  bool forEachCandidate(
      const Eigen::Isometry3d& X,
      const std::function<bool(const Eigen::VectorXd&, std::uint32_t)>& visit) const override {
    return inner_->forEachCandidate(X, visit);
  }
  bool mayHaveCandidates(const Eigen::Isometry3d& X) const override {
    return inner_->mayHaveCandidates(X);
  }
  bool solveNear(const Eigen::Isometry3d& X, const Eigen::VectorXd& seed,
                 Eigen::VectorXd& q) const override {
    return inner_->solveNear(X, seed, q);
  }
  bool candidatesDependOnTargetOnly() const override {
    return inner_->candidatesDependOnTargetOnly();
  }
  std::vector<double> candidateBatches(const Eigen::Isometry3d& X) const override {
    return inner_->candidateBatches(X);
  }
  bool forEachCandidateInBatch(
      const Eigen::Isometry3d& X, double batch,
      const std::function<bool(const Eigen::VectorXd&, std::uint32_t)>& visit) const override {
    return inner_->forEachCandidateInBatch(X, batch, visit);
  }
  bool candidatesReachTarget() const override { return false; }
  const char* name() const override { return inner_->name(); }

 private:
  std::shared_ptr<const bp::ik::IkSolver> inner_;
};

struct Outcome {
  bp::region::RegionSet regions;
  double seconds = 0, seconds_per_tray = 0;
  std::vector<double> areas;
  int checked = 0, confirmed = 0, border = 0, border_confirmed = 0;
  int within_tolerance = 0;  // of the confirmed: only within the grasp tolerance
  std::uint64_t candidates = 0;
};
std::map<std::string, Outcome>& outcomes() {
  static std::map<std::string, Outcome> m;
  return m;
}

// The grasp tolerance of the independent check (witness_check.h): the analytic IK's default.
const bp::ik::AnalyticIkOptions kGraspTolerance;

// Independent check on up to `limit` sampled (cell, object) pairs of the object regions.
void independentCheck(const bp::region::RegionProblem& problem, const bp::region::RegionSet& r,
                      Outcome& out) {
  const int limit = std::stoi(env("BASEPLAN_CHECK_CELLS", "200"));
  const auto fresh =
      bp::scene::makeCollisionScene(setup().model, setup().scenario, 0, setup().padding);
  auto fresh_scratch = fresh->makeScratch();
  const bp::robot::ArmChain chain(*setup().model);
  std::vector<std::pair<int, int>> members;  // (object slot, cell)
  for (size_t o = 0; o < r.objects.size(); ++o)
    for (int c = 0; c < r.grid.size(); ++c)
      if (r.objects[o].mask.test(c)) members.emplace_back(static_cast<int>(o), c);
  std::mt19937 rng(11);
  std::shuffle(members.begin(), members.end(), rng);
  if (static_cast<int>(members.size()) > limit) members.resize(limit);
  for (auto [o, c] : members) {
    const bp::region::ObjectRegion& orr = r.objects[o];
    const int ix = r.grid.ix(c), iy = r.grid.iy(c);
    bool is_border = false;
    for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const int jx = ix + dx, jy = iy + dy;
      if (jx < 0 || jy < 0 || jx >= r.grid.nx || jy >= r.grid.ny ||
          !orr.mask.test(r.grid.index(jx, jy)))
        is_border = true;
    }
    const Eigen::Vector2d p = r.grid.cellCentre(c);
    const Eigen::Isometry3d X_MapBase = bp::region::basePose(problem, p.x(), p.y(), r.trays[0].yaw);
    // The configuration the builder chose for this cell.
    const auto it = std::lower_bound(orr.witnesses.begin(), orr.witnesses.end(), c,
                                     [](const auto& e, int cell) { return e.first < cell; });
    if (it == orr.witnesses.end() || it->first != c) continue;  // cannot happen: kept per cell
    const bp::region::GraspWitness& w = it->second;
    bp::validity::GraspContext context{
        orr.global_object,
        problem.trays[orr.tray].objects[orr.object].grasps.grasps[w.grasp].opening_width};
    const bp::bench::Confirmation how = bp::bench::checkWitness(
        chain, *fresh, *fresh_scratch, X_MapBase, w.X_BaseGrasp, w.q, context,
        kGraspTolerance.reach_position_tolerance, kGraspTolerance.reach_orientation_tolerance);
    const bool ok = how != bp::bench::Confirmation::kNotConfirmed;
    ++out.checked;
    out.confirmed += ok;
    out.within_tolerance += how == bp::bench::Confirmation::kWithinTolerance;
    out.border += is_border;
    out.border_confirmed += ok && is_border;
  }
}

void runRegions(benchmark::State& state, const std::string& method) {
  Setup& s = setup();
  const std::shared_ptr<const bp::ik::IkSolver> ik =
      method == "query"           ? std::shared_ptr<const bp::ik::IkSolver>(s.query)
      : method == "query_nbhd"    ? std::shared_ptr<const bp::ik::IkSolver>(s.neighbourhood)
      : method == "query_refined" ? std::shared_ptr<const bp::ik::IkSolver>(s.refined)
      : method == "analytic_border_whole_arm" ? std::make_shared<WithoutTipPretest>(s.analytic)
      : method.rfind("analytic", 0) == 0
          ? std::shared_ptr<const bp::ik::IkSolver>(s.analytic)
          : std::shared_ptr<const bp::ik::IkSolver>(s.kdl_prefiltered);
  bp::region::RegionSet last;
  bp::region::RegionProblem problem;
  std::shared_ptr<const bp::scene::CollisionScene> checker;
  for (auto _ : state) {
    // A fresh checker per run: the self-collision cache starts empty every time.
    checker = bp::scene::makeCollisionScene(s.model, s.scenario, s.db->jointGrid().size(),
                                            s.padding);
    problem.trays = s.tasks;
    problem.ik = ik;
    problem.border_ik = method == "analytic_border_whole_arm"
                            ? std::make_shared<WithoutTipPretest>(s.analytic_border)
                        : method.rfind("analytic_border", 0) == 0
                            ? std::shared_ptr<const bp::ik::IkSolver>(s.analytic_border)
                            : nullptr;
    problem.border_scope = method == "analytic_border_objects"
                               ? bp::region::BorderScope::kObjectRegions
                               : bp::region::BorderScope::kTrayRegions;
    problem.checker = checker;
    problem.base_height = s.base_height;
    bp::region::RegionOptions options;
    options.grid_step = 0.02;
    options.reach_radius =
        method.rfind("analytic", 0) == 0 ? s.analytic->maxHorizontalReach()
                                         : s.db->maxHorizontalReach();
    options.trays = method == "query" || method == "query_refined" ||
                            method.rfind("analytic", 0) == 0
                        ? s.all_trays
                        : s.trays;
    options.keep_witnesses = true;
    last = bp::region::computeRegions(problem, options);
    benchmark::DoNotOptimize(last.counts.graspable);
  }
  Outcome& out = outcomes()[method];
  out.seconds = last.seconds;
  out.regions = last;
  out.seconds_per_tray = last.seconds / std::max<size_t>(1, last.trays.size());
  out.candidates = last.counts.candidates;
  out.areas.clear();
  for (const auto& t : last.trays) {
    out.areas.push_back(last.area(t.mask));
    state.counters[t.tray_id + "_m2"] = last.area(t.mask);
  }
  state.counters["cells"] = static_cast<double>(last.counts.cells);
  state.counters["border_searches"] = static_cast<double>(last.counts.border_searches);
  state.counters["border_found"] = static_cast<double>(last.counts.border_found);
  state.counters["candidates"] = static_cast<double>(last.counts.candidates);
  state.counters["threads"] = last.threads;
  state.SetLabel(std::string(bp::region::toString(last.status)));
  independentCheck(problem, last, out);
}

}  // namespace

BENCHMARK_CAPTURE(runRegions, query, std::string("query"))
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK_CAPTURE(runRegions, query_refined, std::string("query_refined"))
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK_CAPTURE(runRegions, analytic, std::string("analytic"))
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK_CAPTURE(runRegions, analytic_border, std::string("analytic_border"))
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK_CAPTURE(runRegions, analytic_border_objects, std::string("analytic_border_objects"))
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK_CAPTURE(runRegions, analytic_border_whole_arm, std::string("analytic_border_whole_arm"))
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK_CAPTURE(runRegions, query_nbhd, std::string("query_nbhd"))
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK_CAPTURE(runRegions, kdl, std::string("kdl"))
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  // Side by side.
  const auto& m = outcomes();
  if (m.empty()) return 0;
  std::printf("\nregion area per tray [m^2] (paper_row9, grid 0.02 m):\n%-6s", "tray");
  for (const auto& [name, o] : m) std::printf(" %12s", name.c_str());
  std::printf("\n");
  size_t n = 0;
  for (const auto& [name, o] : m) n = std::max(n, o.areas.size());
  for (size_t t = 0; t < n; ++t) {
    std::printf("tray%-2zu", t + 1);
    for (const auto& [name, o] : m) {
      if (t < o.areas.size())
        std::printf(" %12.4f", o.areas[t]);
      else
        std::printf(" %12s", "-");
    }
    std::printf("\n");
  }
  const double ref = m.count("query") ? m.at("query").seconds_per_tray : 0.0;
  for (const auto& [name, o] : m) {
    std::printf(
        "%-10s %8.2f s for %zu trays = %.3f s per tray (x%.1f of query)  candidates %llu"
        "  independent check %d/%d = %.3f (border %d/%d; %d only within the grasp tolerance)\n",
        name.c_str(), o.seconds, o.areas.size(), o.seconds_per_tray,
        ref > 0 ? o.seconds_per_tray / ref : 0.0, static_cast<unsigned long long>(o.candidates),
        o.confirmed, o.checked, o.checked ? double(o.confirmed) / o.checked : 0.0,
        o.border_confirmed, o.border, o.within_tolerance);
  }
  // query_refined vs analytic, cell by cell (grids may differ: compared by cell centre).
  if (m.count("query_refined") && m.count("analytic")) {
    const auto& A = m.at("query_refined").regions;
    const auto& B = m.at("analytic").regions;
    Setup& s = setup();
    bp::region::RegionProblem problem;
    problem.trays = s.tasks;
    problem.ik = s.analytic;
    problem.checker = bp::scene::makeCollisionScene(s.model, s.scenario, 0, s.padding);
    problem.base_height = s.base_height;
    const auto fresh = bp::scene::makeCollisionScene(s.model, s.scenario, 0, s.padding);
    auto scratch = fresh->makeScratch();
    const bp::robot::ArmChain chain(*s.model);
    const auto key = [](const bp::region::RegionSet& r, int c) {
      const Eigen::Vector2d p = r.grid.cellCentre(c);
      return std::pair<long, long>(std::lround(p.x() / r.grid.step), std::lround(p.y() / r.grid.step));
    };
    std::printf("\nquery_refined vs analytic (tray masks; extra object cells checked independently):\n");
    std::printf("%-6s %10s %10s %8s %8s | %10s %10s %10s\n", "tray", "refined", "analytic",
                "only_ref", "only_an", "obj_only_r", "obj_only_a", "confirmed");
    for (size_t t = 0; t < A.trays.size() && t < B.trays.size(); ++t) {
      const auto cells = [&](const bp::region::RegionSet& r, const bp::region::RegionMask& mask) {
        std::set<std::pair<long, long>> out;
        for (int c = 0; c < r.grid.size(); ++c)
          if (mask.test(c)) out.insert(key(r, c));
        return out;
      };
      const auto ca = cells(A, A.trays[t].mask), cb = cells(B, B.trays[t].mask);
      int only_a = 0, only_b = 0;
      for (const auto& c : ca) only_a += !cb.count(c);
      for (const auto& c : cb) only_b += !ca.count(c);
      // Object masks: extra cells of analytic, each confirmed on its witness.
      int obj_only_a = 0, obj_only_b = 0, confirmed = 0;
      for (const auto& ob : B.objects) {
        if (ob.tray != A.trays[t].tray) continue;
        const bp::region::ObjectRegion* oa = A.object(ob.tray, ob.object);
        const auto sa = cells(A, oa->mask);
        const auto sb = cells(B, ob.mask);
        for (const auto& c : sa) obj_only_a += !sb.count(c);
        for (const auto& [cell, w] : ob.witnesses) {
          if (sa.count(key(B, cell))) continue;
          ++obj_only_b;
          const Eigen::Vector2d p = B.grid.cellCentre(cell);
          const Eigen::Isometry3d X_MapBase =
              bp::region::basePose(problem, p.x(), p.y(), B.trays[t].yaw);
          bp::validity::GraspContext context{
              ob.global_object,
              s.tasks[ob.tray].objects[ob.object].grasps.grasps[w.grasp].opening_width};
          confirmed +=
              bp::bench::checkWitness(chain, *fresh, *scratch, X_MapBase, w.X_BaseGrasp, w.q,
                                      context, kGraspTolerance.reach_position_tolerance,
                                      kGraspTolerance.reach_orientation_tolerance) !=
              bp::bench::Confirmation::kNotConfirmed;
        }
      }
      std::printf("%-6s %10.4f %10.4f %8d %8d | %10d %10d %10d\n", A.trays[t].tray_id.c_str(),
                  A.area(A.trays[t].mask), B.area(B.trays[t].mask), only_a, only_b, obj_only_a,
                  obj_only_b, confirmed);
    }
  }
  // The tip pre-test: the same regions with and without it (same grid), and the time ratio.
  if (m.count("analytic_border") && m.count("analytic_border_whole_arm")) {
    const auto& A = m.at("analytic_border");
    const auto& B = m.at("analytic_border_whole_arm");
    int differing_objects = 0;
    for (size_t o = 0; o < A.regions.objects.size() && o < B.regions.objects.size(); ++o)
      differing_objects += !(A.regions.objects[o].mask == B.regions.objects[o].mask);
    int differing_trays = 0;
    for (size_t t = 0; t < A.regions.trays.size() && t < B.regions.trays.size(); ++t)
      differing_trays += !(A.regions.trays[t].mask == B.regions.trays[t].mask);
    std::printf(
        "\ntip pre-test: analytic_border %.3f s, without it %.3f s (ratio %.2f); "
        "object masks differing %d of %zu, tray masks differing %d of %zu\n",
        A.seconds, B.seconds, A.seconds > 0 ? B.seconds / A.seconds : 0.0, differing_objects,
        A.regions.objects.size(), differing_trays, A.regions.trays.size());
  }
  return 0;
}
