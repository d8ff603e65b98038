#include "learning/pas/pas.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "body/testing/slewing_joints.h"
#include "core/check.h"
#include "learning/pas/exploration.h"

namespace ontogeny::learning::pas {
namespace {

// A physics-free head: joints slew toward their set-points at 4 rad/s. The visual feature is the
// image position of an object at a fixed direction, through a pinhole camera of 60 x 48 degrees.
class FakeHead : public body::testing::SlewingJointsBody {
 public:
  FakeHead() {
    add_group({"head", {"yaw", "pitch"}, Eigen::Vector2d(-2.0, -0.6), Eigen::Vector2d(2.0, 0.6)},
              4.0);
    add_group({"neck3", {"a", "b", "c"}, -Eigen::Vector3d::Ones(), Eigen::Vector3d::Ones()}, 4.0);
  }
  Eigen::Vector2d object{0.1, 0.05};  // yaw, pitch of the object, rad

  std::optional<Eigen::VectorXd> feature() const {
    const Eigen::VectorXd q = joint_positions("head");
    const double x = 0.5 + 0.5 * std::tan(object[0] - q[0]) / std::tan(30.0 * M_PI / 180);
    const double y = 0.5 + 0.5 * std::tan(q[1] - object[1]) / std::tan(24.0 * M_PI / 180);
    if (x < 0 || x > 1 || y < 0 || y > 1) return std::nullopt;
    return Eigen::Vector2d(x, y);
  }
};

mtrnn::MtrnnConfig head_smp() {  // paper 002 Table I, SMP head
  mtrnn::MtrnnConfig c;
  c.io = 4;
  c.fast_context = 5;
  c.slow_context = 5;
  c.tau_io = 7;
  c.tau_fast = 20;
  c.tau_slow = 20;
  return c;
}

mtrnn::TrainingOptions training() {
  mtrnn::TrainingOptions t;
  t.epochs = 3000;
  t.learning_rate = 0.02;
  return t;
}

// Runs the PAS loop at 20 Hz for `steps`; returns the visual error after each step.
std::vector<double> run_loop(FakeHead& body, const PredictiveActionSelector& pas, int steps) {
  const JointNormaliser norm{body.joint_group("head").lower, body.joint_group("head").upper};
  const Eigen::Vector2d goal(0.5, 0.5);
  std::vector<double> errors;
  for (int s = 0; s < steps; ++s) {
    const auto v = body.feature();
    if (!v) break;
    const PasStep step = pas.select(goal, *v, norm.normalise(body.joint_positions("head")));
    body.command_positions("head", norm.joints(step.p_out));
    body.advance(0.05);
    const auto after = body.feature();
    errors.push_back(after ? (goal - *after).norm() : 1.0);
  }
  return errors;
}

TEST(ConstrainedExploration, RecordsTwoSequencesPerDofPlusIdle) {
  FakeHead body;
  const auto observe = [&]() -> std::optional<Eigen::VectorXd> {
    return Eigen::Vector3d(0.5, 0.5, 0.5);
  };
  ExplorationOptions opt;
  opt.feature_dims = 3;
  const ExplorationData d =
      explore_constrained(body, "neck3", Eigen::Vector3d::Zero(), observe, opt);
  ASSERT_EQ(d.sequences.size(), 7u);  // 2N + 1
  EXPECT_EQ(d.samples, 7 * (opt.steps + 1));
  EXPECT_EQ(d.dof, (std::vector<int>{0, 0, 1, 1, 2, 2, -1}));
  // One DOF at a time: sequence 2 moves joint b up by the amplitude and nothing else.
  const auto& s = d.sequences[2];
  const Eigen::VectorXd dq =
      d.normaliser.joints(s.back().tail(3)) - d.normaliser.joints(s.front().tail(3));
  EXPECT_NEAR(dq[1], opt.amplitude, 0.05);
  EXPECT_NEAR(dq[0], 0.0, 1e-12);
  EXPECT_NEAR(dq[2], 0.0, 1e-12);
  EXPECT_THROW(explore_constrained(body, "neck3", Eigen::Vector3d(5, 0, 0), observe, opt),
               core::InternalError);
}

TEST(PredictiveActionSelector, LearnsToTrackFromTheExplorationAlone) {
  FakeHead body;
  const auto observe = [&] { return body.feature(); };
  const ExplorationData d = explore_constrained(body, "head", Eigen::Vector2d::Zero(), observe);
  EXPECT_EQ(d.sequences.size(), 5u);
  EXPECT_EQ(d.feature_missing, 0);
  std::mt19937_64 rng(4);
  const PredictiveActionSelector pas(d, head_smp(), training(), rng, {});
  EXPECT_LT(pas.training().loss_per_epoch.back(), 0.1 * pas.training().loss_per_epoch.front());

  // The object now sits elsewhere; tracking must bring it to the centre of view.
  body.object = {0.3, -0.15};
  const double before = (Eigen::Vector2d(0.5, 0.5) - *body.feature()).norm();
  const std::vector<double> errors = run_loop(body, pas, 100);
  ASSERT_FALSE(errors.empty());
  std::printf("PAS tracking: error %.3f -> %.4f after %zu steps\n", before, errors.back(),
              errors.size());
  EXPECT_GT(before, 0.3);
  EXPECT_LT(errors.back(), 0.02);  // paper 002: 1-2% residual at rest
}

TEST(PredictiveActionSelector, EvadesWhenTheSelfMotionTermFlipsSign) {
  FakeHead body;
  const auto observe = [&] { return body.feature(); };
  const ExplorationData d = explore_constrained(body, "head", Eigen::Vector2d::Zero(), observe);
  std::mt19937_64 rng(4);
  PredictiveActionSelector pas(d, head_smp(), training(), rng, {});
  pas.set_alteration(+1.0, +1.0);
  body.object = {0.0, 0.0};  // dead centre: evading must leave even this equilibrium
  const double before = (Eigen::Vector2d(0.5, 0.5) - *body.feature()).norm();
  const std::vector<double> errors = run_loop(body, pas, 30);
  ASSERT_FALSE(errors.empty());
  EXPECT_GT(errors.back(), before + 0.2);  // the object is pushed away from the centre
}

TEST(PredictiveActionSelector, NeverSeenFeatureDegradesWithoutCrashing) {
  FakeHead body;
  const auto blind = []() -> std::optional<Eigen::VectorXd> { return std::nullopt; };
  const ExplorationData d = explore_constrained(body, "head", Eigen::Vector2d::Zero(), blind);
  EXPECT_FALSE(d.feature_ever_seen);
  EXPECT_EQ(d.feature_missing, d.samples);
  std::mt19937_64 rng(1);
  const PredictiveActionSelector pas(d, head_smp(), training(), rng, {});
  // No self-motion was ever seen, so the SMP predicts (almost) no visual change for any move:
  // the PAS degrades on its predictions, moving at most what one exploration step allows.
  const Eigen::Vector2d p_in(0.5, 0.5), v_f(0.9, 0.9);
  const PasStep step = pas.select(Eigen::Vector2d(0.5, 0.5), v_f, p_in);
  EXPECT_LT((step.v_f_predicted - v_f).norm(), 0.02);
  const Eigen::VectorXd amplitude = d.normaliser.normalise(Eigen::Vector2d(0.15, 0.15)) -
                                    d.normaliser.normalise(Eigen::Vector2d(0.0, 0.0));
  EXPECT_TRUE(((step.p_out - p_in).cwiseAbs().array() <= amplitude.array() + 1e-9).all());
}

}  // namespace
}  // namespace ontogeny::learning::pas

