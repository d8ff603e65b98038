#include "learning/proto_objects/proto_object_memory.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/check.h"

namespace ontogeny::learning::proto_objects {
namespace {

bool ascending_unique(const std::vector<FeatureId>& v) {
  return std::adjacent_find(v.begin(), v.end(), std::greater_equal<>()) == v.end();
}

double ratio(int a, int b) { return b == 0 ? 0.0 : static_cast<double>(a) / b; }

// Whether candidate a ranks before b: larger M, then the lower id.
bool ranks_before(const Candidate& a, const Candidate& b) {
  if (a.match.m != b.match.m) return a.match.m > b.match.m;
  return a.po < b.po;
}

nlohmann::json features_json(const std::vector<FeatureId>& fs) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& f : fs) out.push_back({static_cast<int>(f.kind), f.field});
  return out;
}

}  // namespace

GraphMatch match_graphs(const std::vector<FeatureId>& observed,
                        const std::vector<FeatureId>& memory, double observed_weight) {
  ONTOGENY_CHECK(ascending_unique(observed) && ascending_unique(memory),
                 "match_graphs: feature sets must be ascending without repeats");
  std::vector<FeatureId> common;
  std::set_intersection(observed.begin(), observed.end(), memory.begin(), memory.end(),
                        std::back_inserter(common));
  GraphMatch g;
  g.common = static_cast<int>(common.size());
  g.observed = static_cast<int>(observed.size());
  g.memory = static_cast<int>(memory.size());
  g.m_o = ratio(g.common, g.observed);
  g.m_m = ratio(g.common, g.memory);
  g.m = observed_weight * g.m_o + (1.0 - observed_weight) * g.m_m;
  return g;
}

std::string ProtoObjectOptions::validate() const {
  if (!(observed_weight >= 0.0 && observed_weight <= 1.0)) {
    return fmt::format("ProtoObjectOptions: observed_weight must be in [0, 1], got {}",
                       observed_weight);
  }
  if (!(trigger_threshold > 0.0 && trigger_threshold <= 1.0)) {
    return fmt::format("ProtoObjectOptions: trigger_threshold must be in (0, 1], got {}",
                       trigger_threshold);
  }
  if (stable_frames < 1) {
    return fmt::format("ProtoObjectOptions: stable_frames must be >= 1, got {}", stable_frames);
  }
  return "";
}

ProtoObjectMemory::ProtoObjectMemory(ProtoObjectOptions options) : options_(options) {
  const std::string problem = options_.validate();
  ONTOGENY_CHECK(problem.empty(), "{}", problem);
}

const ProtoObject& ProtoObjectMemory::at(int id) const {
  ONTOGENY_CHECK(id >= 0 && id < size(), "ProtoObjectMemory: no proto-object {} (of {})", id,
                 size());
  return pos_[static_cast<std::size_t>(id)];
}

void ProtoObjectMemory::set_label(int id, std::string label) {
  at(id);
  pos_[static_cast<std::size_t>(id)].label = std::move(label);
}

std::optional<Candidate> ProtoObjectMemory::best_match(
    const std::vector<FeatureId>& features) const {
  std::optional<Candidate> best;
  for (const auto& po : pos_) {
    const Candidate c{po.id, match_graphs(features, po.features, options_.observed_weight)};
    if (!best || ranks_before(c, *best)) best = c;
  }
  return best;
}

std::vector<Candidate> ProtoObjectMemory::candidates(const std::vector<FeatureId>& features) const {
  std::vector<Candidate> out;
  for (const auto& po : pos_) {
    const Candidate c{po.id, match_graphs(features, po.features, options_.observed_weight)};
    if (c.match.common > 0) out.push_back(c);
  }
  std::sort(out.begin(), out.end(), ranks_before);
  return out;
}

void ProtoObjectMemory::associate(ProtoObject& po, const LearnContext& context, bool at_hand) {
  ++po.triggers_per_stage[context.stage];
  if (context.session == Session::kHandRegard || at_hand) ++po.hand_associations;
  if (context.session == Session::kObject && !at_hand) ++po.object_associations;
}

int ProtoObjectMemory::create(const ObservedGraph& g, const LearnContext& context) {
  ProtoObject po;
  po.id = size();
  po.features = g.features;
  po.edges = g.edges;
  po.created_stage = context.stage;
  po.created_in = context.session;
  po.created_time_s = context.time_s;
  pos_.push_back(std::move(po));
  return pos_.back().id;
}

std::vector<GraphOutcome> ProtoObjectMemory::learn_frame(const std::vector<ObservedGraph>& graphs,
                                                         const LearnContext& context) {
  // A feature set is stable after stable_frames consecutive frames in which it was observed.
  std::map<std::vector<FeatureId>, int> seen;
  for (const auto& g : graphs) {
    if (seen.count(g.features)) continue;
    const auto it = stable_.find(g.features);
    seen[g.features] = (it == stable_.end() ? 0 : it->second) + 1;
  }
  stable_ = std::move(seen);

  std::vector<GraphOutcome> out;
  for (const auto& g : graphs) {
    GraphOutcome o;
    o.at_hand = context.hand_at && context.hand_at(g.centroid_px);
    const auto best = best_match(g.features);
    if (best) o.best = best->match;
    if (best && best->match.m >= options_.trigger_threshold - kConfidenceTolerance) {
      o.po = best->po;
      o.triggered = true;
    } else if (stable_.at(g.features) >= options_.stable_frames) {
      if (options_.grow_on_supergraph && best && best->match.m_m == 1.0) {
        ProtoObject& po = pos_[static_cast<std::size_t>(best->po)];
        std::vector<FeatureId> merged;
        std::set_union(po.features.begin(), po.features.end(), g.features.begin(), g.features.end(),
                       std::back_inserter(merged));
        po.features = std::move(merged);
        std::vector<PairKey> edges;
        std::set_union(po.edges.begin(), po.edges.end(), g.edges.begin(), g.edges.end(),
                       std::back_inserter(edges));
        po.edges = std::move(edges);
        o.po = po.id;
        o.grown = true;
      } else {
        o.po = create(g, context);
        o.created = true;
      }
    }
    if (o.po >= 0) associate(pos_[static_cast<std::size_t>(o.po)], context, o.at_hand);
    out.push_back(o);
  }
  return out;
}

nlohmann::json ProtoObjectMemory::to_json() const {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& po : pos_) {
    nlohmann::json edges = nlohmann::json::array();
    for (const auto& [a, b] : po.edges) {
      edges.push_back(nlohmann::json::array({features_json({a})[0], features_json({b})[0]}));
    }
    nlohmann::json triggers = nlohmann::json::object();
    for (const auto& [stage, n] : po.triggers_per_stage) triggers[std::to_string(stage)] = n;
    list.push_back({{"id", po.id},
                    {"features", features_json(po.features)},
                    {"edges", edges},
                    {"created_stage", po.created_stage},
                    {"created_in", po.created_in == Session::kHandRegard ? "hand" : "object"},
                    {"created_time_s", po.created_time_s},
                    {"triggers_per_stage", triggers},
                    {"hand_associations", po.hand_associations},
                    {"object_associations", po.object_associations},
                    {"label", po.label}});
  }
  return {{"options",
           {{"observed_weight", options_.observed_weight},
            {"trigger_threshold", options_.trigger_threshold},
            {"stable_frames", options_.stable_frames},
            {"grow_on_supergraph", options_.grow_on_supergraph}}},
          {"proto_objects", list}};
}

}  // namespace ontogeny::learning::proto_objects
