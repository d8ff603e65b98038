#include "core/stage_controller.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "core/check.h"

namespace ontogeny::core {
namespace {

using ::testing::HasSubstr;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InternalError& e) {
    return e.what();
  }
  return "";
}

TEST(ArmTimeline, IsTableTwoOfPaper000) {
  const auto& t = paper000_arm_timeline();
  ASSERT_EQ(t.size(), 7u);
  EXPECT_EQ(t[1].reflex, 60);  // stage 2: R 60, E 30, V 10
  EXPECT_EQ(t[1].elbow_locked, 30);
  EXPECT_EQ(t[1].visual, 10);
  EXPECT_EQ(t[4].visual, 60);
  for (const ArmMovementMix& row : t) EXPECT_EQ(row.reflex + row.elbow_locked + row.visual, 100);
  const auto stages = paper000_stages();
  ASSERT_EQ(stages.size(), 10u);
  EXPECT_EQ(stages[9].vision_stage, 10);
  EXPECT_EQ(stages[9].arm_stage, 7);  // "7+ (18+ weeks)"
}

TEST(StageController, MisuseIsAFailedCheckThatSaysWhat) {
  EXPECT_THAT(error_of([] { StageController c({}); }), HasSubstr("no stages"));
  EXPECT_THAT(error_of([] {
                StageController c({{0, {}, 1}});
              }),
              HasSubstr("stage 1 has vision stage 0, expected 1..10"));
  EXPECT_THAT(error_of([] {
                StageController c({{1, {}, 1}, {11, {}, 1}});
              }),
              HasSubstr("stage 2 has vision stage 11, expected 1..10"));
  EXPECT_THAT(error_of([] {
                StageController c({{1, {}, 8}});
              }),
              HasSubstr("stage 1 has arm row 8, expected 1..7"));
  EXPECT_THAT(error_of([] {
                StageController c({{3, {}, 1}, {2, {}, 1}});
              }),
              HasSubstr("stage 2 lowers the vision stage from 3 to 2"));
  EXPECT_THAT(error_of([] {
                StageController c({{1, {}, 1}, {2, {"neck_yaw"}, 1}});
              }),
              HasSubstr("stage 2 locks joint 'neck_yaw', which stage 1 left free"));
  StageController c(paper000_stages());
  EXPECT_THAT(error_of([&] {
                c.watch("eyes", {0, 0.1});
              }),
              HasSubstr("window must be > 0 reports, got 0"));
  EXPECT_THAT(error_of([&] { c.watch("eyes", {-3, 0.1}); }), HasSubstr("got -3"));
  EXPECT_THAT(error_of([&] { c.watch("eyes", {5, -1.0}); }), HasSubstr("threshold"));
  EXPECT_THAT(error_of([&] { c.watch("eyes", {5, NAN}); }), HasSubstr("threshold"));
  c.watch("eyes", {5, 0.1});
  EXPECT_THAT(error_of([&] { c.watch("eyes", {5, 0.1}); }), HasSubstr("already watched"));
  EXPECT_THAT(error_of([&] { c.report("neck", 1.0, 0.0, 0); }),
              HasSubstr("unknown learner 'neck' (watched: eyes)"));
  EXPECT_THAT(error_of([&] { c.report("eyes", NAN, 0.0, 0); }), HasSubstr("must be finite"));
  auto stages = paper000_stages();
  EXPECT_THAT(error_of([&] { lock_until(stages, {"neck_yaw"}, 12); }),
              HasSubstr("first free stage must be in 1..11, got 12"));
}

TEST(StageController, KeepsImprovingNeverSaturates) {
  // Property: a learner whose measure improves by more than threshold / window per report never
  // triggers a transition, whatever the window, threshold and direction.
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> windows(1, 40);
  std::uniform_real_distribution<double> thresholds(0.0, 2.0), margin(1.05, 3.0);
  for (int trial = 0; trial < 50; ++trial) {
    const SaturationOptions o{windows(rng), thresholds(rng), trial % 2 == 0};
    StageController c(paper000_stages());
    c.watch("learner", o);
    const double rate = margin(rng) * std::max(o.threshold, 1e-3) / o.window;
    double value = 1000.0;
    for (int n = 0; n < 500; ++n) {
      value += o.higher_is_better ? rate : -rate;
      ASSERT_FALSE(c.report("learner", value, n * 0.1, n)) << "trial " << trial << " report " << n;
    }
    EXPECT_EQ(c.stage(), 1);
    EXPECT_TRUE(c.transitions().empty());
  }
}

TEST(StageController, FlatLearnerSaturatesAfterExactlyTheWindow) {
  for (int window : {1, 2, 7, 30}) {
    StageController c(paper000_stages());
    c.watch("saccades", {window, 0.5});
    // The first report is the baseline; `window` more without progress saturate it.
    for (int n = 1; n <= window; ++n) {
      ASSERT_FALSE(c.report("saccades", 12.0, n, n)) << "window " << window << " report " << n;
    }
    EXPECT_FALSE(c.learner("saccades").saturated);
    EXPECT_TRUE(c.report("saccades", 12.0, window + 1, window + 1));
    EXPECT_EQ(c.stage(), 2);
    ASSERT_EQ(c.transitions().size(), 1u);
    EXPECT_EQ(c.transitions()[0].step, window + 1);
  }
}

