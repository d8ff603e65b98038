#pragma once
// Instances, saliency, pairs, event heuristics and confidences of paper 000's proto-objects
// (Sec. II-G, eq. 1-2; ../shared/specs/paper000-rest.md §4.9.2-4.9.5).
//
// Instances [P saliency; R tracking]. A detection of feature f in frame t continues the instance
// of f from frame t-1 that lies nearest, if that distance d_min is < salient_px (40 px) and the
// instance is not already taken (greedy, nearest pairs first); else it starts a new instance. An
// instance is salient from its second consecutive frame on; instances not continued end.
//
// Pairs. A pair instance joins two salient instances of different features seen in one frame
// (same-feature pairs would be self-loops [R]); it ends with either instance. Its abstraction is
// the unordered feature pair, whose strength S^p lives in a PairMemory across frames, sessions
// and stages; S^p starts at 0 at a pair's first sighting, S^i at 0 for every new pair instance.
//
// Events, per frame and pair instance; d is the retina distance between the two instances, and
// d_mu, d_sigma are the mean and (population) standard deviation of its last monitor_frames
// values, the current one included:
//   E^A = 1 (the two appear together: always, for a live pair instance);
//   E^M = 1 when both instances moved this frame (move_rule; the direction is not considered);
//   with at least min_window values in the window:
//   E^D = 1 when |d - d_mu| > max(disconnect_fraction * d_mu, disconnect_px) [R/O of "d_mu is
//         found to widely fluctuate"], whether or not E^M = 1;
//   E^S = 1 when E^M = 1, E^D = 0 and the distance is reliable (similarity_rule).
// Strengths (strength_rule), with the paper's weights:
//   kIncrement [R, default]: S^i += 0.01 E^A + 0.1 E^M + 0.9 E^S - 1 E^D and
//                            S^p += 0.01 E^S - 1 E^D, each clamped to [0, 1] (clamp_strengths);
//   kInstantaneous [P literal]: the same sums without the previous value (then S^p <= 0.01 and
//                            no confidence ever reaches the graphs' 0.5).
//   confidence = S^p * S^i (eq. 1).
// Several pair instances of one abstraction in a frame (two instances of a feature beside one of
// another) change its S^p once (pair_update): kBestInstance [R, default] by the largest of their
// deltas, so that S^p counts frames of co-motion (its 50th E^S frame gives 0.5) and a second,
// unrelated instance of a feature elsewhere neither speeds it up nor unlearns it;
// kEveryInstance by each delta in turn.
// S^p changes only while learning (recognition reads it frozen, and meets no new pair there).

#include <Eigen/Core>
#include <deque>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "learning/proto_objects/feature_maps.h"

namespace ontogeny::learning::proto_objects {

enum class StrengthRule { kIncrement, kInstantaneous };
// kRelative [R, default]: |d - d_mu| < similarity_fraction * max(d_mu, relative_floor_px).
// kLiteral [P]: |d - d_mu| < similarity_fraction * max(d_sigma, literal_floor_px): never true for
// a rigid noise-free pair (d_sigma = 0 but for the floor), and true in a fixed share of frames
// under noise whatever the rigidity.
enum class SimilarityRule { kRelative, kLiteral };
// kDisplacement [R, default]: an instance moved when displaced >= move_px since the last frame.
// kField [O]: when it entered another retina cell of a square grid of field_cell_px.
enum class MoveRule { kDisplacement, kField };
enum class PairUpdate { kBestInstance, kEveryInstance };

struct EventWeights {
  double appearance = 0.01;             // w^A
  double movement = 0.1;                // w^M
  double instance_similarity = 0.9;     // w_i^S
  double instance_disconnection = 1.0;  // w_i^D
  double pair_similarity = 0.01;        // w_p^S
  double pair_disconnection = 1.0;      // w_p^D
};

struct PairTrackerOptions {
  double salient_px = 40.0;  // d_min below this continues an instance [P]
  int monitor_frames = 10;   // the window of d values [O: 1 s at 10 Hz]
  int min_window = 3;        // values before E^S and E^D are evaluated [R]
  MoveRule move_rule = MoveRule::kDisplacement;
  double move_px = 1.5;        // kDisplacement
  double field_cell_px = 8.0;  // kField
  SimilarityRule similarity_rule = SimilarityRule::kRelative;
  double similarity_fraction = 0.2;  // the paper's 0.2
  double relative_floor_px = 5.0;
  double literal_floor_px = 0.5;
  double disconnect_fraction = 0.5;
  double disconnect_px = 4.0;
  EventWeights weights;
  StrengthRule strength_rule = StrengthRule::kIncrement;
  PairUpdate pair_update = PairUpdate::kBestInstance;
  bool clamp_strengths = true;   // [R] S^i and S^p in [0, 1]
  std::string validate() const;  // "" or a message naming the field
};

// An unordered feature pair, stored with first < second.
using PairKey = std::pair<FeatureId, FeatureId>;
PairKey pair_key(const FeatureId& a, const FeatureId& b);

// S^p per pair abstraction: the pairs' memory.
class PairMemory {
 public:
  // S^p of `key`; 0 for a pair never seen.
  double strength(const PairKey& key) const;
  bool contains(const PairKey& key) const { return s_p_.count(key) > 0; }
  void set(const PairKey& key, double s_p) { s_p_[key] = s_p; }
  int size() const { return static_cast<int>(s_p_.size()); }
  const std::map<PairKey, double>& pairs() const { return s_p_; }

