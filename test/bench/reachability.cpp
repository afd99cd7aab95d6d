// Reachability database benchmarks: load time and voxel lookup (the IK query) on random reachable
// poses. DB: $BASEPLAN_DB (e.g. the paper-resolution file from build_reachability_db), else a
// coarse DB built in-process. Run: build/test/bench/bench_reachability [--benchmark_repetitions=5]

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <random>

#include "baseplan/reach/reachability_db.h"
#include "baseplan/robot/kinematics.h"

namespace {

using namespace baseplan;

std::shared_ptr<const robot::RobotModel> fetchModel() {
  return robot::RobotModel::fromUrdfFile(std::string(BASEPLAN_SOURCE_DIR) +
                                         "/data/robots/fetch/fetch.urdf");
}

std::shared_ptr<const reach::ReachabilityDb> benchDb() {
  static std::shared_ptr<const reach::ReachabilityDb> db = [] {
    const auto model = fetchModel();
    if (const char* path = std::getenv("BASEPLAN_DB"))
      return reach::ReachabilityDb::load(path, model);
    reach::DbBuildOptions options;
    options.joint_step = 0.6;
    return reach::ReachabilityDb::build(model, options);
  }();
  return db;
}

std::vector<Eigen::Isometry3d> randomReachablePoses(const reach::ReachabilityDb& db, int n) {
  std::mt19937 rng(42);
  std::vector<Eigen::Isometry3d> poses;
  const Eigen::VectorXd lo = db.model().armLower(), hi = db.model().armUpper();
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd q(lo.size());
    for (int j = 0; j < q.size(); ++j)
      q[j] = std::uniform_real_distribution<double>(lo[j], hi[j])(rng);
    poses.push_back(robot::tipPose(db.model(), q));
  }
  return poses;
}

void BM_VoxelLookup(benchmark::State& state) {
  const auto db = benchDb();
  const auto poses = randomReachablePoses(*db, 4096);
  std::size_t i = 0, found = 0;
  for (auto _ : state) {
    const reach::ConfigSpan span = db->query(poses[i++ & 4095]);
    found += span.size;
    benchmark::DoNotOptimize(span.data);
  }
  state.counters["configs_per_query"] = static_cast<double>(found) / state.iterations();
  state.counters["db_poses"] = static_cast<double>(db->poseCount());
}
BENCHMARK(BM_VoxelLookup);

void BM_LoadDatabase(benchmark::State& state) {
  const char* path = std::getenv("BASEPLAN_DB");
  if (!path) {
    state.SkipWithError("set BASEPLAN_DB to a database file to time loading");
    return;
  }
  const auto model = fetchModel();
  for (auto _ : state) benchmark::DoNotOptimize(reach::ReachabilityDb::load(path, model));
}
BENCHMARK(BM_LoadDatabase)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
