#include "learning/proto_objects/pair_tracker.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "core/check.h"
#include "core/exact_json.h"

namespace ontogeny::learning::proto_objects {
namespace {

bool positive(double x) { return x > 0.0 && std::isfinite(x); }
bool non_negative(double x) { return x >= 0.0 && std::isfinite(x); }

double clamp_if(bool clamp, double x) { return clamp ? std::clamp(x, 0.0, 1.0) : x; }

nlohmann::json feature_json(const FeatureId& f) {
  return nlohmann::json::array({static_cast<int>(f.kind), f.field});
}

FeatureId feature_from_json(const nlohmann::json& j) {
  ONTOGENY_CHECK(
      j.is_array() && j.size() == 2 && j[0].is_number_integer() && j[1].is_number_integer(),
      "PairMemory: a feature must be [kind, field], got {}", j.dump());
  const int kind = j[0].get<int>();
  ONTOGENY_CHECK(kind >= 0 && kind < kFeatureKinds, "PairMemory: feature kind {}", kind);
  return {static_cast<FeatureKind>(kind), j[1].get<int>()};
}

// Mean and population standard deviation of the window.
std::pair<double, double> mean_and_sd(const std::deque<double>& w) {
  double sum = 0.0;
  for (double d : w) sum += d;
  const double mean = sum / static_cast<double>(w.size());
  double squares = 0.0;
  for (double d : w) squares += (d - mean) * (d - mean);
  return {mean, std::sqrt(squares / static_cast<double>(w.size()))};
}

}  // namespace

std::string PairTrackerOptions::validate() const {
  if (!positive(salient_px)) return fmt::format("PairTrackerOptions: salient_px {}", salient_px);
  if (monitor_frames < 1) return "PairTrackerOptions: monitor_frames must be >= 1";
  if (min_window < 1 || min_window > monitor_frames) {
    return fmt::format("PairTrackerOptions: min_window must be in 1..monitor_frames ({}), got {}",
                       monitor_frames, min_window);
  }
  if (!non_negative(move_px)) return fmt::format("PairTrackerOptions: move_px {}", move_px);
  if (!positive(field_cell_px)) {
    return fmt::format("PairTrackerOptions: field_cell_px {}", field_cell_px);
  }
  if (!positive(similarity_fraction) || !non_negative(relative_floor_px) ||
      !non_negative(literal_floor_px)) {
    return "PairTrackerOptions: similarity_fraction must be > 0 and the floors >= 0";
  }
  if (!non_negative(disconnect_fraction) || !non_negative(disconnect_px)) {
    return "PairTrackerOptions: disconnect_fraction and disconnect_px must be >= 0";
  }
  const EventWeights& w = weights;
  for (double x : {w.appearance, w.movement, w.instance_similarity, w.instance_disconnection,
                   w.pair_similarity, w.pair_disconnection}) {
    if (!non_negative(x)) return fmt::format("PairTrackerOptions: a weight is {}", x);
  }
  return "";
}

PairKey pair_key(const FeatureId& a, const FeatureId& b) {
  return a < b ? PairKey{a, b} : PairKey{b, a};
}

double PairMemory::strength(const PairKey& key) const {
  const auto it = s_p_.find(key);
  return it == s_p_.end() ? 0.0 : it->second;
}

nlohmann::json PairMemory::to_json() const {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [key, s_p] : s_p_) {
    out.push_back({{"a", feature_json(key.first)},
                   {"b", feature_json(key.second)},
                   {"s_p", core::exact_number(s_p)}});
  }
  return out;
}

PairMemory PairMemory::from_json(const nlohmann::json& j) {
  ONTOGENY_CHECK(j.is_array(), "PairMemory: expected an array, got {}", j.type_name());
  PairMemory m;
  for (const auto& e : j) {
    ONTOGENY_CHECK(e.is_object() && e.contains("a") && e.contains("b") && e.contains("s_p"),
                   "PairMemory: an entry must be {{a, b, s_p}}, got {}", e.dump());
    const PairKey key = pair_key(feature_from_json(e["a"]), feature_from_json(e["b"]));
    ONTOGENY_CHECK(!m.contains(key), "PairMemory: a pair twice in {}", e.dump());
    m.set(key, core::exact_double(e["s_p"]));
  }
  return m;
}

PairTracker::PairTracker(PairTrackerOptions options) : options_(options) {
  const std::string problem = options_.validate();
  ONTOGENY_CHECK(problem.empty(), "{}", problem);
}

void PairTracker::reset() { current_ = {}; }

void PairTracker::reset(int next_instance_id) {
  ONTOGENY_CHECK(next_instance_id >= 0, "PairTracker::reset: next instance id {}",
                 next_instance_id);
  reset();
  next_instance_id_ = next_instance_id;
}

