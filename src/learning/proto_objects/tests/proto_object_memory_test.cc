// Eq. 3-4 in closed form and against a second, brute-force implementation; the generate-or-
// trigger rule on hand-made graph streams; hand and object associations.
#include "learning/proto_objects/proto_object_memory.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

#include "core/check.h"

namespace ontogeny::learning::proto_objects {
namespace {

constexpr double kTol = 1e-12;
FeatureId f(int i) { return {FeatureKind::kColour, i}; }

ObservedGraph graph(std::vector<FeatureId> features, Eigen::Vector2d centroid = {160, 120}) {
  ObservedGraph g;
  g.features = std::move(features);
  g.centroid_px = centroid;
  return g;
}

TEST(GraphMatch, ClosedForms) {
  // F_o = {a, b}, F_m = {a, b, c}: M^o = 1, M^m = 2/3, M = 0.9 + 0.1 * 2/3 = 0.96667.
  auto m = match_graphs({f(0), f(1)}, {f(0), f(1), f(2)});
  EXPECT_EQ(m.common, 2);
  EXPECT_EQ(m.observed, 2);
  EXPECT_EQ(m.memory, 3);
  EXPECT_NEAR(m.m, 0.9 + 0.2 / 3.0, kTol);
  // F_o = {a, b, c}, F_m = {a, b}: M^o = 2/3, M^m = 1, M = 0.6 + 0.1 = 0.7.
  EXPECT_NEAR(match_graphs({f(0), f(1), f(2)}, {f(0), f(1)}).m, 0.7, kTol);
  // Disjoint: 0; identical: 1; partial {a, b} vs {b, c}: 0.9 / 2 + 0.1 / 2 = 0.5.
  EXPECT_EQ(match_graphs({f(0), f(1)}, {f(2), f(3)}).m, 0.0);
  EXPECT_NEAR(match_graphs({f(0), f(1)}, {f(0), f(1)}).m, 1.0, kTol);
  EXPECT_NEAR(match_graphs({f(0), f(1)}, {f(1), f(2)}).m, 0.5, kTol);
  // Unsorted sets are a programmer error.
  EXPECT_THROW(match_graphs({f(1), f(0)}, {f(0)}), core::InternalError);
}

TEST(GraphMatch, AgreesWithABruteForceCount) {
  std::mt19937_64 rng(3);
  std::bernoulli_distribution in(0.4);
  for (int trial = 0; trial < 200; ++trial) {
    std::set<FeatureId> o, mem;
    for (int i = 0; i < 12; ++i) {
      if (in(rng)) o.insert(f(i));
      if (in(rng)) mem.insert({FeatureKind::kColour, i});
    }
    if (o.empty() || mem.empty()) continue;
    int common = 0;
    for (const auto& x : o) common += static_cast<int>(mem.count(x));
    const double expected = 0.9 * common / static_cast<double>(o.size()) +
                            0.1 * common / static_cast<double>(mem.size());
    const auto m = match_graphs({o.begin(), o.end()}, {mem.begin(), mem.end()});
    EXPECT_NEAR(m.m, expected, kTol);
  }
}

TEST(ProtoObjectMemory, AStableGraphBecomesAProtoObjectThenTriggersIt) {
  ProtoObjectMemory memory;  // stable_frames 3, trigger 0.9
  const LearnContext ctx{2, Session::kObject, 0.0, {}};
  // Frames 1-2: {a, b} not yet stable, memory empty: nothing.
  for (int i = 0; i < 2; ++i) EXPECT_EQ(memory.learn_frame({graph({f(0), f(1)})}, ctx)[0].po, -1);
  // Frame 3: stable: PO 0 created of it.
  auto o = memory.learn_frame({graph({f(0), f(1)})}, ctx)[0];
  EXPECT_TRUE(o.created);
  EXPECT_EQ(o.po, 0);
  // Frame 4: M = 1 >= 0.9: triggered.
  o = memory.learn_frame({graph({f(0), f(1)})}, ctx)[0];
  EXPECT_TRUE(o.triggered);
  EXPECT_EQ(o.po, 0);
  EXPECT_EQ(memory.at(0).triggers_per_stage.at(2), 2);
  // A supergraph {a, b, c}: M = 0.7 < 0.9, so after 3 frames a new PO 1.
  for (int i = 0; i < 2; ++i) {
    o = memory.learn_frame({graph({f(0), f(1), f(2)})}, ctx)[0];
    EXPECT_EQ(o.po, -1);
    EXPECT_NEAR(o.best.m, 0.7, kTol);
  }
  EXPECT_TRUE(memory.learn_frame({graph({f(0), f(1), f(2)})}, ctx)[0].created);
  EXPECT_EQ(memory.size(), 2);
  // {a, b} now matches PO 0 (M = 1) better than PO 1 (0.9667): PO 0.
  EXPECT_EQ(memory.learn_frame({graph({f(0), f(1)})}, ctx)[0].po, 0);
  // A subgraph of PO 1, {b, c}: M^o = 1 against PO 1 (M = 0.9667): triggers PO 1 at once.
  o = memory.learn_frame({graph({f(1), f(2)})}, ctx)[0];
  EXPECT_TRUE(o.triggered);
  EXPECT_EQ(o.po, 1);
}

TEST(ProtoObjectMemory, AnInvalidFrameOrAGapBreaksStability) {
  ProtoObjectMemory memory;
  const LearnContext ctx;
  memory.learn_frame({graph({f(0), f(1)})}, ctx);
  memory.learn_frame({graph({f(0), f(1)})}, ctx);
  memory.forget_stability();
  EXPECT_EQ(memory.learn_frame({graph({f(0), f(1)})}, ctx)[0].po, -1);
  memory.learn_frame({}, ctx);  // a frame without it
  memory.learn_frame({graph({f(0), f(1)})}, ctx);
  EXPECT_EQ(memory.learn_frame({graph({f(0), f(1)})}, ctx)[0].po, -1);
  EXPECT_TRUE(memory.learn_frame({graph({f(0), f(1)})}, ctx)[0].created);
}

TEST(ProtoObjectMemory, GrowingOnASupergraphExtendsInsteadOfCreating) {
  ProtoObjectOptions o;
  o.stable_frames = 1;
  o.grow_on_supergraph = true;
  ProtoObjectMemory memory(o);
  memory.learn_frame({graph({f(0), f(1)})}, {});
  const auto out = memory.learn_frame({graph({f(0), f(1), f(2)})}, {});
  EXPECT_TRUE(out[0].grown);
  EXPECT_EQ(memory.size(), 1);
  EXPECT_EQ(memory.at(0).features, (std::vector<FeatureId>{f(0), f(1), f(2)}));
}

TEST(ProtoObjectMemory, HandAndObjectAssociations) {
  ProtoObjectOptions o;
  o.stable_frames = 1;
  ProtoObjectMemory memory(o);
  // Hand regard: a hand association.
  memory.learn_frame({graph({f(0), f(1)})}, {1, Session::kHandRegard, 0.0, {}});
  EXPECT_TRUE(memory.at(0).hand_only());
  // An object session, the hand predicted where the graph is (x < 100): still the hand.
  const auto hand_left = [](const Eigen::Vector2d& c) { return c.x() < 100; };
  const auto out =
      memory.learn_frame({graph({f(0), f(1)}, {50, 50})}, {1, Session::kObject, 1.0, hand_left});
  EXPECT_TRUE(out[0].at_hand);
  EXPECT_TRUE(memory.at(0).hand_only());
  // Elsewhere in an object session: an object association; no longer the hand's alone.
  memory.learn_frame({graph({f(0), f(1)}, {200, 50})}, {1, Session::kObject, 2.0, hand_left});
  EXPECT_EQ(memory.at(0).hand_associations, 2);
  EXPECT_EQ(memory.at(0).object_associations, 1);
  EXPECT_TRUE(memory.at(0).hand_associated());
  EXPECT_FALSE(memory.at(0).hand_only());
}

TEST(ProtoObjectMemory, CandidatesShareAFeatureAndSortByMThenId) {
  ProtoObjectOptions o;
  o.stable_frames = 1;
  o.trigger_threshold = 1.0;
  ProtoObjectMemory memory(o);
  memory.learn_frame({graph({f(0), f(1)})}, {});        // PO 0
  memory.learn_frame({graph({f(0), f(1), f(2)})}, {});  // PO 1 (M 0.7 vs PO 0)
  memory.learn_frame({graph({f(3), f(4)})}, {});        // PO 2
  memory.learn_frame({graph({f(0), f(2)})}, {});        // PO 3 (M 0.9667 vs PO 1, < 1)
  ASSERT_EQ(memory.size(), 4);
  // Against {a, b}: PO 0 M = 1, PO 1 M = 0.9667, PO 3 M = 0.45 + 0.05 = 0.5; PO 2 shares nothing.
  const auto c = memory.candidates({f(0), f(1)});
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].po, 0);
  EXPECT_EQ(c[1].po, 1);
  EXPECT_EQ(c[2].po, 3);
  EXPECT_NEAR(c[1].confidence(), 0.9 + 0.2 / 3.0, kTol);
  EXPECT_NEAR(c[2].confidence(), 0.5, kTol);
  // Against {a}: PO 0 and PO 3 tie at 0.9 + 0.05 = 0.95, the lower id first; PO 1 0.9333.
  const auto tie = memory.candidates({f(0)});
  ASSERT_EQ(tie.size(), 3u);
  EXPECT_EQ(tie[0].po, 0);
  EXPECT_EQ(tie[1].po, 3);
  EXPECT_EQ(tie[2].po, 1);
  EXPECT_EQ(memory.best_match({f(0)})->po, 0);
  const auto json = memory.to_json();
  EXPECT_EQ(json["proto_objects"].size(), 4u);
}

