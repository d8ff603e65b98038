// One stereo vision frame on the iCub platform (paper 000, issue 5 sec. 7): both eye cameras
// rendered at 320x240, developed to a vision stage and run through the four feature detectors.
// Target: >= 60 stereo frames per second (twice the iCub's 30 Hz). Also the parts: the two
// renders alone, and development + detection alone on fixed frames.

#include <benchmark/benchmark.h>

#include <cmath>

#include "perception/developing_vision.h"
#include "perception/feature_detectors.h"
#include "sim/icub_platform.h"

namespace {

using namespace ontogeny;
namespace n = sim::icub_names;

constexpr const char* kCameras[2] = {n::kLeftCamera, n::kRightCamera};

perception::VisionScaling scaling_of(const benchmark::State& state) {
  return state.range(1) ? perception::VisionScaling::kRelativeToMature
                        : perception::VisionScaling::kPhysical;
}

// The infant's vision for the left eye's camera (both eyes' are the same), scaled as `state` says.
perception::DevelopingVision vision_of(const sim::MujocoBody& body, const benchmark::State& state) {
  perception::DevelopingVisionOptions options;
  options.scaling = scaling_of(state);
  return perception::DevelopingVision(perception::VisionTable::infant(),
                                      body.camera_intrinsics(n::kLeftCamera), options);
}

// The red ball drifts across the table so that the motion detector has something to find.
void move_toy(sim::MujocoBody& body, std::int64_t frame) {
  const double t = static_cast<double>(frame % 120) / 120.0;
  body.world().set_mocap_position(
      n::kToyBodies[0], Eigen::Vector3d(0.5, 0.15 - 0.3 * t, 0.575 + 0.02 * std::sin(6.28 * t)));
}

// Stereo frame: render, develop, detect; args: stage, scaling (0 physical, 1 relative), edge
// shapes as enclosed regions (0 closed outlines, 1 the saccades experiment's regions: prune 2 px,
// gaps 2 px).
void BM_StereoVisionFrame(benchmark::State& state) {
  const int stage = static_cast<int>(state.range(0));
  perception::FeatureOptions detector_options;
  if (state.range(2)) {
    detector_options.edge_prune_px = 2;
    detector_options.edge_gap_px = 2;
  }
  auto body = sim::make_icub_platform();
  const perception::DevelopingVision vision = vision_of(*body, state);
  perception::FeatureDetectors detectors[2] = {perception::FeatureDetectors(detector_options),
                                               perception::FeatureDetectors(detector_options)};
  perception::DevelopedImage developed[2];
  std::int64_t frame = 0;
  double targets = 0;
  for (auto _ : state) {
    move_toy(*body, frame++);
    for (int c = 0; c < 2; ++c) {
      const body::ImageRGB image = body->capture_rgb(kCameras[c]);
      vision.apply(stage, image, &developed[c]);
      const perception::Features f = detectors[c].detect(developed[c]);
      targets +=
          static_cast<double>(f.colour.size() + f.bright.size() + f.edges.size() + f.motion.size());
    }
  }
  state.counters["stereo_fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["targets_per_frame"] = targets / static_cast<double>(state.iterations());
}
BENCHMARK(BM_StereoVisionFrame)
    ->ArgNames({"stage", "relative", "regions"})
    ->Args({1, 0, 0})
    ->Args({5, 0, 0})
    ->Args({10, 0, 0})
    ->Args({1, 1, 0})
    ->Args({5, 1, 0})
    ->Args({10, 1, 0})
    ->Args({1, 1, 1})
    ->Args({10, 1, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_StereoRenderOnly(benchmark::State& state) {
  auto body = sim::make_icub_platform();
  std::int64_t frame = 0;
  for (auto _ : state) {
    move_toy(*body, frame++);
    for (const char* cam : kCameras) benchmark::DoNotOptimize(body->capture_rgb(cam));
  }
  state.counters["stereo_fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StereoRenderOnly)->Unit(benchmark::kMillisecond)->UseRealTime();

// Development and detection of both eyes' frames (rendered once, the ball moved between two).
void BM_StereoDevelopAndDetect(benchmark::State& state) {
  const int stage = static_cast<int>(state.range(0));
  auto body = sim::make_icub_platform();
  const perception::DevelopingVision vision = vision_of(*body, state);
  body::ImageRGB frames[2][2];
  for (int k = 0; k < 2; ++k) {
    move_toy(*body, 10 * k);
    for (int c = 0; c < 2; ++c) frames[k][c] = body->capture_rgb(kCameras[c]);
  }
  perception::FeatureDetectors detectors[2];
  perception::DevelopedImage developed[2];
  std::int64_t frame = 0;
  for (auto _ : state) {
    const int k = static_cast<int>(frame++ % 2);
    for (int c = 0; c < 2; ++c) {
      vision.apply(stage, frames[k][c], &developed[c]);
      benchmark::DoNotOptimize(detectors[c].detect(developed[c]));
    }
  }
  state.counters["stereo_fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StereoDevelopAndDetect)
    ->ArgNames({"stage", "relative"})
    ->Args({1, 0})
    ->Args({10, 0})
    ->Args({1, 1})
    ->Unit(benchmark::kMillisecond);

// Development alone (both eyes), per stage and scaling: the blur and the field.
void BM_StereoDevelopOnly(benchmark::State& state) {
  const int stage = static_cast<int>(state.range(0));
  auto body = sim::make_icub_platform();
  const perception::DevelopingVision vision = vision_of(*body, state);
  body::ImageRGB frames[2];
  for (int c = 0; c < 2; ++c) frames[c] = body->capture_rgb(kCameras[c]);
  perception::DevelopedImage developed[2];
  for (auto _ : state) {
    for (int c = 0; c < 2; ++c) vision.apply(stage, frames[c], &developed[c]);
    benchmark::DoNotOptimize(developed[1].image.pixels.data());
  }
}
BENCHMARK(BM_StereoDevelopOnly)
    ->ArgNames({"stage", "relative"})
    ->Args({1, 0})
    ->Args({5, 0})
    ->Args({10, 0})
    ->Args({1, 1})
    ->Args({5, 1})
    ->Args({10, 1})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
