// Checkpoints of the reaching learners: a learner restored from its state JSON (through text) and
// fed the same continued sequence as the saved one gives bit-identical outputs and state.
#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "core/check.h"
#include "core/rng_state.h"
#include "learning/reaching/gaze_reach.h"
#include "learning/reaching/reach_learner.h"
#include "learning/reaching/reflexes.h"
#include "learning/reaching/tests/fake_arm.h"

namespace ontogeny::learning::reaching {
namespace {

using testing::FakeArm;

ArmKinematics left_arm() { return ArmKinematics(ArmGeometry{}); }

// The document as a checkpoint file would give it back.
nlohmann::json through_text(const nlohmann::json& j) { return nlohmann::json::parse(j.dump()); }

// A generator in the state of `rng`, by way of its saved text.
std::mt19937_64 copy_of(const std::mt19937_64& rng) {
  std::mt19937_64 copy;
  core::restore_rng(copy, core::rng_state(rng));
  return copy;
}

void expect_same_move(const ReachMove& a, const ReachMove& b) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a.target[i], b.target[i]);
    EXPECT_EQ(a.hand[i], b.hand[i]);
  }
  EXPECT_EQ(a.error, b.error);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.babbles, b.babbles);
  EXPECT_EQ(a.reached, b.reached);
  EXPECT_EQ(a.stuck, b.stuck);
  EXPECT_EQ(a.new_k_field, b.new_k_field);
  EXPECT_EQ(a.new_m_field, b.new_m_field);
}

// Movements of both types and a learned reflex end point.
void practise(ReachLearner& learner, FakeArm& arm, std::mt19937_64& rng, int movements) {
  for (int i = 0; i < movements; ++i) {
    const auto type = i % 3 == 0 ? MovementType::kElbowLocked : MovementType::kVisual;
    learner.move(arm, learner.random_target(rng), type, rng);
    if (i % 10 == 0) learner.learn_here(arm);
  }
}

TEST(ReachLearnerCheckpoint, ARestoredLearnerMovesExactlyAsTheSavedOne) {
  ReachLearner saved(left_arm(), "left_arm");
  FakeArm arm;
  std::mt19937_64 rng(11);
  practise(saved, arm, rng, 80);
  const nlohmann::json state = saved.state_json();
  ReachLearner restored(left_arm(), "left_arm");
  restored.restore_state(through_text(state));
  EXPECT_EQ(restored.state_json().dump(), state.dump());
  EXPECT_EQ(restored.k_pop(), saved.k_pop());
  EXPECT_EQ(restored.samples(), saved.samples());

  // The same continued sequence, each on its own arm from the home posture.
  FakeArm arm_a, arm_b;
  std::mt19937_64 rng_b = copy_of(rng);
  for (int i = 0; i < 40; ++i) {
    const auto type = i % 2 == 0 ? MovementType::kVisual : MovementType::kElbowLocked;
    const ReachMove a = saved.move(arm_a, saved.random_target(rng), type, rng);
    const ReachMove b = restored.move(arm_b, restored.random_target(rng_b), type, rng_b);
    expect_same_move(a, b);
  }
  EXPECT_EQ(restored.state_json().dump(), saved.state_json().dump());
}

TEST(ReachLearnerCheckpoint, MalformedStateIsRefusedAndChangesNothing) {
  ReachLearner learner(left_arm(), "left_arm");
  FakeArm arm;
  std::mt19937_64 rng(12);
  practise(learner, arm, rng, 20);
  const nlohmann::json good = learner.state_json();
  ReachLearner target(left_arm(), "left_arm");
  const std::string before = target.state_json().dump();
  EXPECT_THROW(target.restore_state(nlohmann::json::array()), core::InternalError);
  nlohmann::json missing = good;
  missing.erase("k_to_m");
  EXPECT_THROW(target.restore_state(missing), core::InternalError);
  nlohmann::json short_samples = good;
  short_samples["samples"].erase(0);  // one list fewer than sample fields
  EXPECT_THROW(target.restore_state(short_samples), core::InternalError);
  nlohmann::json bad_dq = good;
  bad_dq["samples"][0][0]["dq"] = {1.0, 2.0};
  EXPECT_THROW(target.restore_state(bad_dq), core::InternalError);
  EXPECT_EQ(target.state_json().dump(), before);
  // A learner with other K fields cannot take this one's maps.
  ReachOptions other;
  other.k_radius = 0.03;
  ReachLearner different(left_arm(), "left_arm", other);
  EXPECT_THROW(different.restore_state(good), core::InternalError);
}

GazeReach gaze_patch(std::mt19937_64& rng, int links, GazeReach learner = GazeReach()) {
  std::uniform_real_distribution<double> yaw(-10, 10), pitch(-20, 0), verg(8, 12), k(0.1, 0.3);
  for (int i = 0; i < links; ++i) {
    const Gaze g{yaw(rng), pitch(rng), verg(rng)};
    learner.learn(g, Eigen::Vector3d(k(rng), k(rng), k(rng)), Eigen::VectorXd::Constant(6, k(rng)));
  }
  return learner;
}

