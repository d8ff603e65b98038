#pragma once
// Paper 000's graphs (Sec. II-G, Fig. 3; ../shared/specs/paper000-rest.md §4.9.6): "as long as
// pair instances of a certain confidence (set to 0.5) have at least one common feature instance,
// they are used to formulate graphs". Each frame, the salient instances are the nodes and the
// pair instances with confidence >= threshold (inclusive) the edges; every connected component
// of at least two nodes is an observed graph.

#include <Eigen/Core>
#include <vector>

#include "learning/proto_objects/pair_tracker.h"

namespace ontogeny::learning::proto_objects {

// Confidences within this of the threshold count as reaching it: 50 increments of 0.01 are
// 0.5 only up to rounding.
inline constexpr double kConfidenceTolerance = 1e-9;

struct ObservedGraph {
  std::vector<int> instances;       // node instance ids, ascending
  std::vector<FeatureId> features;  // the nodes' features, ascending, each once (F_o)
  std::vector<PairKey> edges;       // the edges' pair abstractions, ascending, each once
  Eigen::Vector2d centroid_px = Eigen::Vector2d::Zero();  // mean retina position of the nodes
  double min_confidence = 0.0;                            // of its edges
};

// The frame's observed graphs, ordered by their lowest instance id.
std::vector<ObservedGraph> observed_graphs(const TrackedFrame& frame, double threshold = 0.5);

}  // namespace ontogeny::learning::proto_objects
