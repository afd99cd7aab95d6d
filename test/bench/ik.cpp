// IK benchmarks: the paper's "IK query" (database voxel lookup) followed by exact Ceres refinement,
// side by side with a standard numerical IK solver (KDL LMA with random restarts), on the same
// random reachable poses (tip poses of random joint values within the limits; torso 0).
//
// Each benchmark iteration solves every one of the kTargets poses once, so the counters describe
// the same set for every method:
//   success      fraction of the poses solved to 1e-6 m / 1e-5 rad within the joint limits
//   per_query    CPU time per pose (iteration CPU time / kTargets; single-threaded work, so CPU
//   time
//                is robust to other load on the machine)
//   per_solved   CPU time per solved pose (all the time spent / poses solved)
//   candidates   mean configurations in the pose's voxel (query methods)
//   empty_voxel  fraction of poses whose voxel holds no configuration (query methods)
// Methods: query_only (voxel lookup, no refinement; success = voxel non-empty, approximate),
// query_refine_first (refine the voxel's first configuration), query_refine_best (refine the
// voxel's configuration whose FK pose is nearest the target), query_refine_any (refine the voxel's
// configurations in order until one converges), kdl_lma (KdlIkSolver, one solution, up to 30 LMA
// solves), analytic_one_free_value (ik/analytic_ik.h: every branch at the free-joint value the pose
// was made with, FK-verified; success = some branch returned) and analytic_sweep (forEachCandidate:
// every branch at every free-joint sample, default step 0.05 rad; success = some candidate;
// solutions counts the candidates per pose).
//
// DB: $BASEPLAN_DB (e.g. build-db/fetch_paper.bpdb at the paper's resolution), else a coarse one
// built in-process (0.5 rad, 0.15 m, 0.4 rad). Run: bench_ik (5 repetitions, medians reported).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>

#include "baseplan/ik/analytic_ik.h"
#include "baseplan/robot/arm_chain.h"
#include "baseplan/ik/ceres_refine.h"
#include "baseplan/ik/kdl_ik_solver.h"
#include "baseplan/ik/db_ik_query.h"
#include "baseplan/reach/reachability_db.h"
#include "baseplan/robot/kinematics.h"

namespace {

using namespace baseplan;

constexpr int kTargets = 100;

struct Setup {
  std::shared_ptr<const robot::RobotModel> model;
  std::shared_ptr<const reach::ReachabilityDb> db;
  std::unique_ptr<ik::DbIkQuery> query;
  std::unique_ptr<robot::ArmChain> chain;
  std::unique_ptr<ik::KdlIkSolver> kdl;
  std::unique_ptr<ik::AnalyticIk> analytic;
  std::vector<Eigen::Isometry3d> targets;
  std::vector<double> free_values;  ///< each target's free-joint (first arm joint) value [rad]
  ik::RefineOptions refine;
};

const Setup& setup() {
  static const Setup s = [] {
    Setup s;
    s.model = robot::RobotModel::fromUrdfFile(std::string(BASEPLAN_SOURCE_DIR) +
                                              "/data/robots/fetch/fetch.urdf");
    if (const char* path = std::getenv("BASEPLAN_DB")) {
      s.db = reach::ReachabilityDb::load(path, s.model);
      std::fprintf(stderr, "bench_ik: database %s\n", path);
    } else {
      reach::DbBuildOptions options;
      options.joint_step = 0.5;
      options.voxels.xyz_resolution = 0.15;
      options.voxels.rpy_resolution = 0.4;
      s.db = reach::ReachabilityDb::build(s.model, options);
      std::fprintf(stderr, "bench_ik: coarse in-process database (0.5 rad, 0.15 m, 0.4 rad)\n");
    }
    std::fprintf(stderr, "bench_ik: %llu poses, %llu voxels, %d targets\n",
                 static_cast<unsigned long long>(s.db->poseCount()),
                 static_cast<unsigned long long>(s.db->voxelCount()), kTargets);
    s.query = std::make_unique<ik::DbIkQuery>(s.db);
    s.chain = std::make_unique<robot::ArmChain>(*s.model);
    ik::KdlIkOptions kdl;  // 1 solution, 30 attempts, same tolerances as the refinement
    s.kdl = std::make_unique<ik::KdlIkSolver>(s.model, kdl);
    s.analytic = std::make_unique<ik::AnalyticIk>(s.model);
    std::mt19937_64 rng(4242);
    const Eigen::VectorXd lo = s.model->armLower(), hi = s.model->armUpper();
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int t = 0; t < kTargets; ++t) {
      Eigen::VectorXd q(lo.size());
      for (int j = 0; j < q.size(); ++j) q[j] = lo[j] + (hi[j] - lo[j]) * unit(rng);
      s.targets.push_back(robot::tipPose(*s.model, q));
      s.free_values.push_back(q[0]);
    }
    return s;
  }();
  return s;
}

enum class Method { kQueryOnly, kFirst, kBest, kAny, kFirstOrNeighbourhood };

// The configuration among `configs` whose FK pose is nearest the target (|dp| + w * angle).
Eigen::VectorXd nearest(const Setup& s, const Eigen::Isometry3d& target,
                        const reach::ConfigIndex* configs, std::size_t count) {
  const reach::JointGrid& grid = s.db->jointGrid();
  Eigen::VectorXd q(grid.dof()), best_q(grid.dof());
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < count; ++k) {
    grid.decode(configs[k], q);
    const Eigen::Isometry3d X = s.chain->tipPose(q);
    const double e = (X.translation() - target.translation()).norm() +
                     s.refine.orientation_weight *
                         ik::rotationLog(target.linear().transpose() * X.linear()).norm();
    if (e < best) {
      best = e;
      best_q = q;
    }
  }
  return best_q;
}