#include "learning/pas/feature_predictor.h"

namespace ontogeny::learning::pas {
namespace {

// Straight constant-velocity passes of an object across the view, as a person moves a cup.
mtrnn::Sequence pass(const Eigen::Vector2d& start, const Eigen::Vector2d& velocity, int length) {
  mtrnn::Sequence s;
  for (int t = 0; t < length; ++t) s.push_back(start + t * velocity);
  return s;
}

TEST(FeaturePredictor, PredictsAHiddenObjectBetterThanHoldingItsLastPosition) {
  const std::vector<mtrnn::Sequence> seen{
      pass({0.2, 0.5}, {0.03, 0.0}, 20), pass({0.8, 0.45}, {-0.03, 0.0}, 20),
      pass({0.5, 0.2}, {0.0, 0.03}, 20), pass({0.45, 0.8}, {0.0, -0.03}, 20)};
  mtrnn::MtrnnConfig cfg;  // paper 002 Table I, TRFP head: 2 IO, 5 FC, 5 SC; faster IO here
  cfg.io = 2;
  cfg.tau_io = 2;
  cfg.tau_fast = 5;
  cfg.tau_slow = 20;
  mtrnn::TrainingOptions t;
  t.epochs = 3000;
  t.learning_rate = 0.02;
  std::mt19937_64 rng(6);
  const FeaturePredictor trfp(seen, cfg, t, rng);
  EXPECT_LT(trfp.training().loss_per_epoch.back(), 1e-3);
  // A new rightward pass, a little lower than the one learned: seen for 8 steps, then hidden.
  const mtrnn::Sequence truth = pass({0.22, 0.47}, {0.03, 0.0}, 14);
  const mtrnn::Sequence history(truth.begin(), truth.begin() + 8);
  const auto predicted = trfp.predict(history, 6);
  ASSERT_EQ(predicted.size(), 6u);
  double err = 0.0, hold = 0.0;
  for (std::size_t k = 0; k < 6; ++k) {
    err += (predicted[k] - truth[8 + k]).norm();
    hold += (history.back() - truth[8 + k]).norm();
  }
  err /= 6;
  hold /= 6;
  std::printf("TRFP: mean error %.4f while hidden (holding the last position: %.4f)\n", err, hold);
  EXPECT_LT(err, 0.03);
  EXPECT_LT(err, 0.5 * hold);
  EXPECT_THROW(trfp.predict({truth[0]}, 3), core::InternalError);
}

}  // namespace
}  // namespace ontogeny::learning::pas
