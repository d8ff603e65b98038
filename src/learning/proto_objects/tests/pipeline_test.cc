// From pixels to a proto-object: a drawn two-coloured toy moving across a plain background goes
// through paper 000's four feature detectors, the feature maps and the builder. Its features move
// rigidly, so its pairs reach confidence 0.5 at their 50th E^S and the toy becomes one PO made of
// colour, brightness, edge and motion features; the still background gives none.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "learning/proto_objects/feature_maps.h"
#include "learning/proto_objects/proto_object_builder.h"
#include "perception/feature_detectors.h"

namespace ontogeny::learning::proto_objects {
namespace {

void rect(body::ImageRGB& img, int x0, int y0, int w, int h, std::uint8_t r, std::uint8_t g,
          std::uint8_t b) {
  for (int y = y0; y < y0 + h; ++y) {
    for (int x = x0; x < x0 + w; ++x) {
      std::uint8_t* p = img.at(x, y);
      p[0] = r;
      p[1] = g;
      p[2] = b;
    }
  }
}

// A light grey room with a dark still box, and the toy (red, with a white band) at x.
body::ImageRGB scene(int x) {
  body::ImageRGB img(320, 240);
  std::fill(img.pixels.begin(), img.pixels.end(), std::uint8_t{190});
  rect(img, 250, 150, 40, 40, 40, 40, 40);
  rect(img, x, 100, 36, 30, 220, 25, 30);
  rect(img, x + 36, 100, 12, 30, 255, 255, 255);
  return img;
}

TEST(ProtoObjectPipeline, AMovingToyBecomesOneProtoObject) {
  // The detectors give the toy's colour, brightness and edge features from frame 0 and three
  // motion targets (its two moving boundaries, one field, and its trailing edge, another) from
  // frame 1. The pairs without motion are salient at frame 1, have E^S from frame 3 (a window of
  // 3) and their 50th at frame 52: the graph {brightness, colour, edges} appears there. The pairs
  // with motion are salient at 2, their 50th E^S is at 53, when the graph grows to 5 features;
  // that set is stable 3 frames later, at 55, and becomes PO 0. The still box shares the toy's
  // edge field (their perimeters are a few px apart) but never moves with it: no E^S, and its
  // instance is not in the graph.
  perception::FeatureDetectors detectors;
  FeatureMaps maps;
  ProtoObjectBuilder builder;
  const LearnContext ctx{1, Session::kObject, 0.0, {}};
  int created_at = -1;
  FrameResult created;
  for (int t = 0; t < 70 && created_at < 0; ++t) {
    const perception::Features f = detectors.detect(scene(20 + 2 * t));
    const FrameResult r = builder.learn(maps.learn_all(to_observations(f, 320, 240)), ctx);
    if (!r.created.empty()) {
      created_at = t;
      created = r;
    }
  }
  EXPECT_EQ(created_at, 55);
  ASSERT_EQ(builder.memory().size(), 1);
  std::set<FeatureKind> kinds;
  for (const FeatureId& id : builder.memory().at(0).features) kinds.insert(id.kind);
  EXPECT_EQ(kinds.size(), 4u);
  EXPECT_EQ(builder.memory().at(0).features.size(), 5u);
  // The graph lies on the toy (x 130-178, y 100-130 at frame 55), not on the box.
  ASSERT_EQ(created.graphs.size(), 1u);
  const Eigen::Vector2d c = created.graphs[0].centroid_px;
  EXPECT_GT(c.x(), 130);
  EXPECT_LT(c.x(), 178);
  EXPECT_GT(c.y(), 100);
  EXPECT_LT(c.y(), 130);
  for (const Instance& i : builder.tracker().current().instances) {
    if (i.retina_px.x() > 250) {
      EXPECT_EQ(
          std::count(created.graphs[0].instances.begin(), created.graphs[0].instances.end(), i.id),
          0);
    }
  }
}

}  // namespace
}  // namespace ontogeny::learning::proto_objects
