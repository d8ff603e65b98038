#include "learning/proto_objects/proto_object_memory.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "core/exact_json.h"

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

nlohmann::json feature_json(const FeatureId& f) {
  return nlohmann::json::array({static_cast<int>(f.kind), f.field});
}

nlohmann::json features_json(const std::vector<FeatureId>& fs) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& f : fs) out.push_back(feature_json(f));
  return out;
}

FeatureId feature_from_json(const nlohmann::json& j) {
  ONTOGENY_CHECK(j.is_array() && j.size() == 2 && j[0].is_number_integer() &&
                     j[1].is_number_integer() && j[0].get<int>() >= 0 &&
                     j[0].get<int>() < kFeatureKinds,
                 "ProtoObjectMemory: a feature must be [kind, field], got {}", j.dump());
  return {static_cast<FeatureKind>(j[0].get<int>()), j[1].get<int>()};
}

// `j[key]`, checked to be there.
const nlohmann::json& member(const nlohmann::json& j, const char* key) {
  ONTOGENY_CHECK(j.is_object() && j.contains(key), "ProtoObjectMemory: no '{}' in {}", key,
                 j.dump().substr(0, 200));
  return j[key];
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
      edges.push_back(nlohmann::json::array({feature_json(a), feature_json(b)}));
    }
    nlohmann::json triggers = nlohmann::json::object();
    for (const auto& [stage, n] : po.triggers_per_stage) triggers[std::to_string(stage)] = n;
    list.push_back({{"id", po.id},
                    {"features", features_json(po.features)},
                    {"edges", edges},
                    {"created_stage", po.created_stage},
                    {"created_in", po.created_in == Session::kHandRegard ? "hand" : "object"},
                    {"created_time_s", core::exact_number(po.created_time_s)},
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

ProtoObjectMemory ProtoObjectMemory::from_json(const nlohmann::json& j) {
  // A member of the wrong type (nlohmann's type_error) or a stage that is not a number is a
  // document of another shape too.
  try {
    return read_memory(j);
  } catch (const nlohmann::json::exception& e) {
    ONTOGENY_CHECK(false, "ProtoObjectMemory::from_json: {}", e.what());
  } catch (const std::logic_error& e) {
    if (dynamic_cast<const core::InternalError*>(&e)) throw;
    ONTOGENY_CHECK(false, "ProtoObjectMemory::from_json: {}", e.what());
  }
  return ProtoObjectMemory();  // not reached
}

ProtoObjectMemory ProtoObjectMemory::read_memory(const nlohmann::json& j) {
  const nlohmann::json& o = member(j, "options");
  ProtoObjectOptions options;
  options.observed_weight = member(o, "observed_weight").get<double>();
  options.trigger_threshold = member(o, "trigger_threshold").get<double>();
  options.stable_frames = member(o, "stable_frames").get<int>();
  options.grow_on_supergraph = member(o, "grow_on_supergraph").get<bool>();
  ProtoObjectMemory memory(options);
  for (const auto& e : member(j, "proto_objects")) {
    ProtoObject po;
    po.id = member(e, "id").get<int>();
    ONTOGENY_CHECK(po.id == memory.size(), "ProtoObjectMemory: id {} where {} was expected", po.id,
                   memory.size());
    for (const auto& f : member(e, "features")) po.features.push_back(feature_from_json(f));
    for (const auto& p : member(e, "edges")) {
      ONTOGENY_CHECK(p.is_array() && p.size() == 2, "ProtoObjectMemory: an edge is {}", p.dump());
      po.edges.push_back(pair_key(feature_from_json(p[0]), feature_from_json(p[1])));
    }
    ONTOGENY_CHECK(
        ascending_unique(po.features) && std::is_sorted(po.edges.begin(), po.edges.end()),
        "ProtoObjectMemory: proto-object {}'s features or edges are not sorted", po.id);
    po.created_stage = member(e, "created_stage").get<int>();
    const std::string created_in = member(e, "created_in").get<std::string>();
    ONTOGENY_CHECK(created_in == "hand" || created_in == "object",
                   "ProtoObjectMemory: created_in '{}', expected 'hand' or 'object'", created_in);
    po.created_in = created_in == "hand" ? Session::kHandRegard : Session::kObject;
    po.created_time_s = core::exact_double(member(e, "created_time_s"));
    for (const auto& [stage, n] : member(e, "triggers_per_stage").items()) {
      po.triggers_per_stage[std::stoi(stage)] = n.get<int>();
    }
    po.hand_associations = member(e, "hand_associations").get<int>();
    po.object_associations = member(e, "object_associations").get<int>();
    po.label = member(e, "label").get<std::string>();
    memory.pos_.push_back(std::move(po));
  }
  return memory;
}

}  // namespace ontogeny::learning::proto_objects
