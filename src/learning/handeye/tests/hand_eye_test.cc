#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "learning/handeye/hand_eye_learner.h"
#include "learning/handeye/tests/fake_body.h"
#include "learning/handeye/visual_system.h"

namespace ontogeny::learning::handeye {
namespace {

using testing::FakeBody;

HandEyeOptions arm_options() {
  HandEyeOptions o;
  o.arm_group = "arm";
  o.touch_sensor = "touch";
  return o;
}

// Babbling needs things to look at: a few green toys on the table, as in the saccade study [31].
void learn_saccades(FakeBody& body, VisualSystem& vision, std::mt19937_64& rng) {
  body.add_object({-0.3, 0.1});
  body.add_object({0.2, 0.35});
  body.add_object({0.1, 0.05});
  vision.learn_by_babbling(200, 100, rng);
  body.clear_objects();
  body.command_positions("eye", Eigen::Vector2d::Zero());
  body.advance(0.5);
}

// A body and a visual system whose saccades were learned, from a seeded stream that goes on.
struct SaccadesLearned {
  explicit SaccadesLearned(std::uint64_t seed) : vision(body, {}), rng(seed) {
    learn_saccades(body, vision, rng);
  }
  FakeBody body;
  VisualSystem vision;
  std::mt19937_64 rng;
};

// Fraction of toys at random positions fixated within two saccades, and the median error of one.
struct SaccadeScore {
  double fixated_within_two = 0;
  double median_first_error = 0;
};
SaccadeScore score_saccades(FakeBody& body, VisualSystem& vision, int trials,
                            std::mt19937_64& rng) {
  std::uniform_real_distribution<double> ux(-0.35, 0.35), uy(0.0, 0.4);
  int good = 0;
  std::vector<double> first;
  auto look_from_centre = [&] {
    body.command_positions("eye", Eigen::Vector2d::Zero());
    body.advance(0.5);
    return vision.look();
  };
  for (int t = 0; t < trials; ++t) {
    body.clear_objects();
    const auto before = look_from_centre();
    const Eigen::Vector2d toy(ux(rng), uy(rng));
    body.add_object(toy);
    const auto fresh = vision.changes(before, vision.look());
    if (fresh.empty()) continue;  // hidden behind the fingertip
    const Eigen::Vector2d x = fresh.front().retina;
    // One saccade, by hand, to measure its error; then a full fixation from the same start.
    const auto motor = vision.saccade_motor(x);
    if (!motor) {
      first.push_back(x.norm());  // no saccade possible: the error stays where it was
      continue;
    }
    body.command_positions("eye", *motor);
    body.advance(0.5);
    const auto after = vision.look();
    double err = x.norm();
    for (const auto& s : after) err = std::min(err, s.retina.norm());
    first.push_back(err);
    look_from_centre();
    const Fixation fix = vision.fixate(x);
    if (fix.fixated && fix.saccades <= 2) ++good;
  }
  body.clear_objects();
  std::sort(first.begin(), first.end());
  return {static_cast<double>(good) / trials, first.empty() ? 0.0 : first[first.size() / 2]};
}

TEST(VisualSystem, SaccadeBabblingLearnsToFixate) {
  FakeBody body;
  body.command_positions("arm", Eigen::Vector2d(-1.3, 0.0));  // park the hand at the edge of view
  body.advance(1.0);
  VisualSystem vision(body, {});
  std::mt19937_64 rng(11);
  const SaccadeScore before = score_saccades(body, vision, 20, rng);
  EXPECT_EQ(before.fixated_within_two, 0.0);  // nothing learned: no saccade is possible
  EXPECT_EQ(vision.vm().learned_count(), 0);
  learn_saccades(body, vision, rng);
  EXPECT_GT(vision.vm().learned_count(), 60);
  const SaccadeScore after = score_saccades(body, vision, 40, rng);
  std::printf("saccades: before %.1f px, after %.1f px, within two %.2f, fields %d\n",
              before.median_first_error, after.median_first_error, after.fixated_within_two,
              vision.vm().learned_count());
  EXPECT_GE(after.fixated_within_two, 0.8);
  EXPECT_LT(after.median_first_error, 0.25 * before.median_first_error);
}

TEST(VisualSystem, DroppedFramesAreSurvived) {
  FakeBody body;
  VisualSystem vision(body, {});
  body.set_frames_dropped(true);
  EXPECT_TRUE(vision.look().empty());
  std::mt19937_64 rng(1);
  const BabbleStats stats = vision.learn_by_babbling(10, 5, rng);
  EXPECT_EQ(stats.samples, 0);
}

TEST(HandEyeLearner, RepeatMovementLinksThenIgnoresTheSamePlace) {
  SaccadesLearned robot(5);
  auto& [body, vision, rng] = robot;
  HandEyeOptions options = arm_options();
  options.link_second_position = false;  // the paper's rule first: one link, at P1
  // Independent uniform targets, so that replaying the generator replays the movement.
  options.target_draw = TargetDraw::kUniform;
  HandEyeLearner learner(body, vision, options);

  // The first seen movement cannot be predicted: the eye follows, the repeat movement runs
  // its three steps and makes the VMM's first link.
  MovementOutcome first;
  int movement = 0;
  std::mt19937_64 replay = rng;
  while (first.kind == MovementKind::kUnseen && movement < 10) {
    replay = rng;
    first = learner.learn_movement(rng, ++movement);
  }
  ASSERT_EQ(first.kind, MovementKind::kRepeated);
  EXPECT_TRUE(first.confirmed);
  ASSERT_TRUE(first.link_made);
  EXPECT_EQ(first.link_kind, core::LinkKind::kNew);
  EXPECT_EQ(learner.links().new_count(), 1);
  ASSERT_EQ(learner.short_term_memory().size(), 3u);  // P1, P2, back at P1
  const auto& memory = learner.short_term_memory();
  EXPECT_EQ(memory[0].hsm_field, memory[2].hsm_field);
  EXPECT_NE(memory[0].joints, memory[1].joints);

  // Park the hand elsewhere, then replay the same random movement: now a link explains it.
  learner.move_arm(Eigen::Vector2d(1.2, 0.3));
  const MovementOutcome again = learner.learn_movement(replay, ++movement);
  EXPECT_EQ(again.kind, MovementKind::kIgnored);
  EXPECT_EQ(learner.ignored(), 1);
  EXPECT_EQ(learner.repeated(), 1);
}

TEST(HandEyeLearner, SecondPositionLinkIsMadeAtP2) {
  SaccadesLearned robot(5);
  auto& [body, vision, rng] = robot;
  HandEyeLearner learner(body, vision, arm_options());  // link_second_position on by default
  MovementOutcome first;
  for (int m = 1; first.kind == MovementKind::kUnseen && m < 10; ++m) {
    first = learner.learn_movement(rng, m);
  }
  ASSERT_TRUE(first.confirmed);
  ASSERT_EQ(learner.link_records().size(), 2u);
  const auto& memory = learner.short_term_memory();
  EXPECT_EQ(learner.link_records()[0].joints, memory[0].joints);  // P1
  EXPECT_EQ(learner.link_records()[1].joints, memory[1].joints);  // P2
  EXPECT_EQ(learner.link_records()[1].hsm_field, memory[1].hsm_field);
}

// Places a toy where the hand can reach and asks the learner to reach it; true on contact.
double reach_rate(FakeBody& body, VisualSystem& vision, HandEyeLearner& learner,
                  const std::vector<Eigen::Vector2d>& joint_targets) {
  int touched = 0;
  for (const auto& q : joint_targets) {
    learner.move_arm(Eigen::Vector2d(-1.3, 0.0));  // park the hand out of the way
    const auto before = vision.look();
    body.clear_objects();
    body.add_object(body.fingertip_at(q));
    if (learner.reach(before).touched) ++touched;
    body.clear_objects();
  }
  return static_cast<double>(touched) / static_cast<double>(joint_targets.size());
}

TEST(HandEyeLearner, ReachSuccessRisesWithLearning) {
  SaccadesLearned robot(21);
  auto& [body, vision, rng] = robot;
  HandEyeLearner learner(body, vision, arm_options());
  std::vector<Eigen::Vector2d> targets;
  std::uniform_real_distribution<double> u0(-1.0, 1.0), u1(0.3, 2.0);
  for (int i = 0; i < 10; ++i) targets.emplace_back(u0(rng), u1(rng));

  const double rate0 = reach_rate(body, vision, learner, targets);
  for (int m = 1; m <= 150; ++m) learner.learn_movement(rng, m);
  const double rate150 = reach_rate(body, vision, learner, targets);
  EXPECT_EQ(rate0, 0.0);  // no links yet: the eye fixates but the hand cannot reach
  EXPECT_GE(rate150, 0.6);
  EXPECT_GT(learner.links().new_count(), 10);
}

// Paper 001's two stages (Fig. 9-10): early movements are mostly repeated (the eye follows the
// hand and links are made), later ones mostly ignored (a link explains the hand).
struct DevelopmentalOrder {
  double early_repeated = 0;  // fraction of movements 1..kEarly that were repeated
  double late_ignored = 0;    // fraction of the last kLate of kMovements that were ignored
};
constexpr int kEarly = 40, kLate = 40, kMovements = 160;
// Bars a learner must clear. Measured at the defaults (seeds 21, 22): early repeated 0.85 and
// 0.93, late ignored 0.93 and 0.95; the two clearly worse learners below: 1.00 / 0.07 (never
// ignores) and 0.12 / 1.00 (ignores from the start).
constexpr double kEarlyRepeatedBar = 0.7, kLateIgnoredBar = 0.8;

DevelopmentalOrder develop(const HandEyeOptions& options, std::uint64_t seed) {
  SaccadesLearned robot(seed);
  auto& [body, vision, rng] = robot;
  HandEyeLearner learner(body, vision, options);
  int early_repeated = 0, late_ignored = 0;
  for (int m = 1; m <= kMovements; ++m) {
    const MovementKind kind = learner.learn_movement(rng, m).kind;
    if (m <= kEarly && kind == MovementKind::kRepeated) ++early_repeated;
    if (m > kMovements - kLate && kind == MovementKind::kIgnored) ++late_ignored;
  }
  const DevelopmentalOrder order{.early_repeated = static_cast<double>(early_repeated) / kEarly,
                                 .late_ignored = static_cast<double>(late_ignored) / kLate};
  std::printf("development: early repeated %.2f, late ignored %.2f\n", order.early_repeated,
              order.late_ignored);
  return order;
}

TEST(HandEyeLearner, EarlyMovementsAreRepeatedAndLateOnesIgnored) {
  for (const std::uint64_t seed : {21u, 22u}) {
    const DevelopmentalOrder order = develop(arm_options(), seed);
    EXPECT_GE(order.early_repeated, kEarlyRepeatedBar) << "seed " << seed;
    EXPECT_GE(order.late_ignored, kLateIgnoredBar) << "seed " << seed;
  }
}

TEST(HandEyeLearner, ClearlyWorseLearnersFailTheDevelopmentalOrder) {
  // One that never matures: HSM fields so fine that the hand hardly ever returns to a linked pair.
  HandEyeOptions never_ignores = arm_options();
  never_ignores.hsm_size = 40;
  EXPECT_LT(develop(never_ignores, 21).late_ignored, kLateIgnoredBar);
  // One that ignores from the start: fields so wide that the first links explain everything.
  HandEyeOptions ignores_early = arm_options();
  ignores_early.ignore_test = IgnoreTest::kRadii;
  ignores_early.vmm_radius_cells = 5.0;
  ignores_early.hsm_radius_cells = 5.0;
  EXPECT_LT(develop(ignores_early, 21).early_repeated, kEarlyRepeatedBar);
}

TEST(HandEyeLearner, HsmFieldMergeOfOneLinkIsThatFieldsCentre) {
  // Closed form of eq. 13 with a single link: the reach goes to the linked HSM field's centre,
  // whatever the confirmed joint reading was; the linked-readings merge returns the reading.
  SaccadesLearned robot(5);
  auto& [body, vision, rng] = robot;
  HandEyeOptions options = arm_options();
  options.link_second_position = false;
  options.reach_merge = ReachMerge::kHsmFields;
  HandEyeLearner learner(body, vision, options);
  for (int m = 1; learner.link_records().empty() && m < 10; ++m) learner.learn_movement(rng, m);
  ASSERT_EQ(learner.link_records().size(), 1u);
  const LinkRecord& link = learner.link_records()[0];
  const auto motor = learner.linked_motor(link.vmm_position);
  ASSERT_TRUE(motor.has_value());
  const core::FieldMap& hsm = learner.hsm();
  EXPECT_NEAR((*motor - hsm.to_raw_units(hsm.field(link.hsm_field).centre)).norm(), 0.0, 1e-12);
  EXPECT_GT((*motor - link.joints).norm(), 1e-6);
}

}  // namespace
}  // namespace ontogeny::learning::handeye