TEST(ProtoObjectMemory, RoundTripsThroughJson) {
  ProtoObjectOptions o;
  o.stable_frames = 1;
  ProtoObjectMemory memory(o);
  ObservedGraph g = graph({f(0), f(1), {FeatureKind::kEdges, 3}});
  g.edges = {pair_key(f(0), f(1)), pair_key(f(1), {FeatureKind::kEdges, 3})};
  memory.learn_frame({g}, {4, Session::kHandRegard, 12.5, {}});
  memory.learn_frame({graph({f(5), f(6)})}, {5, Session::kObject, 20.0, {}});
  memory.learn_frame({graph({f(5), f(6)})}, {6, Session::kObject, 21.0, {}});
  memory.set_label(1, "cube");
  const ProtoObjectMemory back = ProtoObjectMemory::from_json(memory.to_json());
  EXPECT_EQ(back.to_json(), memory.to_json());
  EXPECT_EQ(back.at(0).edges, memory.at(0).edges);
  EXPECT_EQ(back.at(1).triggers_per_stage, (std::map<int, int>{{5, 1}, {6, 1}}));
  EXPECT_EQ(back.options().stable_frames, 1);
  EXPECT_THROW(ProtoObjectMemory::from_json(nlohmann::json::object()), core::InternalError);
}

}  // namespace
}  // namespace ontogeny::learning::proto_objects
