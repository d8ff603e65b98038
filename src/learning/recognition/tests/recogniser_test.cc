// Eq. 5 (the 0.8 inclusive), the visual guess, and Alg. 3: a posture nearer one candidate picks
// it, a candidate with no grasp data (or the hand's alone) never wins, ties follow the tie rule;
// the repaired Alg. 3 agrees with a literal transcription of the paper's loop wherever the
// latter is defined.
#include "learning/recognition/recogniser.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "core/check.h"

namespace ontogeny::learning::recognition {
namespace {

using proto_objects::FeatureId;
using proto_objects::FeatureKind;
using proto_objects::LearnContext;
using proto_objects::ObservedGraph;
using proto_objects::ProtoObjectMemory;
using proto_objects::ProtoObjectOptions;
using proto_objects::Session;

FeatureId f(int i) { return {FeatureKind::kColour, i}; }

// A memory whose PO i is made of `sets[i]`, each made in `sessions[i]`.
ProtoObjectMemory memory_of(const std::vector<std::vector<FeatureId>>& sets,
                            const std::vector<Session>& sessions = {}) {
  ProtoObjectOptions o;
  o.stable_frames = 1;
  o.trigger_threshold = 1.0;
  ProtoObjectMemory m(o);
  for (std::size_t i = 0; i < sets.size(); ++i) {
    ObservedGraph g;
    g.features = sets[i];
    LearnContext ctx;
    ctx.session = i < sessions.size() ? sessions[i] : Session::kObject;
    EXPECT_TRUE(m.learn_frame({g}, ctx).at(0).created);
  }
  return m;
}

TEST(Ambiguity, TheRatioThresholdIsInclusiveAtExactlyPointEight) {
  EXPECT_TRUE(ambiguity(1.0, 0.8));
  EXPECT_TRUE(ambiguity(0.5, 0.4));   // 0.4 / 0.5 rounds to 0.8
  EXPECT_TRUE(ambiguity(0.9, 0.72));  // 0.72 / 0.9 likewise
  EXPECT_TRUE(ambiguity(0.7, 0.56));
  EXPECT_TRUE(ambiguity(1.0, 1.0));
  EXPECT_FALSE(ambiguity(1.0, 0.7999));
  EXPECT_FALSE(ambiguity(0.5, 0.3999));
  EXPECT_TRUE(ambiguity(1.0, 0.5, 0.5));
  EXPECT_THROW(ambiguity(0.0, 0.0), core::InternalError);
  EXPECT_THROW(ambiguity(0.5, 0.6), core::InternalError);  // not sorted
}

TEST(VisualGuess, OneCandidateIsSuggestedAndTwoCloseOnesAreAmbiguous) {
  // One PO {a, b}, seen {a, b}: one candidate, no ambiguity, certainty 1.
  const auto one = memory_of({{f(0), f(1)}});
  auto g = visual_guess(recognition_candidates(one, {f(0), f(1)}, false));
  ASSERT_TRUE(g.has_value());
  EXPECT_EQ(g->po, 0);
  EXPECT_FALSE(g->ambiguous);
  EXPECT_EQ(g->certainty, 1.0);
  // POs {a, b, c} and {a, b, d}, seen {a, b}: both M = 0.9 + 0.1 * 2/3: ratio 1, ambiguous.
  const auto two = memory_of({{f(0), f(1), f(2)}, {f(0), f(1), f(3)}});
  g = visual_guess(recognition_candidates(two, {f(0), f(1)}, false));
  EXPECT_TRUE(g->ambiguous);
  EXPECT_EQ(g->po, 0);  // ties: the lower id
  EXPECT_EQ(g->runner_up, 1);
  EXPECT_NEAR(g->certainty, 0.0, 1e-12);
  // POs {a, b} and {a, c}, seen {a, b}: M = 1 and 0.45 + 0.05 = 0.5: ratio 0.5, not ambiguous.
  const auto apart = memory_of({{f(0), f(1)}, {f(0), f(2)}});
  g = visual_guess(recognition_candidates(apart, {f(0), f(1)}, false));
  EXPECT_FALSE(g->ambiguous);
  EXPECT_NEAR(g->ratio, 0.5, 1e-12);
  EXPECT_NEAR(g->certainty, 0.5, 1e-12);
  // Nothing shared: nothing recognised.
  EXPECT_FALSE(visual_guess(recognition_candidates(apart, {f(7), f(8)}, false)).has_value());
}

TEST(VisualGuess, HandPosAnswerOnlyWhereTheHandIs) {
  const auto m = memory_of({{f(0), f(1)}, {f(0), f(1), f(2)}}, {Session::kHandRegard});
  EXPECT_EQ(recognition_candidates(m, {f(0), f(1)}, false).size(), 1u);
  EXPECT_EQ(recognition_candidates(m, {f(0), f(1)}, false)[0].po, 1);
  EXPECT_EQ(recognition_candidates(m, {f(0), f(1)}, true).size(), 2u);
}

// Two object POs: 0 (the cube: grasps closing 50 and 60 %, mean 55) and 1 (the hammer: 96 and 98,
// mean 97), and a hand PO 2 with a grasp of 75.
struct Fixture {
  ProtoObjectMemory memory = memory_of({{f(0), f(1)}, {f(0), f(2)}, {f(0), f(3)}},
                                       {Session::kObject, Session::kObject, Session::kHandRegard});
  PostureMemory postures{8};
  Fixture() {
    const Eigen::VectorXd q = Eigen::VectorXd::Constant(8, 30.0);
    postures.add(0, q, 50.0);
    postures.add(0, q, 60.0);
    postures.add(1, q, 96.0);
    postures.add(1, q, 98.0);
    postures.add(2, q, 75.0);
  }
};

TEST(PostureMatching, APostureNearerOneCandidatePicksIt) {
  Fixture x;
  // g = 90: diff1 = |90 - 55| = 35, diff2 = |90 - 97| = 7: the hammer.
  auto m = match_posture(90.0, 0, 1, x.postures, x.memory);
  EXPECT_EQ(m.po, 1);
  EXPECT_DOUBLE_EQ(m.diff1, 35.0);
  EXPECT_DOUBLE_EQ(m.diff2, 7.0);
  EXPECT_TRUE(m.informative);
  // g = 60: 5 against 37: the cube, whichever order the candidates come in.
  EXPECT_EQ(match_posture(60.0, 0, 1, x.postures, x.memory).po, 0);
  EXPECT_EQ(match_posture(60.0, 1, 0, x.postures, x.memory).po, 0);
  // g = 76 exactly halfway (21 and 21): a tie; p1 by default, p2 by the literal rule.
  m = match_posture(76.0, 0, 1, x.postures, x.memory);
  EXPECT_FALSE(m.informative);
  EXPECT_EQ(m.po, 0);
  EXPECT_EQ(match_posture(76.0, 0, 1, x.postures, x.memory, TieRule::kLiteral).po, 1);
}

TEST(PostureMatching, ACandidateWithNoGraspDataNeverWins) {
  Fixture x;
  const auto empty = memory_of({{f(0), f(1)}, {f(0), f(2)}, {f(0), f(3)}, {f(0), f(4)}});
  // PO 3 has no grasps: whatever g, the other candidate wins, in either order.
  for (double g : {0.0, 55.0, 97.0, 100.0}) {
    EXPECT_EQ(match_posture(g, 3, 0, x.postures, empty).po, 0) << g;
    EXPECT_EQ(match_posture(g, 1, 3, x.postures, empty).po, 1) << g;
    EXPECT_TRUE(std::isinf(match_posture(g, 3, 0, x.postures, empty).diff1));
  }
  // The hand's PO 2 has a grasp at 75 but is the hand's alone ("if p not hand"): g = 75 still
  // picks the cube (diff 20) over it.
  EXPECT_EQ(match_posture(75.0, 2, 0, x.postures, x.memory).po, 0);
  // Neither has data: uninformative, p1 (or p2 literally).
  const auto none = match_posture(50.0, 2, 3, PostureMemory{8}, empty);
  EXPECT_FALSE(none.informative);
  EXPECT_EQ(none.po, 2);
  EXPECT_EQ(match_posture(50.0, 2, 3, PostureMemory{8}, empty, TieRule::kLiteral).po, 3);
}

// The paper's Alg. 3 line by line (defined only where both candidates have postures).
int literal_algorithm_3(double g, int p1, int p2, const PostureMemory& postures,
                        const ProtoObjectMemory& memory) {
  double diff1 = std::numeric_limits<double>::infinity(), diff2 = diff1;
  int cp1 = -1, cp2 = -1;
  for (const auto& p : memory.all()) {
    if (p.hand_only()) continue;
    if (p.id == p1) {
      const double diff = std::abs(g - *postures.mean_closure(p1));
      if (diff < diff1) {
        diff1 = diff;
        cp1 = p1;
      }
    }
    if (p.id == p2) {
      const double diff = std::abs(g - *postures.mean_closure(p2));
      if (diff < diff2) {
        diff2 = diff;
        cp2 = p2;
      }
    }
  }
  return diff1 < diff2 ? cp1 : cp2;
}

TEST(PostureMatching, AgreesWithTheLiteralLoopWhereItIsDefined) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> closure(0.0, 100.0);
  const auto memory = memory_of({{f(0), f(1)}, {f(0), f(2)}, {f(0), f(3)}});
  for (int trial = 0; trial < 300; ++trial) {
    PostureMemory postures(8);
    for (int po = 0; po < 3; ++po) {
      const int n = 1 + trial % 5;
      for (int k = 0; k < n; ++k) postures.add(po, Eigen::VectorXd::Zero(8), closure(rng));
    }
    const double g = closure(rng);
    const int p1 = trial % 3, p2 = (trial + 1) % 3;
    EXPECT_EQ(match_posture(g, p1, p2, postures, memory, TieRule::kLiteral).po,
              literal_algorithm_3(g, p1, p2, postures, memory));
  }
}

TEST(Recognition, ByResolution) {
  Fixture x;
  VisualGuess ambiguous;
  ambiguous.po = 0;
  ambiguous.runner_up = 1;
  ambiguous.ambiguous = true;
  EXPECT_EQ(recognise_by_sight(ambiguous).how, Resolution::kGuess);
  auto r = recognise_with_grasp(ambiguous, 95.0, x.postures, x.memory);
  EXPECT_EQ(r.how, Resolution::kGrasp);
  EXPECT_EQ(r.po, 1);
  ASSERT_TRUE(r.posture.has_value());
  r = recognise_with_grasp(ambiguous, 76.0, x.postures, x.memory);  // a tie: a guess, p1
  EXPECT_EQ(r.how, Resolution::kGuess);
  EXPECT_EQ(r.po, 0);
  VisualGuess clear;
  clear.po = 1;
  r = recognise_with_grasp(clear, 10.0, x.postures, x.memory);
  EXPECT_EQ(r.how, Resolution::kVisual);
  EXPECT_EQ(r.po, 1);
  EXPECT_STREQ(resolution_name(Resolution::kGrasp), "grasp");
}

}  // namespace
}  // namespace ontogeny::learning::recognition