// Solves one target with the query methods; adds the voxel size to `candidates`.
bool solveWithQuery(const Setup& s, Method method, const Eigen::Isometry3d& target,
                    double& candidates) {
  const reach::ConfigSpan span = s.db->query(target);
  candidates += static_cast<double>(span.size);
  const reach::JointGrid& grid = s.db->jointGrid();
  Eigen::VectorXd q(grid.dof());
  if (span.empty() && method == Method::kFirstOrNeighbourhood) {
    // Empty voxel: refine the configuration of the ±1 neighbourhood whose FK pose is nearest.
    const std::vector<reach::ConfigIndex> around = s.db->queryNeighbourhood(target);
    if (around.empty()) return false;
    return ik::refineIk(*s.chain, target, nearest(s, target, around.data(), around.size()),
                        s.refine)
        .converged();
  }
  if (span.empty()) return false;
  if (method == Method::kQueryOnly) return true;
  if (method == Method::kFirst || method == Method::kFirstOrNeighbourhood) {
    grid.decode(span.data[0], q);
    return ik::refineIk(*s.chain, target, q, s.refine).converged();
  }
  if (method == Method::kBest)
    return ik::refineIk(*s.chain, target, nearest(s, target, span.data, span.size), s.refine)
        .converged();
  for (reach::ConfigIndex c : span) {  // kAny
    grid.decode(c, q);
    if (ik::refineIk(*s.chain, target, q, s.refine).converged()) return true;
  }
  return false;
}

void report(benchmark::State& state, int solved, double candidates, int empty) {
  const double passes = static_cast<double>(state.iterations());
  state.counters["success"] = solved / (passes * kTargets);
  state.counters["per_query"] = benchmark::Counter(
      kTargets, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  if (solved > 0)
    state.counters["per_solved"] =
        benchmark::Counter(solved, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  if (candidates >= 0) {
    state.counters["candidates"] = candidates / (passes * kTargets);
    state.counters["empty_voxel"] = empty / (passes * kTargets);
  }
}

void BM_Query(benchmark::State& state, Method method) {
  const Setup& s = setup();
  int solved = 0, empty = 0;
  double candidates = 0;
  for (auto _ : state) {
    for (const auto& target : s.targets) {
      const double before = candidates;
      solved += solveWithQuery(s, method, target, candidates);
      empty += candidates == before;
    }
  }
  report(state, solved, candidates, empty);
}

void BM_KdlLma(benchmark::State& state) {
  const Setup& s = setup();
  int solved = 0;
  for (auto _ : state) {
    for (const auto& target : s.targets)
      solved += s.kdl->forEachCandidate(target,
                                        [](const Eigen::VectorXd&, std::uint32_t) { return true; });
  }
  report(state, solved, -1, 0);
}

void BM_AnalyticOneFreeValue(benchmark::State& state) {
  const Setup& s = setup();
  int solved = 0;
  double solutions = 0;
  ik::AnalyticSolutions out;
  for (auto _ : state) {
    for (std::size_t t = 0; t < s.targets.size(); ++t) {
      const int n = s.analytic->solveAt(s.targets[t], s.free_values[t], out);
      solved += n > 0;
      solutions += n;
    }
  }
  report(state, solved, -1, 0);
  state.counters["solutions"] = solutions / (static_cast<double>(state.iterations()) * kTargets);
}

void BM_AnalyticSweep(benchmark::State& state) {
  const Setup& s = setup();
  int solved = 0;
  double solutions = 0;
  for (auto _ : state) {
    for (const auto& target : s.targets) {
      int n = 0;
      s.analytic->forEachCandidate(target, [&n](const Eigen::VectorXd&, std::uint32_t) {
        ++n;
        return false;  // false: go on with the next candidate
      });
      solved += n > 0;
      solutions += n;
    }
  }
  report(state, solved, -1, 0);
  state.counters["solutions"] = solutions / (static_cast<double>(state.iterations()) * kTargets);
}

// 5 repetitions; reported: median (and min, robust on a shared machine) over the repetitions.
void configure(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
  b->ComputeStatistics(
      "min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); });
}

BENCHMARK_CAPTURE(BM_Query, query_only, Method::kQueryOnly)->Apply(configure);
BENCHMARK_CAPTURE(BM_Query, query_refine_first, Method::kFirst)->Apply(configure);
BENCHMARK_CAPTURE(BM_Query, query_refine_best, Method::kBest)->Apply(configure);
BENCHMARK_CAPTURE(BM_Query, query_refine_any, Method::kAny)->Apply(configure);
BENCHMARK_CAPTURE(BM_Query, query_refine_first_or_nbhd, Method::kFirstOrNeighbourhood)
    ->Apply(configure);
BENCHMARK(BM_KdlLma)->Name("BM_KdlLma/kdl_lma")->Apply(configure);
BENCHMARK(BM_AnalyticOneFreeValue)->Name("BM_Analytic/analytic_one_free_value")->Apply(configure);
BENCHMARK(BM_AnalyticSweep)->Name("BM_Analytic/analytic_sweep")->Apply(configure);

}  // namespace

BENCHMARK_MAIN();