bool PairTracker::moved(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const {
  if (options_.move_rule == MoveRule::kDisplacement) return (to - from).norm() >= options_.move_px;
  const Eigen::Vector2d a = (from / options_.field_cell_px).array().floor();
  const Eigen::Vector2d b = (to / options_.field_cell_px).array().floor();
  return a != b;
}

std::vector<Instance> PairTracker::track(const std::vector<DetectedFeature>& frame) {
  // Every (previous instance, detection) of one feature closer than salient_px, nearest first.
  const auto& previous = current_.instances;
  std::vector<std::tuple<double, std::size_t, std::size_t>> candidates;
  for (std::size_t i = 0; i < previous.size(); ++i) {
    for (std::size_t j = 0; j < frame.size(); ++j) {
      if (previous[i].feature != frame[j].feature) continue;
      const double d = (previous[i].retina_px - frame[j].retina_px).norm();
      if (d < options_.salient_px) candidates.emplace_back(d, i, j);
    }
  }
  std::sort(candidates.begin(), candidates.end());

  // Greedy: each instance and each detection taken once.
  std::vector<int> continues(frame.size(), -1);
  std::vector<bool> taken(previous.size(), false);
  for (const auto& [d, i, j] : candidates) {
    if (taken[i] || continues[j] >= 0) continue;
    taken[i] = true;
    continues[j] = static_cast<int>(i);
  }

  std::vector<Instance> out;
  for (std::size_t j = 0; j < frame.size(); ++j) {
    Instance n;
    n.feature = frame[j].feature;
    n.retina_px = frame[j].retina_px;
    if (continues[j] >= 0) {
      const Instance& p = previous[static_cast<std::size_t>(continues[j])];
      n.id = p.id;
      n.previous_px = p.retina_px;
      n.frames = p.frames + 1;
      n.moved = moved(p.retina_px, n.retina_px);
    } else {
      n.id = next_instance_id_++;
      n.previous_px = n.retina_px;
    }
    out.push_back(n);
  }
  std::sort(out.begin(), out.end(),
            [](const Instance& x, const Instance& y) { return x.id < y.id; });
  return out;
}

Events PairTracker::events(const PairInstance& p, bool both_moved) const {
  Events e;
  e.appearance = true;
  e.movement = both_moved;
  if (static_cast<int>(p.window.size()) < options_.min_window) return e;
  const auto [mean, sd] = mean_and_sd(p.window);
  const double deviation = std::abs(p.distance_px - mean);
  e.disconnection =
      deviation > std::max(options_.disconnect_fraction * mean, options_.disconnect_px);
  const double scale = options_.similarity_rule == SimilarityRule::kRelative
                           ? std::max(mean, options_.relative_floor_px)
                           : std::max(sd, options_.literal_floor_px);
  const bool reliable = deviation < options_.similarity_fraction * scale;
  e.similarity = e.movement && reliable && !e.disconnection;
  return e;
}

double PairTracker::update_instance(PairInstance& p) const {
  const EventWeights& w = options_.weights;
  const Events& e = p.events;
  const double instance_delta = w.appearance * e.appearance + w.movement * e.movement +
                                w.instance_similarity * e.similarity -
                                w.instance_disconnection * e.disconnection;
  const bool increment = options_.strength_rule == StrengthRule::kIncrement;
  p.s_i = clamp_if(options_.clamp_strengths, (increment ? p.s_i : 0.0) + instance_delta);
  return w.pair_similarity * e.similarity - w.pair_disconnection * e.disconnection;
}

void PairTracker::update_pairs(std::vector<PairInstance>& pairs, const std::vector<double>& deltas,
                               PairMemory& memory) const {
  // The deltas each abstraction gets this frame, in pair order.
  std::map<PairKey, std::vector<double>> by_key;
  for (std::size_t i = 0; i < pairs.size(); ++i) by_key[pairs[i].key].push_back(deltas[i]);
  const bool increment = options_.strength_rule == StrengthRule::kIncrement;
  const bool clamp = options_.clamp_strengths;
  for (const auto& [key, ds] : by_key) {
    double s_p = memory.strength(key);
    if (options_.pair_update == PairUpdate::kBestInstance) {
      s_p = clamp_if(clamp, (increment ? s_p : 0.0) + *std::max_element(ds.begin(), ds.end()));
    } else {
      for (std::size_t k = 0; k < ds.size(); ++k) {
        s_p = clamp_if(clamp, (increment || k > 0 ? s_p : 0.0) + ds[k]);
      }
    }
    memory.set(key, s_p);
  }
}

const TrackedFrame& PairTracker::step(const std::vector<DetectedFeature>& frame, PairMemory& memory,
                                      bool learn) {
  for (const auto& f : frame) {
    ONTOGENY_CHECK(f.retina_px.allFinite(), "PairTracker::step: a retina position is not finite");
  }
  std::vector<Instance> instances = track(frame);

  // Pair instances of the last frame, by their instance ids, to continue.
  std::map<std::pair<int, int>, PairInstance> previous;
  for (auto& p : current_.pairs) previous[{p.a, p.b}] = std::move(p);

  TrackedFrame next;
  std::vector<double> deltas;  // per pair instance, its S^p delta
  for (std::size_t i = 0; i < instances.size(); ++i) {
    const Instance& x = instances[i];
    if (!x.salient()) continue;
    for (std::size_t j = i + 1; j < instances.size(); ++j) {
      const Instance& y = instances[j];
      if (!y.salient() || x.feature == y.feature) continue;
      PairInstance p;
      const auto it = previous.find({x.id, y.id});
      if (it != previous.end()) {
        p = std::move(it->second);
      } else {
        p.a = x.id;
        p.b = y.id;
        p.key = pair_key(x.feature, y.feature);
        if (learn && !memory.contains(p.key)) memory.set(p.key, 0.0);  // first sighting: S^p = 0
      }
      ++p.frames;
      p.distance_px = (x.retina_px - y.retina_px).norm();
      p.window.push_back(p.distance_px);
      if (static_cast<int>(p.window.size()) > options_.monitor_frames) p.window.pop_front();
      p.events = events(p, x.moved && y.moved);
      deltas.push_back(update_instance(p));
      next.pairs.push_back(std::move(p));
    }
  }
  if (learn) update_pairs(next.pairs, deltas, memory);
  for (auto& p : next.pairs) p.s_p = memory.strength(p.key);
  next.instances = std::move(instances);
  current_ = std::move(next);
  return current_;
}

}  // namespace ontogeny::learning::proto_objects
