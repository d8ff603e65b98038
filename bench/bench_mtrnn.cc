// MTRNN training cost per epoch at paper 002's sizes (Table I): the head SMP (4 IO, 5 FC, 5 SC)
// on 5 sequences (2N+1, N = 2 DOF) and the arm SMP (8 IO, 15 FC, 5 SC) on 11 sequences
// (N = 5 DOF), about 12 steps each (126 samples at 20 Hz for the arm).

#include <benchmark/benchmark.h>

#include "learning/mtrnn/mtrnn.h"

namespace {

using namespace ontogeny::learning::mtrnn;

void BM_TrainEpoch(benchmark::State& state) {
  const int io = static_cast<int>(state.range(0));
  const int fast = static_cast<int>(state.range(1));
  const int sequences = static_cast<int>(state.range(2));
  std::mt19937_64 rng(1);
  MtrnnConfig cfg;
  cfg.io = io;
  cfg.fast_context = fast;
  cfg.slow_context = 5;
  Mtrnn net(cfg, rng);
  std::uniform_real_distribution<double> u(0.1, 0.9);
  std::vector<Sequence> data(static_cast<std::size_t>(sequences));
  for (auto& s : data) {
    for (int t = 0; t < 12; ++t) {
      Eigen::VectorXd p(io);
      for (int i = 0; i < io; ++i) p[i] = u(rng);
      s.push_back(p);
    }
  }
  TrainingOptions opt;
  opt.epochs = 1;
  for (auto _ : state) {
    auto r = train(net, data, opt);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_TrainEpoch)->Args({4, 5, 5})->Args({8, 15, 11})->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