TEST(GazeReachCheckpoint, ARestoredGazeReachEstimatesExactlyAsTheSavedOne) {
  std::mt19937_64 rng(13);
  GazeReach saved = gaze_patch(rng, 150);
  const nlohmann::json state = saved.state_json();
  GazeReach restored;
  restored.restore_state(through_text(state));
  EXPECT_EQ(restored.state_json().dump(), state.dump());
  std::mt19937_64 rng_b = copy_of(rng);
  saved = gaze_patch(rng, 50, std::move(saved));
  restored = gaze_patch(rng_b, 50, std::move(restored));
  std::uniform_real_distribution<double> yaw(-10, 10), pitch(-20, 0), verg(8, 12);
  for (int i = 0; i < 50; ++i) {
    const Gaze g{yaw(rng), pitch(rng), verg(rng)};
    const auto a = saved.estimate(g);
    const auto b = restored.estimate(g);
    ASSERT_EQ(a.has_value(), b.has_value());
    if (a) {
      for (int d = 0; d < 3; ++d) EXPECT_EQ(a->k[d], b->k[d]);
      EXPECT_EQ(a->samples, b->samples);
    }
    EXPECT_EQ(saved.nearest_link_deg(g), restored.nearest_link_deg(g));
  }
  EXPECT_EQ(saved.head_near(Eigen::Vector3d::Constant(0.2), 0.1),
            restored.head_near(Eigen::Vector3d::Constant(0.2), 0.1));
  EXPECT_EQ(restored.state_json().dump(), saved.state_json().dump());
}

TEST(GazeReachCheckpoint, MalformedStateIsRefused) {
  std::mt19937_64 rng(14);
  const nlohmann::json good = gaze_patch(rng, 20).state_json();
  GazeReach target;
  EXPECT_THROW(target.restore_state(nlohmann::json::object()), core::InternalError);
  nlohmann::json field = good;
  field["links"][0]["v_field"] = 1000;
  EXPECT_THROW(target.restore_state(field), core::InternalError);
  nlohmann::json gaze = good;
  gaze["links"][0]["gaze"] = {1.0, 2.0};
  EXPECT_THROW(target.restore_state(gaze), core::InternalError);
  GazeReachOptions other;
  other.v_radius_deg = 4.0;
  GazeReach different(other);
  EXPECT_THROW(different.restore_state(good), core::InternalError);
  EXPECT_EQ(target.links(), 0);
}

TEST(MovementDeckCheckpoint, ARestoredDeckDealsExactlyAsTheSavedOne) {
  const auto& timeline = core::paper000_arm_timeline();
  const MovementDeck fresh(10);
  EXPECT_EQ(fresh.to_json()["row"], nlohmann::json({-1.0, -1.0, -1.0}));  // nothing dealt yet
  EXPECT_EQ(MovementDeck::from_json(through_text(fresh.to_json())).to_json().dump(),
            fresh.to_json().dump());
  MovementDeck saved(10);
  std::mt19937_64 rng(15);
  for (int i = 0; i < 7; ++i) saved.deal(timeline[2], rng);  // a partly dealt deck
  const nlohmann::json state = saved.to_json();
  MovementDeck restored = MovementDeck::from_json(through_text(state));
  EXPECT_EQ(restored.to_json().dump(), state.dump());
  std::mt19937_64 rng_b = copy_of(rng);
  for (int i = 0; i < 30; ++i) {
    const auto& row = timeline[static_cast<std::size_t>(2 + i / 10) % timeline.size()];
    EXPECT_EQ(saved.deal(row, rng), restored.deal(row, rng_b)) << i;
  }
  EXPECT_EQ(restored.to_json().dump(), saved.to_json().dump());
}

TEST(MovementDeckCheckpoint, MalformedDocumentsAreRefused) {
  MovementDeck deck(4);
  std::mt19937_64 rng(16);
  deck.deal(core::paper000_arm_timeline()[3], rng);
  const nlohmann::json good = deck.to_json();
  EXPECT_THROW(MovementDeck::from_json(nlohmann::json::array()), core::InternalError);
  nlohmann::json card = good;
  card["deck"][0] = "X";
  EXPECT_THROW(MovementDeck::from_json(card), core::InternalError);
  nlohmann::json too_many = good;
  for (int i = 0; i < 4; ++i) too_many["deck"].push_back("R");
  EXPECT_THROW(MovementDeck::from_json(too_many), core::InternalError);
  nlohmann::json row = good;
  row["row"] = {1.0, 2.0};
  EXPECT_THROW(MovementDeck::from_json(row), core::InternalError);
  nlohmann::json cards = good;
  cards["cards"] = 0;
  EXPECT_THROW(MovementDeck::from_json(cards), core::InternalError);
}

}  // namespace
}  // namespace ontogeny::learning::reaching
