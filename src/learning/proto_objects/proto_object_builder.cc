#include "learning/proto_objects/proto_object_builder.h"

#include <fmt/format.h>

#include <cmath>

#include "core/check.h"
#include "core/exact_json.h"

namespace ontogeny::learning::proto_objects {

std::string MicrosaccadeOptions::validate() const {
  if (frames < 1) return fmt::format("MicrosaccadeOptions: frames must be >= 1, got {}", frames);
  if (!(min_px >= 0.0 && max_px >= min_px && std::isfinite(max_px))) {
    return fmt::format("MicrosaccadeOptions: need 0 <= min_px <= max_px, got {} and {}", min_px,
                       max_px);
  }
  if (!(jitter_px >= 0.0 && std::isfinite(jitter_px))) {
    return fmt::format("MicrosaccadeOptions: jitter_px must be >= 0, got {}", jitter_px);
  }
  return "";
}

std::string ProtoObjectBuilderOptions::validate() const {
  for (const std::string& s :
       {pairs.validate(), proto_objects.validate(), microsaccades.validate()}) {
    if (!s.empty()) return s;
  }
  if (!(graph_confidence >= 0.0 && std::isfinite(graph_confidence))) {
    return fmt::format("ProtoObjectBuilderOptions: graph_confidence must be >= 0, got {}",
                       graph_confidence);
  }
  return "";
}

ProtoObjectBuilder::ProtoObjectBuilder(ProtoObjectBuilderOptions options)
    : options_(options), tracker_(options.pairs), memory_(options.proto_objects) {
  const std::string problem = options_.validate();
  ONTOGENY_CHECK(problem.empty(), "{}", problem);
}

FrameResult ProtoObjectBuilder::learn(const std::vector<DetectedFeature>& frame,
                                      const LearnContext& context) {
  FrameResult r;
  r.graphs =
      observed_graphs(tracker_.step(frame, pairs_, /*learn=*/true), options_.graph_confidence);
  r.outcomes = memory_.learn_frame(r.graphs, context);
  for (std::size_t i = 0; i < r.outcomes.size(); ++i) {
    if (r.outcomes[i].created) r.created.push_back(r.outcomes[i].po);
    if (r.outcomes[i].po >= 0) {
      r.features_per_graph.push_back(static_cast<int>(r.graphs[i].features.size()));
    }
  }
  return r;
}

void ProtoObjectBuilder::invalid_frame() {
  tracker_.reset();
  memory_.forget_stability();
}

nlohmann::json ProtoObjectBuilder::state_json() const {
  return {{"pairs", pairs_.to_json()},
          {"proto_objects", memory_.to_json()},
          {"next_instance_id", tracker_.next_instance_id()}};
}

void ProtoObjectBuilder::restore_state(const nlohmann::json& j) {
  constexpr const char* kWhat = "ProtoObjectBuilder::restore_state";
  PairMemory pairs = PairMemory::from_json(core::json_member(j, "pairs", kWhat));
  ProtoObjectMemory memory =
      ProtoObjectMemory::from_json(core::json_member(j, "proto_objects", kWhat));
  const int next_id = core::json_int(core::json_member(j, "next_instance_id", kWhat), kWhat);
  ONTOGENY_CHECK(next_id >= 0, "{}: next instance id {}", kWhat, next_id);
  // The options are this builder's; a memory saved under others would not resume the same run.
  ONTOGENY_CHECK(memory.to_json()["options"] == memory_.to_json()["options"],
                 "{}: the PO memory was saved with other options", kWhat);
  pairs_ = std::move(pairs);
  memory_ = std::move(memory);  // from_json keeps no stability counts
  tracker_.reset(next_id);
}

std::vector<ObservedGraph> ProtoObjectBuilder::observe(const std::vector<DetectedFeature>& frame) {
  return observed_graphs(tracker_.step(frame, pairs_, /*learn=*/false), options_.graph_confidence);
}

std::vector<ObservedGraph> ProtoObjectBuilder::observe_still(
    const std::vector<DetectedFeature>& frame, std::mt19937_64& rng) {
  tracker_.reset();
  std::vector<ObservedGraph> graphs = observe(frame);
  for (const auto& shifted : microsaccade_frames(frame, options_.microsaccades, rng)) {
    graphs = observe(shifted);
  }
  tracker_.reset();
  return graphs;
}

std::vector<std::vector<DetectedFeature>> microsaccade_frames(
    const std::vector<DetectedFeature>& still, const MicrosaccadeOptions& options,
    std::mt19937_64& rng) {
  const std::string problem = options.validate();
  ONTOGENY_CHECK(problem.empty(), "{}", problem);
  std::uniform_real_distribution<double> magnitude(options.min_px, options.max_px);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
  std::normal_distribution<double> jitter(0.0, 1.0);
  std::vector<std::vector<DetectedFeature>> out;
  std::vector<DetectedFeature> base = still;  // rigidly shifted, frame after frame
  for (int k = 0; k < options.frames; ++k) {
    const double r = magnitude(rng), a = angle(rng);
    const Eigen::Vector2d shift(r * std::cos(a), r * std::sin(a));
    std::vector<DetectedFeature> shown = base;
    for (std::size_t i = 0; i < base.size(); ++i) {
      base[i].retina_px += shift;
      shown[i].retina_px = base[i].retina_px;
      if (options.jitter_px > 0.0) {
        shown[i].retina_px += options.jitter_px * Eigen::Vector2d(jitter(rng), jitter(rng));
      }
    }
    out.push_back(std::move(shown));
  }
  return out;
}

}  // namespace ontogeny::learning::proto_objects
