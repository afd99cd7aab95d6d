// Fast graspability on one 640x480 synthetic bin image, 8 rotations x 5 depth levels: the
// min-filter implementation (default) beside the plain filter2D implementation of the same masks.
//   build/test/bench/bench_graspability --benchmark_repetitions=5
//   --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include "baseplan/perception/depth_renderer.h"
#include "baseplan/perception/graspability.h"
#include "baseplan/perception/render_scene.h"
#include "test_utils/test_camera.h"

using namespace baseplan::perception;

namespace {

struct Scene {
  CameraIntrinsics K = baseplan::test::vgaCamera();
  cv::Mat depth;
  Scene() {
    RenderScene scene;
    TrayGeometry tray;
    addTray(scene, Eigen::Isometry3d::Identity(), tray);
    PileOptions pile;
    pile.part_count = 25;
    addRandomPile(scene, Eigen::Isometry3d::Identity(), tray, pile);
    DepthRenderOptions ro;
    ro.noise_sigma = 0.001;
    depth =
        renderDepth(scene, K, lookAt({0, 0, 0.7}, {0, 0, 0}, Eigen::Vector3d::UnitX()), ro).depth;
  }
};

const Scene& scene() {
  static const Scene s;
  return s;
}

void run(benchmark::State& state, GraspabilityOptions::Method method) {
  const Scene& s = scene();
  GraspabilityOptions o;
  o.method = method;
  o.num_rotations = 8;
  o.num_levels = 5;
  size_t grasps = 0;
  for (auto _ : state) {
    const GraspabilityResult r = evaluateGraspability(s.depth, s.K, o);
    grasps = r.grasps.size();
    benchmark::DoNotOptimize(grasps);
  }
  state.counters["grasps"] = static_cast<double>(grasps);
}

void BM_Graspability_MinFilter(benchmark::State& state) {
  run(state, GraspabilityOptions::Method::MinFilter);
}
void BM_Graspability_Filter2D(benchmark::State& state) {
  run(state, GraspabilityOptions::Method::Filter2D);
}

}  // namespace

BENCHMARK(BM_Graspability_MinFilter)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Graspability_Filter2D)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
