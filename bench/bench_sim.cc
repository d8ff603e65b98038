// Throughput of the hand-eye platform: physics steps per second with both arms and the eye
// moving, and eye-camera frames per second (320x240, OSMesa unless ONTOGENY_GL=egl).

#include <benchmark/benchmark.h>

#include <cmath>

#include "sim/handeye_platform.h"

namespace {

namespace n = ontogeny::sim::handeye_names;

// Sweeps both arms and the eye back and forth with velocity commands.
void drive(ontogeny::sim::MujocoBody& body, int period) {
  const double s = (period / 50) % 2 == 0 ? 1.0 : -1.0;
  body.command_velocities(n::kLeftArm, Eigen::Vector2d(0.8 * s, 1.0 * s));
  body.command_velocities(n::kRightArm, Eigen::Vector2d(-0.8 * s, 1.0 * s));
  body.command_velocities(n::kEye, Eigen::Vector2d(0.3 * s, 0.2 * s));
}

void BM_PhysicsSteps(benchmark::State& state) {
  auto body = ontogeny::sim::make_handeye_platform();
  int period = 0;
  const std::uint64_t start = body->physics_steps();
  for (auto _ : state) {
    if (period % 50 == 0) drive(*body, period);
    body->advance(body->control_period());
    ++period;
  }
  const double steps = static_cast<double>(body->physics_steps() - start);
  state.counters["steps_per_s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
  state.counters["realtime_factor"] =
      benchmark::Counter(steps * body->timestep(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PhysicsSteps)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_CaptureRgb320x240(benchmark::State& state) {
  auto body = ontogeny::sim::make_handeye_platform();
  body->capture_rgb(n::kEyeCamera);  // make the GL context outside the timing
  int period = 0;
  for (auto _ : state) {
    state.PauseTiming();
    if (period % 50 == 0) drive(*body, period);
    body->advance(body->control_period());
    ++period;
    state.ResumeTiming();
    benchmark::DoNotOptimize(body->capture_rgb(n::kEyeCamera));
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
// Real time: OSMesa (llvmpipe) renders on worker threads, so CPU time would flatter it.
BENCHMARK(BM_CaptureRgb320x240)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CaptureDepth320x240(benchmark::State& state) {
  auto body = ontogeny::sim::make_handeye_platform();
  body->capture_depth(n::kEyeCamera);
  for (auto _ : state) benchmark::DoNotOptimize(body->capture_depth(n::kEyeCamera));
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CaptureDepth320x240)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