TEST(StageController, ProgressBelowThresholdIsNoProgress) {
  StageController c(paper000_stages());
  c.watch("saccades", {4, 1.0});
  // Improves by 0.2 per report: 0.8 over the window, under the 1.0 threshold.
  double v = 10.0;
  int n = 0;
  while (!c.report("saccades", v, n, n)) {
    v -= 0.2;
    ++n;
    ASSERT_LT(n, 100);
  }
  EXPECT_EQ(n, 4);  // report 5 (0-based 4): the first with a full window behind it
}

TEST(StageController, TransitionsAreLoggedInOrderWithReasonsAndLiftConstraintsInOrder) {
  auto stages = paper000_stages();
  lock_until(stages, {"neck_pitch", "neck_yaw"}, 3);
  StageController c(stages);
  EXPECT_TRUE(c.locked("neck_yaw"));
  c.watch("eyes", {3, 0.1});
  c.watch("neck", {5, 0.1, true});
  std::vector<int> seen_vision;
  std::vector<bool> seen_neck_locked;
  c.on_transition([&](const StageTransition& t, const Constraints& now) {
    EXPECT_EQ(t.to, t.from + 1);
    seen_vision.push_back(now.vision_stage);
    seen_neck_locked.push_back(now.locked("neck_yaw"));
  });
  std::int64_t step = 0;
  auto send = [&](const char* who, double measure) {
    ++step;
    return c.report(who, measure, 0.5 * static_cast<double>(step), step);
  };
  for (int stage = 1; stage < 10; ++stage) {
    // The eyes saturate first; the stage waits for the neck learner.
    bool lifted = false;
    for (int k = 0; k < 4; ++k) lifted |= send("eyes", 5.0);
    EXPECT_FALSE(lifted);
    EXPECT_TRUE(c.learner("eyes").saturated);
    for (int k = 0; k < 5; ++k) EXPECT_FALSE(send("neck", 40.0));
    EXPECT_TRUE(send("neck", 40.0));
    EXPECT_EQ(c.stage(), stage + 1);
    EXPECT_FALSE(c.learner("eyes").saturated);  // a new stage: a new baseline
  }
  // Last stage: saturation finishes the run instead of lifting anything.
  for (int k = 0; k < 4; ++k) EXPECT_FALSE(send("eyes", 5.0));
  for (int k = 0; k < 6; ++k) EXPECT_FALSE(send("neck", 40.0));
  EXPECT_TRUE(c.finished());
  EXPECT_EQ(c.stage(), 10);

  const auto& log = c.transitions();
  ASSERT_EQ(log.size(), 9u);
  for (std::size_t i = 0; i < log.size(); ++i) {
    EXPECT_EQ(log[i].from, static_cast<int>(i) + 1);
    EXPECT_EQ(log[i].learner, "neck");
    EXPECT_EQ(log[i].measure, 40.0);
    EXPECT_THAT(log[i].reason, HasSubstr("eyes saturated at 5"));
    EXPECT_THAT(log[i].reason, HasSubstr("neck saturated at 40"));
    if (i > 0) {
      EXPECT_GT(log[i].step, log[i - 1].step);
    }
  }
  EXPECT_THAT(log[0].lifted, HasSubstr("vision stage 1 -> 2"));
  EXPECT_THAT(log[0].lifted, HasSubstr("arm row 1 -> 2"));
  EXPECT_THAT(log[1].lifted, HasSubstr("unlocked neck_pitch; unlocked neck_yaw"));
  EXPECT_THAT(log[8].lifted, "vision stage 9 -> 10");  // the arm timeline ended at stage 7
  EXPECT_EQ(seen_vision, (std::vector<int>{2, 3, 4, 5, 6, 7, 8, 9, 10}));
  EXPECT_EQ(seen_neck_locked,
            (std::vector<bool>{true, false, false, false, false, false, false, false, false}));
  EXPECT_EQ(c.arm_movement().visual, 100);
}

TEST(StageController, ForcedAdvanceIsLoggedAndStopsAtTheLastStage) {
  StageController c({{1, {}, 1}, {2, {}, 1}});
  c.watch("eyes", {10, 0.1});
  EXPECT_TRUE(c.force_advance("stage time limit of 60 s reached", 60.0, 1800));
  EXPECT_FALSE(c.force_advance("again", 120.0, 3600));
  ASSERT_EQ(c.transitions().size(), 1u);
  EXPECT_EQ(c.transitions()[0].reason, "forced: stage time limit of 60 s reached");
  EXPECT_TRUE(c.transitions()[0].learner.empty());
  EXPECT_EQ(c.transitions()[0].lifted, "vision stage 1 -> 2");
}

TEST(StageController, NoisyButStationaryLearnerSaturates) {
  // A measure that fluctuates around a constant: the best-so-far stops improving, so it saturates
  // within a few windows even though single reports keep beating their predecessors.
  StageController c(paper000_stages());
  c.watch("saccades", {50, 0.2});
  std::mt19937_64 rng(9);
  std::normal_distribution<double> noise(6.0, 1.0);
  int n = 0;
  while (!c.report("saccades", noise(rng), n, n) && n < 2000) ++n;
  EXPECT_LT(n, 1000);
  EXPECT_EQ(c.stage(), 2);
}

}  // namespace
}  // namespace ontogeny::core
