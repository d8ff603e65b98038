// Vision cost per frame on the hand-eye platform: detecting the green stimuli in a rendered
// 320x240 frame (VS), and a whole look (render + detect) as the learners do it.

#include <benchmark/benchmark.h>

#include "learning/handeye/visual_system.h"
#include "perception/color_blobs.h"
#include "sim/handeye_platform.h"

namespace {

using namespace ontogeny;

void BM_DetectGreenBlobs320x240(benchmark::State& state) {
  auto body = sim::make_handeye_platform();
  body->world().set_mocap_position(sim::handeye_names::kObjectBodies[0],
                                   Eigen::Vector3d(0.1, 0.3, 0.03));
  const body::ImageRGB frame = body->capture_rgb(sim::handeye_names::kEyeCamera);
  for (auto _ : state) {
    auto blobs = perception::find_color_blobs(frame, perception::green(), 6);
    benchmark::DoNotOptimize(blobs);
  }
}
BENCHMARK(BM_DetectGreenBlobs320x240)->Unit(benchmark::kMillisecond);

void BM_LookRenderAndDetect(benchmark::State& state) {
  auto body = sim::make_handeye_platform();
  learning::handeye::VisualSystem vision(*body, {});
  for (auto _ : state) {
    auto seen = vision.look();
    benchmark::DoNotOptimize(seen);
  }
}
BENCHMARK(BM_LookRenderAndDetect)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
