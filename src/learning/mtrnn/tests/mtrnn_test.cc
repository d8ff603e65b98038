#include "learning/mtrnn/mtrnn.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/check.h"

namespace ontogeny::learning::mtrnn {
namespace {

constexpr double kGradientTolerance = 1e-6;  // relative, central differences at h = 1e-6

Sequence random_sequence(int io, int length, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.1, 0.9);
  Sequence x;
  for (int t = 0; t < length; ++t) {
    Eigen::VectorXd p(io);
    for (int i = 0; i < io; ++i) p[i] = u(rng);
    x.push_back(p);
  }
  return x;
}

double relative_error(double a, double b) {
  return std::abs(a - b) / std::max({1e-8, std::abs(a), std::abs(b)});
}

// Oracle: every analytic gradient against central finite differences of the loss.
void check_gradients(bool multiple_timescale, double teacher_forcing) {
  std::mt19937_64 rng(17);
  MtrnnConfig cfg;
  cfg.io = 3;
  cfg.fast_context = 4;
  cfg.slow_context = 2;
  cfg.tau_io = 2.0;
  cfg.tau_fast = 3.0;
  cfg.tau_slow = 8.0;
  cfg.multiple_timescale = multiple_timescale;
  cfg.init_weight_range = 0.8;  // large enough that the dynamics are not near-linear
  Mtrnn net(cfg, rng);
  net.mutable_parameters().bias = Eigen::VectorXd::Random(cfg.neurons()) * 0.3;
  const Sequence x = random_sequence(cfg.io, 9, rng);
  Eigen::VectorXd context = Eigen::VectorXd::Random(cfg.context());

  Parameters g{Eigen::MatrixXd::Zero(cfg.neurons(), cfg.neurons()),
               Eigen::VectorXd::Zero(cfg.neurons())};
  Eigen::VectorXd gc = Eigen::VectorXd::Zero(cfg.context());
  net.loss_and_gradient(x, context, teacher_forcing, &g, &gc);

  const double h = 1e-6;
  auto loss = [&] { return net.loss_and_gradient(x, context, teacher_forcing, nullptr, nullptr); };
  Parameters& p = net.mutable_parameters();
  for (int r = 0; r < cfg.neurons(); ++r) {
    for (int c = 0; c < cfg.neurons(); ++c) {
      if (net.connectivity()(r, c) == 0.0) {
        EXPECT_EQ(g.weights(r, c), 0.0);
        continue;
      }
      const double w = p.weights(r, c);
      p.weights(r, c) = w + h;
      const double up = loss();
      p.weights(r, c) = w - h;
      const double down = loss();
      p.weights(r, c) = w;
      EXPECT_LT(relative_error(g.weights(r, c), (up - down) / (2 * h)), kGradientTolerance)
          << "weight " << r << "," << c;
    }
    const double b = p.bias[r];
    p.bias[r] = b + h;
    const double up = loss();
    p.bias[r] = b - h;
    const double down = loss();
    p.bias[r] = b;
    EXPECT_LT(relative_error(g.bias[r], (up - down) / (2 * h)), kGradientTolerance) << "bias " << r;
  }
  for (int i = 0; i < cfg.context(); ++i) {
    const double c0 = context[i];
    context[i] = c0 + h;
    const double up = loss();
    context[i] = c0 - h;
    const double down = loss();
    context[i] = c0;
    EXPECT_LT(relative_error(gc[i], (up - down) / (2 * h)), kGradientTolerance) << "context " << i;
  }
}

TEST(MtrnnGradient, MatchesFiniteDifferencesOpenLoop) { check_gradients(false, 1.0); }
TEST(MtrnnGradient, MatchesFiniteDifferencesClosedLoop) { check_gradients(false, 0.0); }
TEST(MtrnnGradient, MatchesFiniteDifferencesMixedMultipleTimescale) { check_gradients(true, 0.4); }

TEST(Mtrnn, ConnectivityFollowsTheTimescaleMode) {
  std::mt19937_64 rng(1);
  MtrnnConfig cfg;  // paper 002 Table I, SMP head: 4 IO, 5 FC, 5 SC
  cfg.multiple_timescale = true;
  const Mtrnn multi(cfg, rng);
  const auto& m = multi.connectivity();
  EXPECT_EQ(m.block(0, 9, 4, 5).sum(), 0.0);    // SC -> IO cut
  EXPECT_EQ(m.block(9, 0, 5, 4).sum(), 0.0);    // IO -> SC cut
  EXPECT_EQ(m.block(0, 4, 4, 5).sum(), 20.0);   // FC -> IO kept
  EXPECT_EQ(m.topLeftCorner(4, 4).sum(), 0.0);  // no IO -> IO
  cfg.multiple_timescale = false;
  const Mtrnn single(cfg, rng);
  EXPECT_EQ(single.connectivity().block(0, 9, 4, 5).sum(), 20.0);
}

// Three 2-D trajectories of 25 steps (circle, figure-eight, line), as the PAS's exploration
// produces per DOF: one network learns all three, each recalled from its own initial context.
std::vector<Sequence> known_sequences() {
  std::vector<Sequence> out(3);
  for (int t = 0; t < 25; ++t) {
    const double a = 2.0 * std::numbers::pi * t / 24.0;
    out[0].push_back(Eigen::Vector2d(0.5 + 0.3 * std::cos(a), 0.5 + 0.3 * std::sin(a)));
    out[1].push_back(Eigen::Vector2d(0.5 + 0.3 * std::sin(a), 0.5 + 0.2 * std::sin(2 * a)));
    out[2].push_back(Eigen::Vector2d(0.2 + 0.025 * t, 0.8 - 0.02 * t));
  }
  return out;
}

TEST(Mtrnn, LearnsKnownSequencesToAStatedError) {
  std::mt19937_64 rng(3);
  MtrnnConfig cfg;
  cfg.io = 2;
  cfg.fast_context = 10;
  cfg.slow_context = 5;
  cfg.tau_io = 2.0;
  cfg.tau_fast = 4.0;
  cfg.tau_slow = 10.0;
  Mtrnn net(cfg, rng);
  const auto sequences = known_sequences();
  TrainingOptions opt;
  opt.epochs = 3000;
  opt.learning_rate = 0.02;
  const TrainingResult r = train(net, sequences, opt);
  std::printf("MTRNN loss: first %.4g, last %.4g after %d epochs\n", r.loss_per_epoch.front(),
              r.loss_per_epoch.back(), r.epochs);
  // Learning happened: the error fell by orders of magnitude, to below a stated bound.
  EXPECT_LT(r.loss_per_epoch.back(), 1e-3);
  EXPECT_LT(r.loss_per_epoch.back(), 0.05 * r.loss_per_epoch.front());
  for (std::size_t i = 0; i < sequences.size(); ++i) {
    EXPECT_LT(mean_squared_error(net, sequences[i], r.initial_contexts[i], 1.0), 2e-3) << i;
  }
  // The initial contexts identify the sequences: each recalls its own best.
  for (std::size_t i = 0; i < sequences.size(); ++i) {
    for (std::size_t j = 0; j < sequences.size(); ++j) {
      if (i == j) continue;
      EXPECT_LT(mean_squared_error(net, sequences[i], r.initial_contexts[i], 0.0),
                mean_squared_error(net, sequences[i], r.initial_contexts[j], 0.0));
    }
  }
}

TEST(Mtrnn, TrainingStopsAtTheEpochTheStopIsRequested) {
  // Property: asked before every epoch, a stop after k answers ends training after k epochs,
  // and those k epochs are the first k of an unstopped training (same weights path).
  std::mt19937_64 rng_a(3), rng_b(3);
  MtrnnConfig cfg;
  cfg.io = 2;
  Mtrnn stopped_net(cfg, rng_a), full_net(cfg, rng_b);
  const auto sequences = known_sequences();
  TrainingOptions opt;
  opt.epochs = 200;
  int asked = 0;
  opt.stop_requested = [&] { return ++asked > 37; };
  const TrainingResult stopped = train(stopped_net, sequences, opt);
  EXPECT_TRUE(stopped.stopped);
  EXPECT_EQ(stopped.epochs, 37);
  EXPECT_EQ(asked, 38);
  opt.stop_requested = nullptr;
  const TrainingResult full = train(full_net, sequences, opt);
  EXPECT_FALSE(full.stopped);
  EXPECT_EQ(full.epochs, 200);
  for (int e = 0; e < 37; ++e) EXPECT_EQ(stopped.loss_per_epoch[e], full.loss_per_epoch[e]);
}

TEST(Mtrnn, ContinueAfterAgreesWithPredictAndGenerate) {
  // Two implementations agree: feeding a one-pattern history and continuing closed loop is
  // generate(); continuing after a full history matches the open-loop prediction's last step.
  std::mt19937_64 rng(5);
  MtrnnConfig cfg;
  cfg.io = 2;
  cfg.init_weight_range = 0.7;
  const Mtrnn net(cfg, rng);
  const Eigen::VectorXd ctx = Eigen::VectorXd::Random(cfg.context());
  const auto seq = known_sequences()[1];
  const auto gen = net.generate(seq[0], ctx, 6);
  const auto cont = net.continue_after({seq[0]}, ctx, 6);
  ASSERT_EQ(gen.size(), cont.size());
  for (std::size_t i = 0; i < gen.size(); ++i) EXPECT_NEAR((gen[i] - cont[i]).norm(), 0.0, 1e-12);
  const mtrnn::Sequence history(seq.begin(), seq.begin() + 10);
  const auto open = net.predict(history, ctx, 1.0);
  const auto next = net.continue_after(history, ctx, 1);
  ASSERT_EQ(next.size(), 1u);
  // predict() on history + one padding pattern gives, as its last output, the step after it.
  mtrnn::Sequence padded = history;
  padded.push_back(history.back());
  EXPECT_NEAR((net.predict(padded, ctx, 1.0).back() - next[0]).norm(), 0.0, 1e-12);
  EXPECT_EQ(open.size(), history.size() - 1);
}

TEST(Mtrnn, TrainingIsDeterministicUnderASeed) {
  auto run = [] {
    std::mt19937_64 rng(9);
    MtrnnConfig cfg;
    cfg.io = 2;
    Mtrnn net(cfg, rng);
    TrainingOptions opt;
    opt.epochs = 50;
    const TrainingResult r = train(net, known_sequences(), opt);
    return std::make_pair(net.parameters().weights, r.loss_per_epoch);
  };
  const auto a = run(), b = run();
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);
}

TEST(Mtrnn, MisuseIsAFailedCheck) {
  std::mt19937_64 rng(1);
  MtrnnConfig cfg;
  cfg.tau_io = 0.5;
  EXPECT_THROW(Mtrnn(cfg, rng), core::InternalError);
  cfg = {};
  Mtrnn net(cfg, rng);
  try {
    net.predict({Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(0.5, 0.5)},
                Eigen::VectorXd::Zero(cfg.context()), 1.0);
    FAIL() << "expected an InternalError";
  } catch (const core::InternalError& e) {
    // IO is 4, the patterns are 2-D.
    EXPECT_THAT(e.what(), ::testing::HasSubstr("MTRNN: pattern of dimension 2, expected 4"));
  }
  EXPECT_THROW(train(net, {}, {}), core::InternalError);
}

}  // namespace
}  // namespace ontogeny::learning::mtrnn
