// Checkpoints of the proto-object learners: restored from their state JSON (through text) and fed
// the same continued sequence as the saved ones, they give bit-identical outputs and state.
#include <gtest/gtest.h>

#include <random>

#include "core/check.h"
#include "core/rng_state.h"
#include "learning/proto_objects/feature_maps.h"
#include "learning/proto_objects/proto_object_builder.h"

namespace ontogeny::learning::proto_objects {
namespace {

nlohmann::json through_text(const nlohmann::json& j) { return nlohmann::json::parse(j.dump()); }

std::mt19937_64 copy_of(const std::mt19937_64& rng) {
  std::mt19937_64 copy;
  core::restore_rng(copy, core::rng_state(rng));
  return copy;
}

// A random observation of a random kind, within the paper's ranges.
FeatureObservation random_observation(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int kind = std::uniform_int_distribution<int>(0, kFeatureKinds - 1)(rng);
  const int dims = kind < 2 ? 2 : 3;
  Eigen::VectorXd x(dims);
  for (int d = 0; d < dims; ++d) x[d] = 180.0 * u(rng);
  return {static_cast<FeatureKind>(kind), x, Eigen::Vector2d(320 * u(rng), 240 * u(rng))};
}

TEST(FeatureMapsCheckpoint, RestoredMapsLearnAndRecogniseExactlyAsTheSavedOnes) {
  FeatureMaps saved;
  std::mt19937_64 rng(21);
  for (int i = 0; i < 300; ++i) saved.learn(random_observation(rng));
  const nlohmann::json state = saved.state_json();
  FeatureMaps restored;
  restored.restore_state(through_text(state));
  EXPECT_EQ(restored.state_json().dump(), state.dump());
  EXPECT_EQ(restored.size(), saved.size());
  for (int i = 0; i < 200; ++i) {
    const FeatureObservation o = random_observation(rng);
    if (i % 2) {
      EXPECT_EQ(saved.learn(o).feature, restored.learn(o).feature) << i;
      continue;
    }
    const auto a = saved.recognise(o);
    const auto b = restored.recognise(o);
    ASSERT_EQ(a.has_value(), b.has_value()) << i;
    if (a) {
      EXPECT_EQ(a->feature, b->feature) << i;
    }
  }
  EXPECT_EQ(restored.state_json().dump(), saved.state_json().dump());
}

TEST(FeatureMapsCheckpoint, MalformedStateIsRefused) {
  FeatureMaps maps;
  std::mt19937_64 rng(22);
  for (int i = 0; i < 20; ++i) maps.learn(random_observation(rng));
  const nlohmann::json good = maps.state_json();
  FeatureMaps target;
  EXPECT_THROW(target.restore_state(nlohmann::json::array()), core::InternalError);
  nlohmann::json missing = good;
  missing.erase("colour");
  EXPECT_THROW(target.restore_state(missing), core::InternalError);
  nlohmann::json periods = good;
  periods["motion"]["periods"] = {0.0, 0.0};  // the direction would no longer wrap
  EXPECT_THROW(target.restore_state(periods), core::InternalError);
  FeatureMapOptions other;
  other.radius[1] = 30.0;
  FeatureMaps different(other);
  EXPECT_THROW(different.restore_state(good), core::InternalError);
  EXPECT_EQ(target.size(), 0);
}

const FeatureId kA{FeatureKind::kColour, 0};
const FeatureId kB{FeatureKind::kEdges, 4};
const FeatureId kC{FeatureKind::kBrightness, 1};
const FeatureId kD{FeatureKind::kMotion, 2};
const FeatureId kE{FeatureKind::kColour, 3};

// Two rigid objects moving apart with a little random jitter, and now and then a lost frame.
std::vector<DetectedFeature> scene(int t, std::mt19937_64& rng) {
  std::normal_distribution<double> jitter(0.0, 0.3);
  auto at = [&](const FeatureId& f, double x, double y) {
    return DetectedFeature{f, Eigen::Vector2d(x + jitter(rng), y + jitter(rng))};
  };
  const double x = 60 + 2 * (t % 80), y = 200 - 1.5 * (t % 60);
  return {at(kA, x, 80), at(kB, x + 15, 85), at(kC, x - 10, 92), at(kD, 250, y),
          at(kE, 262, y + 8)};
}

void expect_same(const FrameResult& a, const FrameResult& b) {
  ASSERT_EQ(a.graphs.size(), b.graphs.size());
  for (std::size_t i = 0; i < a.graphs.size(); ++i) {
    EXPECT_EQ(a.graphs[i].instances, b.graphs[i].instances);
    EXPECT_EQ(a.graphs[i].features, b.graphs[i].features);
    EXPECT_EQ(a.graphs[i].edges, b.graphs[i].edges);
    EXPECT_EQ(a.graphs[i].centroid_px.x(), b.graphs[i].centroid_px.x());
    EXPECT_EQ(a.graphs[i].centroid_px.y(), b.graphs[i].centroid_px.y());
    EXPECT_EQ(a.graphs[i].min_confidence, b.graphs[i].min_confidence);
  }
  ASSERT_EQ(a.outcomes.size(), b.outcomes.size());
  for (std::size_t i = 0; i < a.outcomes.size(); ++i) {
    EXPECT_EQ(a.outcomes[i].po, b.outcomes[i].po);
    EXPECT_EQ(a.outcomes[i].created, b.outcomes[i].created);
    EXPECT_EQ(a.outcomes[i].triggered, b.outcomes[i].triggered);
    EXPECT_EQ(a.outcomes[i].grown, b.outcomes[i].grown);
    EXPECT_EQ(a.outcomes[i].best.m, b.outcomes[i].best.m);
  }
  EXPECT_EQ(a.created, b.created);
  EXPECT_EQ(a.features_per_graph, b.features_per_graph);
}

// From frame `from` to `to`, learning; every 25th frame is invalid (the eyes moved).
std::vector<FrameResult> run(ProtoObjectBuilder& builder, int from, int to, std::mt19937_64& rng) {
  std::vector<FrameResult> out;
  for (int t = from; t < to; ++t) {
    const std::vector<DetectedFeature> frame = scene(t, rng);
    if (t % 25 == 24) {
      builder.invalid_frame();
      continue;
    }
    out.push_back(builder.learn(frame, {2, Session::kObject, 0.1 * t, {}}));
  }
  return out;
}

TEST(ProtoObjectBuilderCheckpoint, ARestoredBuilderLearnsExactlyAsTheSavedOne) {
  ProtoObjectBuilder saved;
  std::mt19937_64 rng(23);
  run(saved, 0, 150, rng);
  ASSERT_GT(saved.memory().size(), 0);  // the checkpoint holds proto-objects
  // A checkpoint at a stage's end, where the frame is invalid anyway.
  saved.invalid_frame();
  const nlohmann::json state = saved.state_json();
  ProtoObjectBuilder restored;
  restored.restore_state(through_text(state));
  EXPECT_EQ(restored.state_json().dump(), state.dump());
  std::mt19937_64 rng_b = copy_of(rng);
  const auto a = run(saved, 150, 300, rng);
  const auto b = run(restored, 150, 300, rng_b);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) expect_same(a[i], b[i]);
  // Recognition of a still object draws the same microsaccades.
  const auto still_a = saved.observe_still(scene(7, rng), rng);
  const auto still_b = restored.observe_still(scene(7, rng_b), rng_b);
  ASSERT_EQ(still_a.size(), still_b.size());
  for (std::size_t i = 0; i < still_a.size(); ++i) {
    EXPECT_EQ(still_a[i].features, still_b[i].features);
    EXPECT_EQ(still_a[i].min_confidence, still_b[i].min_confidence);
  }
  EXPECT_EQ(restored.state_json().dump(), saved.state_json().dump());
}

TEST(ProtoObjectBuilderCheckpoint, MalformedStateIsRefusedAndChangesNothing) {
  ProtoObjectBuilder builder;
  std::mt19937_64 rng(24);
  run(builder, 0, 100, rng);
  const nlohmann::json good = builder.state_json();
  ProtoObjectBuilder target;
  const std::string before = target.state_json().dump();
  EXPECT_THROW(target.restore_state(nlohmann::json::object()), core::InternalError);
  nlohmann::json id = good;
  id["next_instance_id"] = -1;
  EXPECT_THROW(target.restore_state(id), core::InternalError);
  nlohmann::json pairs = good;
  pairs["pairs"].push_back(good["pairs"][0]);  // a pair twice
  EXPECT_THROW(target.restore_state(pairs), core::InternalError);
  nlohmann::json po = good;
  po["proto_objects"]["proto_objects"][0]["created_time_s"] = "soon";
  EXPECT_THROW(target.restore_state(po), core::InternalError);
  nlohmann::json type = good;
  type["proto_objects"]["proto_objects"][0]["hand_associations"] = "many";
  EXPECT_THROW(target.restore_state(type), core::InternalError);
  EXPECT_EQ(target.state_json().dump(), before);
  // A memory saved under other options would not resume the same run.
  ProtoObjectBuilderOptions other;
  other.proto_objects.stable_frames = 5;
  ProtoObjectBuilder different(other);
  EXPECT_THROW(different.restore_state(good), core::InternalError);
}

}  // namespace
}  // namespace ontogeny::learning::proto_objects
