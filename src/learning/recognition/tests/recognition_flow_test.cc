// Fig. 5 end to end on synthetic feature streams: two toys that share two features (as the cube
// and the hammer share colours) are learned as proto-objects; held still, the one seen whole is
// recognised by sight, and seen without its distinguishing feature it is ambiguous (eq. 5)
// until a grasp's closure picks it (Alg. 3).
#include <gtest/gtest.h>

#include "learning/proto_objects/proto_object_builder.h"
#include "learning/recognition/posture_memory.h"
#include "learning/recognition/recogniser.h"

namespace ontogeny::learning::recognition {
namespace {

using proto_objects::DetectedFeature;
using proto_objects::FeatureId;
using proto_objects::FeatureKind;
using proto_objects::FrameResult;
using proto_objects::ProtoObjectBuilder;

const FeatureId kRed{FeatureKind::kColour, 0};
const FeatureId kBright{FeatureKind::kBrightness, 0};
const FeatureId kCubeEdges{FeatureKind::kEdges, 0};
const FeatureId kHammerEdges{FeatureKind::kEdges, 1};

std::vector<DetectedFeature> toy(const FeatureId& shape, double x, bool with_shape = true) {
  std::vector<DetectedFeature> f = {{kRed, {x, 100}}, {kBright, {x + 12, 104}}};
  if (with_shape) f.push_back({shape, {x + 5, 110}});
  return f;
}

TEST(RecognitionFlow, SharedFeaturesAreAmbiguousUntilTheGraspDecides) {
  ProtoObjectBuilder builder;
  PostureMemory postures(8);
  // The cube moves for 60 frames: {red, bright, cube edges} becomes PO 0 at frame 54.
  for (int t = 0; t < 60; ++t) builder.learn(toy(kCubeEdges, 40 + 2 * t), {});
  ASSERT_EQ(builder.memory().size(), 1);
  builder.invalid_frame();
  // The hammer: its {red, bright} pair is already strong, so at first it triggers the cube's PO
  // (M = 0.9 + 0.1 * 2/3); once its own edge pairs are strong, {red, bright, hammer edges}
  // (M = 2/3 against PO 0) becomes PO 1.
  bool triggered_cube = false;
  for (int t = 0; t < 70; ++t) {
    const FrameResult r = builder.learn(toy(kHammerEdges, 40 + 2 * t), {});
    for (const auto& o : r.outcomes) triggered_cube |= o.triggered && o.po == 0;
  }
  EXPECT_TRUE(triggered_cube);
  ASSERT_EQ(builder.memory().size(), 2);
  EXPECT_EQ(builder.memory().at(1).features, (std::vector<FeatureId>{kBright, kRed, kHammerEdges}));
  // Grasps during learning: the cube closes to 50-60 %, the hammer to 96-98 %.
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(8, 20.0);
  for (double c : {50.0, 55.0, 60.0}) postures.add(0, q, c);
  for (double c : {96.0, 97.0, 98.0}) postures.add(1, q, c);

  std::mt19937_64 rng(3);
  // The hammer held still and seen whole: PO 1 at M = 1 against PO 0 at 2/3: ratio 0.667 < 0.8,
  // a confident visual decision.
  auto graphs = builder.observe_still(toy(kHammerEdges, 150), rng);
  ASSERT_EQ(graphs.size(), 1u);
  auto guess = visual_guess(recognition_candidates(builder.memory(), graphs[0].features, false));
  ASSERT_TRUE(guess.has_value());
  EXPECT_EQ(guess->po, 1);
  EXPECT_FALSE(guess->ambiguous);
  EXPECT_NEAR(guess->ratio, (0.6 + 0.2 / 3.0) / 1.0, 1e-12);
  EXPECT_EQ(recognise_by_sight(*guess).how, Resolution::kVisual);
  // Seen without its edges (an immature eye): {red, bright} matches both at 0.9667: ambiguous.
  graphs = builder.observe_still(toy(kHammerEdges, 150, false), rng);
  ASSERT_EQ(graphs.size(), 1u);
  guess = visual_guess(recognition_candidates(builder.memory(), graphs[0].features, false));
  ASSERT_TRUE(guess.has_value());
  EXPECT_TRUE(guess->ambiguous);
  EXPECT_EQ(guess->po, 0);  // the tie goes to the lower id: by sight alone, a wrong guess
  EXPECT_EQ(recognise_by_sight(*guess).how, Resolution::kGuess);
  // A grasp closing to 95 %: |95 - 55| = 40 against |95 - 97| = 2: the hammer, by grasp.
  const Recognition r = recognise_with_grasp(*guess, 95.0, postures, builder.memory());
  EXPECT_EQ(r.po, 1);
  EXPECT_EQ(r.how, Resolution::kGrasp);
  // Nothing was learned while recognising.
  EXPECT_EQ(builder.memory().size(), 2);
}

}  // namespace
}  // namespace ontogeny::learning::recognition
