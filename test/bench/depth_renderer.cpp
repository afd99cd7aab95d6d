// Synthetic depth renderer: one 640x480 render of a tray with a ~50-part random pile, with the
// per-primitive projected-bounds cull (renderDepth) beside a brute-force per-pixel loop over all
// primitives (same intersection maths, no cull) as the reference method.
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>

#include "baseplan/perception/depth_renderer.h"
#include "test_utils/test_camera.h"

using namespace baseplan::perception;

namespace {

using baseplan::test::vgaCamera;

RenderScene pileScene() {
  RenderScene scene;
  addTable(scene, Eigen::Isometry3d::Identity(), {1.2, 0.8});
  addTray(scene, Eigen::Isometry3d::Identity());
  PileOptions pile;
  pile.part_count = 60;
  pile.max_height = 0.2;
  addRandomPile(scene, Eigen::Isometry3d::Identity(), TrayGeometry{}, pile);
  return scene;
}

const Eigen::Isometry3d kCamera = lookAt({0.1, -0.2, 0.7}, {0, 0, 0});

// Brute force: every pixel against every box (slab test), no culling. Boxes only (cylinders are
// counted in the scene size but this reference skips them), so it is a lower bound on its cost.
double bruteForceBoxes(const RenderScene& scene, const CameraIntrinsics& K,
                       const Eigen::Isometry3d& X_WC) {
  std::vector<Eigen::Isometry3d> X_BC;
  for (const auto& b : scene.boxes) X_BC.push_back(b.X_WorldBox.inverse() * X_WC);
  double sum = 0;
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      double best = std::numeric_limits<double>::infinity();
      const Eigen::Vector3d d_C((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
      for (size_t k = 0; k < scene.boxes.size(); ++k) {
        const Eigen::Vector3d o = X_BC[k].translation(), d = X_BC[k].linear() * d_C;
        const Eigen::Vector3d h = scene.boxes[k].size / 2;
        double t0 = -1e300, t1 = 1e300;
        for (int a = 0; a < 3; ++a) {
          double lo = (-h[a] - o[a]) / d[a], hi = (h[a] - o[a]) / d[a];
          if (lo > hi) std::swap(lo, hi);
          t0 = std::max(t0, lo);
          t1 = std::min(t1, hi);
        }
        if (t0 <= t1 && t0 > 0) best = std::min(best, t0);
      }
      if (std::isfinite(best)) sum += best;
    }
  return sum;
}

void BM_RenderDepthCulled(benchmark::State& state) {
  const RenderScene scene = pileScene();
  DepthRenderOptions opt;
  opt.noise_sigma = 0.001;
  for (auto _ : state)
    benchmark::DoNotOptimize(renderDepth(scene, vgaCamera(), kCamera, opt).hit_pixels);
  state.counters["primitives"] = double(scene.boxes.size() + scene.cylinders.size());
}
BENCHMARK(BM_RenderDepthCulled)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

void BM_BruteForceBoxesOnly(benchmark::State& state) {
  const RenderScene scene = pileScene();
  for (auto _ : state) benchmark::DoNotOptimize(bruteForceBoxes(scene, vgaCamera(), kCamera));
  state.counters["boxes"] = double(scene.boxes.size());
}
BENCHMARK(BM_BruteForceBoxesOnly)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
