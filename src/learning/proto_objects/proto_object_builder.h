#pragma once
// One frame at a time, paper 000's proto-object pipeline (Fig. 4 and 5; ../shared/specs/
// paper000-rest.md §4.9-4.10): detected features -> instances and pair instances with their
// events and confidences (pair_tracker.h) -> observed graphs (graph.h) -> proto-objects
// generated or triggered (proto_object_memory.h). It owns the pairs' S^p memory and the PO memory;
// the feature maps (feature_maps.h) stay with the caller, who maps detections to features.
//
// A frame is valid when the eyes were still since the last one [O, §4.9.1]; an invalid frame
// forgets every instance (so S^i starts again at 0) and every feature set's stability.
//
// Recognition of a still object [P idea, R mechanics, §4.10]: "simulated movements of feature
// instances in the retina are produced". From one frame's detections the builder forgets the
// retina, sees the frame once, then microsaccade_frames shifted copies, each displaced from the
// last by one random vector (the same for every instance) of magnitude U[min_px, max_px] plus
// optional independent jitter, with S^p frozen; the graphs after the last copy are what is seen.
// A rigid shift keeps every distance, so the first copy from the third on that moves >= move_px
// gives E^S and S^i = 1 (shifts under move_px have no E^M); the confidence is then S^p.

#include <nlohmann/json.hpp>
#include <random>
#include <vector>

#include "learning/proto_objects/graph.h"
#include "learning/proto_objects/pair_tracker.h"
#include "learning/proto_objects/proto_object_memory.h"

namespace ontogeny::learning::proto_objects {

struct MicrosaccadeOptions {
  int frames = 10;      // simulated frames after the still one [O]
  double min_px = 1.0;  // the shift's magnitude, uniform in [min_px, max_px] [O]
  double max_px = 3.0;
  double jitter_px = 0.0;        // sd of per-instance jitter about the shifted place [O]
  std::string validate() const;  // "" or a message naming the field
};

struct ProtoObjectBuilderOptions {
  PairTrackerOptions pairs;
  ProtoObjectOptions proto_objects;
  double graph_confidence = 0.5;  // [P] "set to 0.5", inclusive
  MicrosaccadeOptions microsaccades;
  std::string validate() const;  // "" or a message naming the field
};

struct FrameResult {
  std::vector<ObservedGraph> graphs;   // this frame's observed graphs
  std::vector<GraphOutcome> outcomes;  // one per graph, in order
  std::vector<int> created;            // POs generated this frame
  // Fig. 10's measure: the features (N^o) of each graph that generated or triggered a PO.
  std::vector<int> features_per_graph;
};

class ProtoObjectBuilder {
 public:
  // Options that fail validate() are a failed check (core::InternalError).
  explicit ProtoObjectBuilder(ProtoObjectBuilderOptions options = {});

  // One valid learning frame: S^p learns, POs are generated or triggered.
  FrameResult learn(const std::vector<DetectedFeature>& frame, const LearnContext& context);
  // An invalid frame (the eyes moved).
  void invalid_frame();
  // One valid frame that learns nothing (S^p frozen, no PO touched): its observed graphs.
  std::vector<ObservedGraph> observe(const std::vector<DetectedFeature>& frame);
  // A still object's detections through the microsaccade simulation: the observed graphs after
  // the last simulated frame. Learns nothing; forgets the retina before and after.
  std::vector<ObservedGraph> observe_still(const std::vector<DetectedFeature>& frame,
                                           std::mt19937_64& rng);

  const PairTracker& tracker() const { return tracker_; }
  const PairMemory& pair_memory() const { return pairs_; }
  PairMemory& pair_memory() { return pairs_; }
  const ProtoObjectMemory& memory() const { return memory_; }
  ProtoObjectMemory& memory() { return memory_; }
  const ProtoObjectBuilderOptions& options() const { return options_; }

  // The learned state for a checkpoint: {"pairs": S^p memory, "proto_objects": PO memory,
  // "next_instance_id"}. restore_state replaces them in a builder made with the same options and
  // forgets the retina and the feature sets' stability, as invalid_frame() does (so checkpoint
  // where a frame is invalid anyway, e.g. at a stage's end); instance ids go on from where the
  // saved builder's were. A document of another shape, or a PO memory saved with other options,
  // is a failed check (core::InternalError) that leaves the builder unchanged.
  nlohmann::json state_json() const;
  void restore_state(const nlohmann::json& j);

 private:
  ProtoObjectBuilderOptions options_;
  PairTracker tracker_;
  PairMemory pairs_;
  ProtoObjectMemory memory_;
};

// The simulated frames of observe_still: `frames` shifted copies of `still` (exposed for tests).
std::vector<std::vector<DetectedFeature>> microsaccade_frames(
    const std::vector<DetectedFeature>& still, const MicrosaccadeOptions& options,
    std::mt19937_64& rng);

}  // namespace ontogeny::learning::proto_objects
