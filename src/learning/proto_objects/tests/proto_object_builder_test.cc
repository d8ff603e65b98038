// The whole pipeline on a synthetic stream: a rigid moving object becomes a proto-object at the
// hand-computed frame; held still, the microsaccade simulation recognises it with confidence S^p;
// its simulated frames are rigid shifts (distances kept, steps within [1, 3] px).
#include "learning/proto_objects/proto_object_builder.h"

#include <gtest/gtest.h>

namespace ontogeny::learning::proto_objects {
namespace {

const FeatureId kA{FeatureKind::kColour, 0};
const FeatureId kB{FeatureKind::kEdges, 4};
const FeatureId kC{FeatureKind::kBrightness, 1};

std::vector<DetectedFeature> object_at(double x, double y) {
  return {{kA, {x, y}}, {kB, {x + 15, y + 5}}, {kC, {x - 10, y + 12}}};
}

TEST(ProtoObjectBuilder, ARigidObjectBecomesAProtoObjectAtTheHandComputedFrame) {
  // Three features moving rigidly 2 px a frame: each of the 3 pairs has S^p = 0.01 (t - 2) from
  // t = 3 (as in pair_tracker_test), so all edges reach 0.5 at t = 52; the graph {A, B, C} is
  // then stable at t = 54 (3 frames) and the PO is created there, triggered from t = 55.
  ProtoObjectBuilder builder;
  const LearnContext ctx{3, Session::kObject, 0.0, {}};
  for (int t = 0; t <= 51; ++t) {
    EXPECT_TRUE(builder.learn(object_at(100 + 2 * t, 80), ctx).graphs.empty()) << t;
  }
  for (int t = 52; t <= 53; ++t) {
    const FrameResult r = builder.learn(object_at(100 + 2 * t, 80), ctx);
    ASSERT_EQ(r.graphs.size(), 1u);
    EXPECT_EQ(r.outcomes[0].po, -1);
    EXPECT_TRUE(r.features_per_graph.empty());
  }
  FrameResult r = builder.learn(object_at(100 + 2 * 54, 80), ctx);
  EXPECT_EQ(r.created, (std::vector<int>{0}));
  EXPECT_EQ(r.features_per_graph, (std::vector<int>{3}));
  EXPECT_EQ(builder.memory().at(0).features, (std::vector<FeatureId>{kC, kA, kB}));
  EXPECT_EQ(builder.memory().at(0).edges.size(), 3u);
  EXPECT_EQ(builder.memory().at(0).created_stage, 3);
  r = builder.learn(object_at(100 + 2 * 55, 80), ctx);
  EXPECT_TRUE(r.outcomes[0].triggered);
  EXPECT_TRUE(r.created.empty());
}

TEST(ProtoObjectBuilder, AStillObjectIsSeenThroughSimulatedMicrosaccades) {
  ProtoObjectBuilder builder;
  const LearnContext ctx;
  for (int t = 0; t <= 70; ++t) builder.learn(object_at(60 + 2 * t, 80), ctx);
  const double s_p = builder.pair_memory().strength(pair_key(kA, kB));
  EXPECT_NEAR(s_p, 0.01 * 68, 1e-9);
  std::mt19937_64 rng(11);
  // Still, the pairs would have no E^M: observe() of the same frame repeated finds no graph...
  builder.invalid_frame();
  std::vector<ObservedGraph> still;
  for (int i = 0; i < 12; ++i) still = builder.observe(object_at(150, 90));
  EXPECT_TRUE(still.empty());
  // ...the simulation shifts them together: E^M, E^S, S^i = 1 from the third shift, and the
  // confidence is S^p (0.68 >= 0.5): the learned graph again. Nothing was learned.
  const auto graphs = builder.observe_still(object_at(150, 90), rng);
  ASSERT_EQ(graphs.size(), 1u);
  EXPECT_EQ(graphs[0].features, (std::vector<FeatureId>{kC, kA, kB}));
  EXPECT_NEAR(graphs[0].min_confidence, s_p, 1e-9);
  EXPECT_EQ(builder.pair_memory().strength(pair_key(kA, kB)), s_p);
  EXPECT_EQ(builder.memory().size(), 1);
  // Features never learned together give nothing.
  const FeatureId d{FeatureKind::kColour, 9}, e{FeatureKind::kEdges, 9};
  EXPECT_TRUE(builder.observe_still({{d, {50, 50}}, {e, {70, 50}}}, rng).empty());
  EXPECT_FALSE(builder.pair_memory().contains(pair_key(d, e)));
}

TEST(Microsaccades, SimulatedFramesAreRigidShiftsOfTheStillFrame) {
  MicrosaccadeOptions o;
  std::mt19937_64 rng(5);
  const auto still = object_at(100, 100);
  const auto frames = microsaccade_frames(still, o, rng);
  ASSERT_EQ(frames.size(), 10u);
  auto previous = still;
  for (const auto& fr : frames) {
    const Eigen::Vector2d shift = fr[0].retina_px - previous[0].retina_px;
    EXPECT_GE(shift.norm(), 1.0 - 1e-12);
    EXPECT_LE(shift.norm(), 3.0 + 1e-12);
    for (std::size_t i = 0; i < fr.size(); ++i) {
      EXPECT_TRUE((fr[i].retina_px - previous[i].retina_px).isApprox(shift, 1e-12));
      EXPECT_EQ(fr[i].feature, still[i].feature);
    }
    previous = fr;
  }
}

TEST(Microsaccades, JitterIsAboutTheShiftedPlaceAndDoesNotAccumulate) {
  // No shift, jitter sd 0.5 px over 200 frames: a random walk would wander ~7 px; jitter about
  // the place stays within 6 sd (3 px) of it.
  MicrosaccadeOptions o;
  o.frames = 200;
  o.min_px = o.max_px = 0.0;
  o.jitter_px = 0.5;
  std::mt19937_64 rng(9);
  const auto still = object_at(100, 100);
  for (const auto& fr : microsaccade_frames(still, o, rng)) {
    for (std::size_t i = 0; i < fr.size(); ++i) {
      EXPECT_LT((fr[i].retina_px - still[i].retina_px).norm(), 3.0);
    }
  }
}

}  // namespace
}  // namespace ontogeny::learning::proto_objects