  // [{"a": [kind, field], "b": [kind, field], "s_p": x}, ...] (x exact, core/exact_json.h), and
  // back (a failed check on a document of another shape or with a pair twice).
  nlohmann::json to_json() const;
  static PairMemory from_json(const nlohmann::json& j);

 private:
  std::map<PairKey, double> s_p_;
};

struct Instance {
  int id = -1;
  FeatureId feature;
  Eigen::Vector2d retina_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d previous_px = Eigen::Vector2d::Zero();  // last frame's (= retina_px if new)
  int frames = 1;      // consecutive frames seen, this one included
  bool moved = false;  // this frame, by move_rule
  bool salient() const { return frames >= 2; }
};

struct Events {
  bool appearance = false;
  bool movement = false;
  bool similarity = false;
  bool disconnection = false;
};

struct PairInstance {
  int a = -1, b = -1;  // instance ids, a < b
  PairKey key;         // the abstraction
  double distance_px = 0.0;
  std::deque<double> window;  // the last monitor_frames distances, newest last
  Events events;              // this frame's
  double s_i = 0.0;
  double s_p = 0.0;  // the abstraction's, after this frame's update
  double confidence() const { return s_p * s_i; }
  int frames = 0;  // frames this pair instance has lived, this one included
};

// What the retina holds after a frame.
struct TrackedFrame {
  std::vector<Instance> instances;  // current, by id
  std::vector<PairInstance> pairs;  // live pair instances, by (a, b)
};

class PairTracker {
 public:
  // Options that fail validate() are a failed check (core::InternalError).
  explicit PairTracker(PairTrackerOptions options = {});

  // One valid frame: track instances, update pair instances, events and strengths. With `learn`
  // the memory's S^p is updated (a new pair stored at 0 first); without, it is read only. A
  // non-finite position is a failed check.
  const TrackedFrame& step(const std::vector<DetectedFeature>& frame, PairMemory& memory,
                           bool learn);
  // An invalid frame (the eyes moved): every instance and pair instance is forgotten.
  void reset();
  // The same, numbering new instances from `next_instance_id` on: a tracker rebuilt from a
  // checkpoint gives the ids the saved one would have (reset() keeps counting).
  void reset(int next_instance_id);
  int next_instance_id() const { return next_instance_id_; }

  const TrackedFrame& current() const { return current_; }
  const PairTrackerOptions& options() const { return options_; }

 private:
  std::vector<Instance> track(const std::vector<DetectedFeature>& frame);
  bool moved(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const;
  Events events(const PairInstance& p, bool both_moved) const;
  // S^i of `p` from its events; returns its S^p delta (eq. 2b).
  double update_instance(PairInstance& p) const;
  // Each abstraction's S^p changed once by its instances' deltas (pair_update).
  void update_pairs(std::vector<PairInstance>& pairs, const std::vector<double>& deltas,
                    PairMemory& memory) const;

  PairTrackerOptions options_;
  TrackedFrame current_;
  int next_instance_id_ = 0;
};

}  // namespace ontogeny::learning::proto_objects
