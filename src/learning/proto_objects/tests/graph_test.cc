// Graph building: a frame of known pair confidences gives known components (the 0.5 inclusive,
// a feature seen twice counted once); and through the tracker, two objects whose features move
// at different moments give one graph each, at the hand-computed frames, and no cross pairs.
#include "learning/proto_objects/graph.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>

namespace ontogeny::learning::proto_objects {
namespace {

FeatureId colour(int f) { return {FeatureKind::kColour, f}; }
FeatureId edges(int f) { return {FeatureKind::kEdges, f}; }

Instance instance(int id, const FeatureId& f, double x, double y) {
  Instance i;
  i.id = id;
  i.feature = f;
  i.retina_px = Eigen::Vector2d(x, y);
  i.frames = 2;
  return i;
}

PairInstance pair(const TrackedFrame& fr, int a, int b, double confidence) {
  PairInstance p;
  p.a = a;
  p.b = b;
  p.key = pair_key(fr.instances[static_cast<std::size_t>(a)].feature,
                   fr.instances[static_cast<std::size_t>(b)].feature);
  p.s_p = confidence;
  p.s_i = 1.0;
  return p;
}

TEST(Graphs, KnownConfidencesGiveKnownComponents) {
  TrackedFrame fr;
  fr.instances = {instance(0, colour(0), 0, 0),     instance(1, edges(0), 10, 0),
                  instance(2, colour(1), 20, 0),    instance(3, edges(1), 100, 100),
                  instance(4, colour(2), 110, 100), instance(5, edges(2), 200, 0),
                  instance(6, colour(0), 0, 30)};
  fr.pairs = {pair(fr, 0, 1, 0.6), pair(fr, 1, 2, 0.5),   // 0.5: inclusive
              pair(fr, 3, 4, 0.9), pair(fr, 4, 5, 0.49),  // 0.49: no edge, 5 alone
              pair(fr, 1, 6, 0.7)};                       // colour(0) a second time
  const auto graphs = observed_graphs(fr);
  ASSERT_EQ(graphs.size(), 2u);
  EXPECT_EQ(graphs[0].instances, (std::vector<int>{0, 1, 2, 6}));
  EXPECT_EQ(graphs[0].features, (std::vector<FeatureId>{colour(0), colour(1), edges(0)}));
  EXPECT_EQ(graphs[0].edges.size(), 2u);  // (0,1) and (1,6) are one abstraction
  EXPECT_DOUBLE_EQ(graphs[0].min_confidence, 0.5);
  EXPECT_TRUE(graphs[0].centroid_px.isApprox(Eigen::Vector2d(7.5, 7.5)));  // (0+10+20+0)/4, 30/4
  EXPECT_EQ(graphs[1].instances, (std::vector<int>{3, 4}));
  EXPECT_TRUE(graphs[1].centroid_px.isApprox(Eigen::Vector2d(105, 100)));
  // A higher threshold cuts the 0.5 and 0.6 edges: {1, 6} and {3, 4} remain.
  const auto strict = observed_graphs(fr, 0.65);
  ASSERT_EQ(strict.size(), 2u);
  EXPECT_EQ(strict[0].instances, (std::vector<int>{1, 6}));
}

// A second implementation: components by breadth-first search over the kept edges.
std::vector<std::vector<int>> components_by_search(const TrackedFrame& fr, double threshold) {
  std::map<int, std::vector<int>> next;
  for (const auto& p : fr.pairs) {
    if (p.confidence() < threshold - kConfidenceTolerance) continue;
    next[p.a].push_back(p.b);
    next[p.b].push_back(p.a);
  }
  std::set<int> seen;
  std::vector<std::vector<int>> out;
  for (const auto& [start, unused] : next) {
    if (seen.count(start)) continue;
    std::vector<int> component, queue = {start};
    seen.insert(start);
    while (!queue.empty()) {
      const int x = queue.back();
      queue.pop_back();
      component.push_back(x);
      for (int y : next[x]) {
        if (seen.insert(y).second) queue.push_back(y);
      }
    }
    std::sort(component.begin(), component.end());
    out.push_back(component);
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Graphs, UnionFindAgreesWithASearchOnRandomFrames) {
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> confidence(0.0, 1.0);
  std::bernoulli_distribution linked(0.15);
  for (int trial = 0; trial < 100; ++trial) {
    TrackedFrame fr;
    for (int i = 0; i < 12; ++i) fr.instances.push_back(instance(i, colour(i % 5), i, 0));
    for (int a = 0; a < 12; ++a) {
      for (int b = a + 1; b < 12; ++b) {
        if (linked(rng)) fr.pairs.push_back(pair(fr, a, b, confidence(rng)));
      }
    }
    std::vector<std::vector<int>> found;
    for (const auto& g : observed_graphs(fr)) found.push_back(g.instances);
    std::sort(found.begin(), found.end());
    EXPECT_EQ(found, components_by_search(fr, 0.5)) << trial;
  }
}

TEST(Graphs, TwoObjectsMovingAtDifferentMomentsGiveOneGraphEach) {
  // Object 1 {A, B} moves 3 px right on odd frames, object 2 {C, D} 3 px down on even frames,
  // 100 px away. Cross pairs never move together (E^M = 0), so never gain S^p. Object 1's pair
  // has E^S on odd t >= 3, (t - 1) / 2 of them by frame t: S^p = 0.5 first at t = 101. Object 2's
  // on even t >= 4, (t - 2) / 2 by t: 0.5 first at t = 102.
  const FeatureId a = colour(0), b = edges(0), c = colour(1), d = edges(1);
  PairTracker tracker;
  PairMemory memory;
  auto step = [&](int t) {
    const double x = 100 + 3.0 * ((t + 1) / 2);  // moved at t = 1, 3, 5, ...
    const double y = 100 + 3.0 * (t / 2);        // moved at t = 2, 4, 6, ...
    return observed_graphs(tracker.step(
        {{a, {x, 100}}, {b, {x + 20, 100}}, {c, {200, y}}, {d, {200, y + 20}}}, memory, true));
  };
  for (int t = 0; t <= 100; ++t) EXPECT_TRUE(step(t).empty()) << t;
  auto graphs = step(101);
  ASSERT_EQ(graphs.size(), 1u);
  EXPECT_EQ(graphs[0].features, (std::vector<FeatureId>{a, b}));
  graphs = step(102);
  ASSERT_EQ(graphs.size(), 2u);
  EXPECT_EQ(graphs[0].features, (std::vector<FeatureId>{a, b}));
  EXPECT_EQ(graphs[1].features, (std::vector<FeatureId>{c, d}));
  for (const FeatureId& x : {a, b}) {
    for (const FeatureId& y : {c, d}) EXPECT_EQ(memory.strength(pair_key(x, y)), 0.0);
  }
}

}  // namespace
}  // namespace ontogeny::learning::proto_objects
