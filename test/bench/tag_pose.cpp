// Tag pose from the four corners beside the pose refined on the image's pixels
// (tag_image_refine.h), for one 8 cm tag at 1 m and 30 deg in a 640x480 image (fx 600).
//   build/test/bench/bench_tag_pose --benchmark_repetitions=5 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include "baseplan/perception/tag_detector.h"
#include "baseplan/perception/tag_pose.h"
#include "baseplan/perception/tag_renderer.h"
#include "test_utils/test_camera.h"

using namespace baseplan::perception;

namespace {

struct Scene {
  CameraIntrinsics K = baseplan::test::centredCamera(640, 480, 600);
  TagRender render;
  TagDetection detection;
  Scene() {
    TagPlacement t;
    t.id = 17;
    t.X_CameraTag = Eigen::Translation3d(0.03, -0.02, 1.0) *
                    Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()) *
                    Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitY());
    render = renderTags({t}, K);
    detection = TagDetector().detect(render.image).at(0);
  }
};

const Scene& scene() {
  static const Scene s;
  return s;
}

void BM_TagPose_Corners(benchmark::State& state) {
  const Scene& s = scene();
  for (auto _ : state) benchmark::DoNotOptimize(estimateTagPose(s.detection, s.K));
}

void BM_TagPose_RefinedOnImage(benchmark::State& state) {
  const Scene& s = scene();
  int pixels = 0;
  for (auto _ : state) {
    const TagPose p = estimateTagPose(s.detection, s.K, {}, s.render.image);
    pixels = p.image.pixels;
    benchmark::DoNotOptimize(p);
  }
  state.counters["pixels"] = pixels;
}

void BM_TagDetect(benchmark::State& state) {
  const Scene& s = scene();
  const TagDetector detector;
  for (auto _ : state) benchmark::DoNotOptimize(detector.detect(s.render.image));
}

}  // namespace

BENCHMARK(BM_TagDetect)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TagPose_Corners)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TagPose_RefinedOnImage)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
