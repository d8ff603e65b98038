#pragma once
// Proto-objects and their memory (paper 000 Sec. II-G, eq. 3-4; ../shared/specs/paper000-rest.md
// §4.9.7-4.9.8).
//
// Matching [P]: for an observed graph with feature set F_o and a stored one F_m,
//   N^c = |F_o ∩ F_m|, N^o = |F_o|, N^m = |F_m|, M^o = N^c / N^o, M^m = N^c / N^m,
//   M = 0.9 M^o + 0.1 M^m (eq. 4, observed_weight 0.9).
// (The paper reads "M^m < 1 and M^o < 1" as no intersection; it is a partial overlap, and no
// intersection is N^c = 0 [R].) Features are compared by identity (kind, field).
//
// Generation and triggering [R; the paper gives no rule]: per learning frame and observed graph,
// p* is the PO of largest M (ties: the lower id). M(p*) >= trigger_threshold (0.9) triggers p*:
// for graphs of up to 8 features that means every observed feature is in p*. Otherwise, once the
// same feature set has been observed in stable_frames (3) consecutive frames, a new PO is made of
// it (or, with grow_on_supergraph and M^m(p*) = 1, p* takes the new features instead).
//
// Hand association [R, §4.11]: a PO generated or triggered during hand regard, or where the
// caller says the hand is (its predicted gaze, learning/recognition/hand_association.h), counts
// a hand association; one generated or triggered in an object session elsewhere counts an
// object association. Alg. 3's "p not hand" is object_associations > 0.

#include <Eigen/Core>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "learning/proto_objects/graph.h"

namespace ontogeny::learning::proto_objects {

struct GraphMatch {
  int common = 0;    // N^c
  int observed = 0;  // N^o
  int memory = 0;    // N^m
  double m_o = 0.0;  // 0 when N^o = 0
  double m_m = 0.0;  // 0 when N^m = 0
  double m = 0.0;
};

// Eq. 3-4 on two feature sets (each ascending and without repeats, as ObservedGraph::features;
// otherwise a failed check). M = observed_weight M^o + (1 - observed_weight) M^m.
GraphMatch match_graphs(const std::vector<FeatureId>& observed,
                        const std::vector<FeatureId>& memory, double observed_weight = 0.9);

// Who the learner was watching: its own hand (hand regard) or a toy the experimenter presents.
enum class Session { kHandRegard, kObject };

struct ProtoObject {
  int id = -1;
  std::vector<FeatureId> features;  // G^PO's nodes, ascending
  std::vector<PairKey> edges;       // G^PO's pair abstractions, ascending
  int created_stage = 0;
  Session created_in = Session::kObject;
  double created_time_s = 0.0;
  std::map<int, int> triggers_per_stage;  // generation included
  int hand_associations = 0;
  int object_associations = 0;
  std::string label;  // ground truth, for scoring only: set by the experiment, never read here

  bool hand_associated() const { return hand_associations > 0; }
  bool hand_only() const { return hand_associated() && object_associations == 0; }
};

struct ProtoObjectOptions {
  double observed_weight = 0.9;     // eq. 4's 0.9
  double trigger_threshold = 0.9;   // M of the best PO at or above this triggers it [R]
  int stable_frames = 3;            // consecutive frames of a feature set before a new PO [O]
  bool grow_on_supergraph = false;  // [O] extend p* (M^m = 1) instead of a new PO
  std::string validate() const;     // "" or a message naming the field
};

struct LearnContext {
  int stage = 1;
  Session session = Session::kObject;
  double time_s = 0.0;  // body time
  // Whether the hand is where a graph's centroid (retina px) is; empty: never.
  std::function<bool(const Eigen::Vector2d& centroid_px)> hand_at;
};

// What one observed graph did to the memory.
struct GraphOutcome {
  int po = -1;  // triggered, created or grown; -1 while its feature set is not yet stable
  bool created = false;
  bool triggered = false;
  bool grown = false;
  bool at_hand = false;
  GraphMatch best;  // against p* before any change (all zero with an empty memory)
};

struct Candidate {
  int po = -1;
  GraphMatch match;
  double confidence() const { return match.m; }  // cPO = M [R]
};

class ProtoObjectMemory {
 public:
  // Options that fail validate() are a failed check (core::InternalError).
  explicit ProtoObjectMemory(ProtoObjectOptions options = {});

  // One learning frame's observed graphs, in order; one outcome each.
  std::vector<GraphOutcome> learn_frame(const std::vector<ObservedGraph>& graphs,
                                        const LearnContext& context);

  // The PO of largest M against `features` (ties: the lower id); nullopt with no POs.
  std::optional<Candidate> best_match(const std::vector<FeatureId>& features) const;
  // Every PO sharing a feature with `features` (N^c > 0), by M descending (ties: lower id).
  std::vector<Candidate> candidates(const std::vector<FeatureId>& features) const;

  int size() const { return static_cast<int>(pos_.size()); }
  const ProtoObject& at(int id) const;  // a failed check for an unknown id
  const std::vector<ProtoObject>& all() const { return pos_; }
  void set_label(int id, std::string label);
  // An invalid frame: no feature set stays stable across it.
  void forget_stability() { stable_.clear(); }
  const ProtoObjectOptions& options() const { return options_; }

  // {"options": {...}, "proto_objects": [{id, features: [[kind, field]...], edges, ...}]}, and
  // back (without the stability counts: restore between frames that break it anyway, e.g. at a
  // stage's end). A document of another shape is a failed check (core::InternalError).
  nlohmann::json to_json() const;
  static ProtoObjectMemory from_json(const nlohmann::json& j);

 private:
  static ProtoObjectMemory read_memory(const nlohmann::json& j);  // from_json, unguarded
  int create(const ObservedGraph& g, const LearnContext& context);
  void associate(ProtoObject& po, const LearnContext& context, bool at_hand);

  ProtoObjectOptions options_;
  std::vector<ProtoObject> pos_;                  // id = index
  std::map<std::vector<FeatureId>, int> stable_;  // feature set -> consecutive frames seen
};

}  // namespace ontogeny::learning::proto_objects
