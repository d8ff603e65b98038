// Instances, events and confidences (eq. 1-2 as increments) on hand-computed sequences. Every
// expected value is worked out in the comments from the weights 0.01 / 0.1 / 0.9 / 1 (instance)
// and 0.01 / 1 (pair), the 40 px saliency, the window of 10 distances and the E^D threshold
// max(0.5 d_mu, 4 px).
#include "learning/proto_objects/pair_tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/check.h"
#include "learning/proto_objects/graph.h"

namespace ontogeny::learning::proto_objects {
namespace {

constexpr double kTol = 1e-12;
const FeatureId kA{FeatureKind::kColour, 0};
const FeatureId kB{FeatureKind::kBrightness, 0};
const FeatureId kC{FeatureKind::kEdges, 0};

std::vector<DetectedFeature> frame(std::initializer_list<DetectedFeature> fs) { return fs; }
DetectedFeature at(const FeatureId& f, double x, double y) { return {f, Eigen::Vector2d(x, y)}; }

// A and B 20 px apart, both moving 3 px right per frame (t = 0, 1, ...).
std::vector<DetectedFeature> rigid(int t) {
  return frame({at(kA, 100 + 3 * t, 100), at(kB, 120 + 3 * t, 100)});
}

TEST(PairTracker, ARigidPairFollowsTheHandComputedStrengths) {
  PairTracker tracker;
  PairMemory memory;
  // t = 0: both instances are new, not salient: no pair.
  EXPECT_TRUE(tracker.step(rigid(0), memory, true).pairs.empty());
  // t = 1: salient; the pair is new (S^i = 0, S^p = 0 stored). Window [20]: too short for E^S.
  //   S^i = 0 + 0.01 E^A + 0.1 E^M = 0.11; S^p = 0.
  auto p = tracker.step(rigid(1), memory, true).pairs.at(0);
  EXPECT_TRUE(p.events.appearance && p.events.movement);
  EXPECT_FALSE(p.events.similarity || p.events.disconnection);
  EXPECT_NEAR(p.s_i, 0.11, kTol);
  EXPECT_EQ(p.s_p, 0.0);
  EXPECT_TRUE(memory.contains(pair_key(kA, kB)));
  // t = 2: window [20, 20]: S^i = 0.22.
  p = tracker.step(rigid(2), memory, true).pairs.at(0);
  EXPECT_NEAR(p.s_i, 0.22, kTol);
  // t = 3: window of 3, d = d_mu = 20: E^S. S^i = 0.22 + 1.01 -> clamped 1; S^p = 0.01.
  p = tracker.step(rigid(3), memory, true).pairs.at(0);
  EXPECT_TRUE(p.events.similarity);
  EXPECT_EQ(p.s_i, 1.0);
  EXPECT_NEAR(p.s_p, 0.01, kTol);
  EXPECT_NEAR(p.confidence(), 0.01, kTol);
  // From t = 3 on one E^S a frame: S^p = 0.01 (t - 2); the 49th E^S (t = 51) gives 0.49 and no
  // graph, the 50th (t = 52) gives confidence 0.5, and the 0.5 is inclusive.
  for (int t = 4; t <= 51; ++t) tracker.step(rigid(t), memory, true);
  EXPECT_NEAR(tracker.current().pairs.at(0).confidence(), 0.49, 1e-9);
  EXPECT_TRUE(observed_graphs(tracker.current()).empty());
  tracker.step(rigid(52), memory, true);
  EXPECT_NEAR(tracker.current().pairs.at(0).confidence(), 0.5, 1e-9);
  ASSERT_EQ(observed_graphs(tracker.current()).size(), 1u);
  EXPECT_EQ(observed_graphs(tracker.current())[0].features, (std::vector<FeatureId>{kB, kA}));
}

TEST(PairTracker, AMovingInstanceBesideAStillOneDisconnectsAtTheHandComputedFrame) {
  // A still at (100, 100); B from (110, 100) moving 3 px right a frame: d_t = 10 + 3t.
  PairTracker tracker;
  PairMemory memory;
  auto step = [&](int t) {
    return tracker.step(frame({at(kA, 100, 100), at(kB, 110 + 3 * t, 100)}), memory, true);
  };
  step(0);
  // t = 1..9: E^A only (A never moves: E^M = 0, so no E^S); S^i = 0.01 t. No E^D yet: with the
  // window d_1..d_t, d_mu = 10 + 1.5 (t + 1) and |d_t - d_mu| = 1.5 (t - 1), which stays within
  // max(0.5 d_mu, 4) = 5 + 0.75 (t + 1) while t < 9.67 (t = 9: 12 <= 12.5).
  for (int t = 1; t <= 9; ++t) {
    const auto& p = step(t).pairs.at(0);
    EXPECT_FALSE(p.events.movement) << t;
    EXPECT_FALSE(p.events.disconnection) << t;
    EXPECT_NEAR(p.s_i, 0.01 * t, kTol) << t;
  }
  // t = 10: the window d_1..d_10 has d_mu = 26.5, d = 40: 13.5 > 13.25: E^D.
  //   S^i = 0.09 + 0.01 - 1 -> clamped 0; S^p = 0 - 1 -> clamped 0.
  const auto& p = step(10).pairs.at(0);
  EXPECT_TRUE(p.events.disconnection);
  EXPECT_EQ(p.s_i, 0.0);
  EXPECT_EQ(memory.strength(pair_key(kA, kB)), 0.0);
  // t = 11: window d_2..d_11, d_mu = 29.5, d = 43: 13.5 <= 14.75: no E^D; S^i = 0.01.
  EXPECT_FALSE(step(11).pairs.at(0).events.disconnection);
  EXPECT_NEAR(tracker.current().pairs.at(0).s_i, 0.01, kTol);
}

TEST(PairTracker, OneDisconnectionEmptiesALearnedPair) {
  // S^p = 0.2 after 20 E^S; a jump of B by 30 px (d 20 -> 50, d_mu 23 over the window: 27 >
  // 11.5) is an E^D: S^p = 0.2 - 1 -> 0, S^i = 1 + 0.01 + 0.1 - 1 = 0.11 (E^M: both moved).
  PairTracker tracker;
  PairMemory memory;
  for (int t = 0; t <= 22; ++t) tracker.step(rigid(t), memory, true);
  EXPECT_NEAR(memory.strength(pair_key(kA, kB)), 0.2, 1e-9);
  const auto& p =
      tracker.step(frame({at(kA, 100 + 3 * 23, 100), at(kB, 150 + 3 * 23, 100)}), memory, true)
          .pairs.at(0);
  EXPECT_TRUE(p.events.disconnection);
  EXPECT_FALSE(p.events.similarity);
  EXPECT_EQ(memory.strength(pair_key(kA, kB)), 0.0);
  EXPECT_NEAR(p.s_i, 0.11, kTol);
}

TEST(PairTracker, SaliencyIsAJumpOfLessThanFortyPixels) {
  PairTracker tracker;
  PairMemory memory;
  const int id = tracker.step(frame({at(kA, 100, 100)}), memory, true).instances.at(0).id;
  // 39.5 px: continued (salient); exactly 40 px: d_min < 40 fails, a new instance.
  auto x = tracker.step(frame({at(kA, 139.5, 100)}), memory, true).instances.at(0);
  EXPECT_EQ(x.id, id);
  EXPECT_TRUE(x.salient());
  x = tracker.step(frame({at(kA, 179.5, 100)}), memory, true).instances.at(0);
  EXPECT_NE(x.id, id);
  EXPECT_FALSE(x.salient());
}

TEST(PairTracker, InstancesContinueByNearestFirstAndEachOnce) {
  // Two instances of A at x = 100 and 130; the next frame's detections at 125 and 104. Nearest
  // pairs first: (100, 104) at 4 px, then (130, 125) at 5 px -> both continue, no swap (the
  // crossings, 25 and 26 px, would also be under 40 px).
  PairTracker tracker;
  PairMemory memory;
  const auto first = tracker.step(frame({at(kA, 100, 0), at(kA, 130, 0)}), memory, true).instances;
  const auto next = tracker.step(frame({at(kA, 125, 0), at(kA, 104, 0)}), memory, true).instances;
  ASSERT_EQ(next.size(), 2u);
  for (const auto& n : next) {
    const auto& before = n.id == first[0].id ? first[0] : first[1];
    EXPECT_LT((n.retina_px - before.retina_px).norm(), 6.0);
  }
  // A third detection finds no instance left within 40 px: new.
  const auto third =
      tracker.step(frame({at(kA, 125, 0), at(kA, 104, 0), at(kA, 110, 0)}), memory, true);
  int fresh = 0;
  for (const auto& n : third.instances) fresh += !n.salient();
  EXPECT_EQ(fresh, 1);
  // Same-feature instances never pair.
  EXPECT_TRUE(third.pairs.empty());
}

TEST(PairTracker, SaliencyProperty_ContinuationsAreUnderFortyPixelsOnceEachAndMaximal) {
  // Random frames of a few features: every continued instance moved < 40 px from an instance of
  // its own feature, no instance is continued twice, and no new instance had a free instance of
  // its feature within 40 px (the greedy matching leaves no match undone).
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> px(0.0, 120.0);
  std::uniform_int_distribution<int> count(0, 4), kind(0, 2);
  const FeatureId features[] = {kA, kB, kC};
  PairTracker tracker;
  PairMemory memory;
  std::vector<Instance> before;
  for (int t = 0; t < 300; ++t) {
    std::vector<DetectedFeature> fr;
    const int n = count(rng);
    for (int i = 0; i < n; ++i) fr.push_back(at(features[kind(rng)], px(rng), px(rng)));
    const std::vector<Instance> now = tracker.step(fr, memory, true).instances;
    std::vector<bool> used(before.size(), false);
    for (const Instance& x : now) {
      if (!x.salient()) continue;
      const auto it = std::find_if(before.begin(), before.end(),
                                   [&](const Instance& b) { return b.id == x.id; });
      ASSERT_NE(it, before.end());
      EXPECT_EQ(it->feature, x.feature);
      EXPECT_LT((it->retina_px - x.retina_px).norm(), 40.0);
      EXPECT_FALSE(used[static_cast<std::size_t>(it - before.begin())]);
      used[static_cast<std::size_t>(it - before.begin())] = true;
    }
    for (const Instance& x : now) {
      if (x.salient()) continue;
      for (std::size_t i = 0; i < before.size(); ++i) {
        if (used[i] || before[i].feature != x.feature) continue;
        EXPECT_GE((before[i].retina_px - x.retina_px).norm(), 40.0);
      }
    }
    before = now;
  }
}

TEST(PairTracker, AnAbstractionLearnsOncePerFrameFromItsBestInstance) {
  // B at (110 + 3t, 100); A1 at (110 + 3t, 120) moves rigidly with it; A2, a second instance of
  // A, stands still at (100, 100), so pair (A2, B) is the disconnection test's: d = 10 + 3t, E^D
  // at t = 10. Pair {A, B} has two instances each frame, (B, A1) first (ids 0, 1), then (B, A2).
  //   kBestInstance: S^p += the larger delta once a frame: +0.01 for each t = 3..12 -> 0.10 (A2's
  //   -1 at t = 10 does not unlearn it).
  //   kEveryInstance: +0.01 for t = 3..9 (0.07); at t = 10, +0.01 then -1 -> 0; t = 11, 12 ->
  //   0.02.
  auto s_p = [](PairUpdate rule) {
    PairTrackerOptions o;
    o.pair_update = rule;
    PairTracker tracker(o);
    PairMemory memory;
    for (int t = 0; t <= 12; ++t) {
      tracker.step(frame({at(kB, 110 + 3 * t, 100), at(kA, 110 + 3 * t, 120), at(kA, 100, 100)}),
                   memory, true);
    }
    EXPECT_EQ(tracker.current().pairs.size(), 2u);
    return memory.strength(pair_key(kA, kB));
  };
  EXPECT_NEAR(s_p(PairUpdate::kBestInstance), 0.10, 1e-9);
  EXPECT_NEAR(s_p(PairUpdate::kEveryInstance), 0.02, 1e-9);
}

TEST(PairTracker, AnInvalidFrameRestartsInstancesButNotPairStrengths) {
  // 10 E^S (t = 3..12) give S^p = 0.10. After reset() the instances are new again: the first
  // pair frame (t = 14) has S^i = 0.11 and S^p still 0.10; its third (t = 16) adds one E^S: 0.11.
  PairTracker tracker;
  PairMemory memory;
  for (int t = 0; t <= 12; ++t) tracker.step(rigid(t), memory, true);
  EXPECT_NEAR(memory.strength(pair_key(kA, kB)), 0.10, 1e-9);
  tracker.reset();
  EXPECT_TRUE(tracker.current().instances.empty());
  tracker.step(rigid(13), memory, true);
  auto p = tracker.step(rigid(14), memory, true).pairs.at(0);
  EXPECT_NEAR(p.s_i, 0.11, kTol);
  EXPECT_NEAR(p.s_p, 0.10, 1e-9);
  tracker.step(rigid(15), memory, true);
  p = tracker.step(rigid(16), memory, true).pairs.at(0);
  EXPECT_NEAR(p.s_p, 0.11, 1e-9);
}

TEST(PairTracker, WithoutLearningStrengthsAreFrozenAndNewPairsUnstored) {
  PairTracker tracker;
  PairMemory memory;
  memory.set(pair_key(kA, kB), 0.3);
  for (int t = 0; t <= 20; ++t) tracker.step(rigid(t), memory, false);
  EXPECT_EQ(memory.strength(pair_key(kA, kB)), 0.3);
  EXPECT_EQ(tracker.current().pairs.at(0).s_p, 0.3);
  EXPECT_EQ(tracker.current().pairs.at(0).s_i, 1.0);
  EXPECT_NEAR(tracker.current().pairs.at(0).confidence(), 0.3, kTol);
  tracker.reset();
  for (int t = 0; t <= 5; ++t) {
    tracker.step(frame({at(kA, 3 * t, 0), at(kC, 3 * t + 20, 0)}), memory, false);
  }
  EXPECT_FALSE(memory.contains(pair_key(kA, kC)));
  EXPECT_EQ(memory.size(), 1);
}

TEST(PairTracker, TheLiteralStrengthsNeverReachTheGraphThreshold) {
  // Eq. 2 read as instantaneous values: S^p <= w_p^S = 0.01 and S^i <= 1.01, so the confidence
  // is at most 0.0101 (here exactly 0.01 x 1 = 0.01 with the clamp).
  PairTrackerOptions o;
  o.strength_rule = StrengthRule::kInstantaneous;
  PairTracker tracker(o);
  PairMemory memory;
  double best = 0.0;
  for (int t = 0; t <= 200; ++t) {
    for (const auto& p : tracker.step(rigid(t), memory, true).pairs) {
      best = std::max(best, p.confidence());
    }
  }
  EXPECT_NEAR(best, 0.01, kTol);
  EXPECT_TRUE(observed_graphs(tracker.current()).empty());
}

TEST(PairTracker, TheLiteralSimilarityTestCannotTellARigidPair) {
  // |d - d_mu| < 0.2 d_sigma: with no floor a noise-free rigid pair (d_sigma = 0) never passes;
  // under Gaussian noise on d it passes in a small share of frames (about P(|Z| < 0.2) ~ 0.16),
  // while the relative rule (0.2 d_mu) passes nearly always.
  auto share = [](PairTrackerOptions o, double noise_px) {
    PairTracker tracker(o);
    PairMemory memory;
    std::mt19937_64 rng(7);
    std::normal_distribution<double> noise(0.0, noise_px);
    int frames = 0, similar = 0;
    for (int t = 0; t <= 400; ++t) {
      const auto& f = tracker.step(
          frame({at(kA, 100 + 3 * t, 100), at(kB, 140 + 3 * t + noise(rng), 100)}), memory, true);
      if (t >= 3) {
        ++frames;
        similar += f.pairs.at(0).events.similarity;
      }
    }
    return static_cast<double>(similar) / frames;
  };
  PairTrackerOptions literal;
  literal.similarity_rule = SimilarityRule::kLiteral;
  literal.literal_floor_px = 0.0;
  EXPECT_EQ(share(literal, 0.0), 0.0);
  const double literal_noisy = share(literal, 0.5);
  EXPECT_GT(literal_noisy, 0.05);
  EXPECT_LT(literal_noisy, 0.35);
  EXPECT_GT(share(PairTrackerOptions{}, 0.5), 0.95);
  EXPECT_EQ(share(PairTrackerOptions{}, 0.0), 1.0);
}

TEST(PairTracker, TheFieldMoveRuleCountsACellChange) {
  // Cells of 8 px: x 100 -> 103 stays in cell 12 (96..104): no move; 103 -> 106 enters cell 13.
  PairTrackerOptions o;
  o.move_rule = MoveRule::kField;
  PairTracker tracker(o);
  PairMemory memory;
  tracker.step(frame({at(kA, 100, 100)}), memory, true);
  EXPECT_FALSE(tracker.step(frame({at(kA, 103, 100)}), memory, true).instances[0].moved);
  EXPECT_TRUE(tracker.step(frame({at(kA, 106, 100)}), memory, true).instances[0].moved);
}

TEST(PairTracker, PairMemoryRoundTripsThroughJson) {
  PairMemory m;
  m.set(pair_key(kA, kB), 0.37);
  m.set(pair_key(kC, kA), 0.0);
  const PairMemory back = PairMemory::from_json(m.to_json());
  EXPECT_EQ(back.pairs(), m.pairs());
  EXPECT_THROW(PairMemory::from_json(nlohmann::json::object()), core::InternalError);
}

TEST(PairTracker, BadOptionsAreAFailedCheck) {
  PairTrackerOptions o;
  o.min_window = 11;
  EXPECT_NE(o.validate(), "");
  EXPECT_THROW(PairTracker{o}, core::InternalError);
}

}  // namespace
}  // namespace ontogeny::learning::proto_objects
