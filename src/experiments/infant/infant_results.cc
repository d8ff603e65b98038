#include "experiments/infant/infant_results.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include "core/stats.h"
#include "experiments/grasping/grasping_results.h"
#include "report/report.h"

// The rows as JSON, field by field, for the checkpoint (CBOR keeps NaN, so every value returns
// exactly).
namespace ontogeny::experiments::reaching {
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(MovementRecord, stage, left, kind, request, target_error_m,
                                   steps, new_k, hand_fixated, new_v, sight_miss_m,
                                   fixation_truth_px, k_pop, v_pop)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(RequestRecord, stage, toy, left, kind, toy_centred, toy_fixated,
                                   within_reach, carried_out, corrections, touched, success,
                                   error_m, hand_error_m, estimate_error_m, links_near,
                                   nearest_link_deg, correction_stop, toy_x_m, toy_y_m, toy_z_m)
}  // namespace ontogeny::experiments::reaching

namespace ontogeny::experiments::infant {
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(PoEvent, stage, phase, time_s, session_toy, po, created,
                                   features, label, hand_associated)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(StudyRequest, phase, po, reach, grasped, held, closure_percent)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(GraspRow, stage, phase, toy, po, held, closure_percent)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(TrialRecord, stage, toy, trial, close, hand_distance_m, fixated,
                                   features_seen, features_known, strongest_pair, graphs,
                                   candidates, guess, runner_up, runner_up_label, ambiguous,
                                   certainty, reached, held, closure_percent, answer, answer_label,
                                   how, success)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(StageRecord, stage, hand_regard_s, learning_frames, valid_frames,
                                   hand_in_view_frames, hand_recognised_frames, k_left, k_right,
                                   v_left, v_right, features_sum, features_graphs, seconds,
                                   saccade_fixations, saccade_saturated, saccade_targets,
                                   saccade_within_two)

const char* phase_name(Phase p) {
  return p == Phase::kHandRegard ? "hand_regard" : p == Phase::kObjects ? "objects" : "tests";
}

nlohmann::json InfantResults::to_json() const {
  return {{"movements", movements}, {"reaching_rows", reaching_rows},
          {"requests", requests},   {"po_events", po_events},
          {"grasps", grasps},       {"trials", trials},
          {"stages", stages},       {"transitions", transitions}};
}

void InfantResults::restore(const nlohmann::json& j) {
  j.at("movements").get_to(movements);
  j.at("reaching_rows").get_to(reaching_rows);
  j.at("requests").get_to(requests);
  j.at("po_events").get_to(po_events);
  j.at("grasps").get_to(grasps);
  j.at("trials").get_to(trials);
  j.at("stages").get_to(stages);
  transitions = j.at("transitions").get<std::vector<nlohmann::json>>();
}

namespace {

constexpr int kStages = 10;

// One value per stage 1..10 (null where `value` gives nullopt).
template <class F>
nlohmann::json per_stage(F value) {
  nlohmann::json out = nlohmann::json::array();
  for (int s = 1; s <= kStages; ++s) out.push_back(number_or_null(value(s)));
  return out;
}

std::optional<double> share(int part, int whole) {
  if (whole <= 0) return std::nullopt;
  return static_cast<double>(part) / whole;
}

}  // namespace

const StageRecord* InfantResults::stage(int s) const {
  for (const StageRecord& r : stages) {
    if (r.stage == s) return &r;
  }
  return nullptr;
}

template <class Pred>
int InfantResults::count_trials(int s, Pred pred) const {
  int n = 0;
  for (const TrialRecord& t : trials) n += t.stage == s && pred(t) ? 1 : 0;
  return n;
}

std::optional<double> InfantResults::hand_recognised(int s) const {
  const StageRecord* r = stage(s);
  if (r == nullptr) return std::nullopt;
  return share(r->hand_recognised_frames, r->hand_in_view_frames);
}

InfantResults::RequestCounts InfantResults::request_counts(int s) const {
  RequestCounts c;
  std::set<int> asking;
  for (const StudyRequest& q : requests) {
    if (q.reach.stage != s) continue;
    asking.insert(q.po);
    ++c.requests;
    c.carried_out += q.reach.carried_out ? 1 : 0;
    c.reached += q.reach.success ? 1 : 0;
    c.held += q.held ? 1 : 0;
  }
  c.asking = static_cast<int>(asking.size());
  return c;
}

std::vector<double> InfantResults::closures(int toy) const {
  std::vector<double> out;
  for (const GraspRow& g : grasps) {
    if (g.toy == toy && g.held) out.push_back(g.closure_percent);
  }
  return out;
}

// A trial's failure cause (Fig. 12): nothing recognised or a confident answer wrong is the
// vision's; a wrong educated guess the guess's; a wrong answer after a grasp the grasp's.
std::string failure_cause(const TrialRecord& t) {
  if (t.success) return "";
  if (t.how == "guess") return "guess";
  if (t.how == "grasp") return "grasp";
  return "vision";
}

nlohmann::json InfantResults::summary() const {
  nlohmann::json j;
  j["toys"] = toys;
  j["stages_completed"] = static_cast<int>(stages.size());
  j["hand_recognised_per_stage"] = per_stage([&](int s) { return hand_recognised(s); });
  j["hand_in_view_share_per_stage"] = per_stage([&](int s) -> std::optional<double> {
    const StageRecord* r = stage(s);
    return r ? share(r->hand_in_view_frames, r->learning_frames) : std::nullopt;
  });
  j["reach_requests_per_stage"] = per_stage([&](int s) -> std::optional<double> {
    return stage(s) ? std::optional<double>(request_counts(s).requests) : std::nullopt;
  });
  j["reaches_carried_out_per_stage"] = per_stage([&](int s) -> std::optional<double> {
    return stage(s) ? std::optional<double>(request_counts(s).carried_out) : std::nullopt;
  });
  // Fig. 8's successes are reaches that got to the toy, as `reaching` scores them (touched, or
  // the hand within reach.success_m): "the success of each request does not depend only on the
  // precision to reach towards a target, but also on whether the request is ignored". Whether
  // the grasp that followed held is its own measure.
  j["reach_success_per_stage"] = per_stage([&](int s) {
    const RequestCounts c = request_counts(s);
    return share(c.reached, c.carried_out);
  });
  j["reach_held_per_stage"] = per_stage([&](int s) {
    const RequestCounts c = request_counts(s);
    return share(c.held, c.carried_out);
  });
  // Fig. 8's target pools the later stages (>= 0.9 of the reaches at 7-10 succeed).
  RequestCounts late;
  for (int s = 7; s <= 10; ++s) {
    const RequestCounts c = request_counts(s);
    late.requests += c.requests;
    late.carried_out += c.carried_out;
    late.reached += c.reached;
    late.held += c.held;
  }
  j["reaches_carried_out_stages_7_to_10"] = late.carried_out;
  j["reach_success_stages_7_to_10"] = number_or_null(share(late.reached, late.carried_out));
  j["reach_held_stages_7_to_10"] = number_or_null(share(late.held, late.carried_out));
  // The paper's "every time iCub requests a reach ... it is found to be successful": per request.
  j["reach_success_per_request_stages_7_to_10"] =
      number_or_null(share(late.reached, late.requests));
  j["features_per_graph_per_stage"] = per_stage([&](int s) -> std::optional<double> {
    const StageRecord* r = stage(s);
    if (r == nullptr || r->features_graphs == 0) return std::nullopt;
    return static_cast<double>(r->features_sum) / r->features_graphs;
  });
  add_requests_per_proto_object(j);
  add_recognition(j);
  add_proto_objects(j);
  add_body(j);
  // The saccade phase's test: the share of its targets fixated within two saccades.
  const auto saccade_rate = [&](int s) -> std::optional<double> {
    const StageRecord* r = stage(s);
    if (!r || r->saccade_targets == 0) return std::nullopt;
    return static_cast<double>(r->saccade_within_two) / r->saccade_targets;
  };
  j["saccade_fixation_rate_per_stage"] = per_stage(saccade_rate);
  j["saccade_fixations_per_stage"] = per_stage([&](int s) -> std::optional<double> {
    const StageRecord* r = stage(s);
    if (!r || r->saccade_targets == 0) return std::nullopt;
    return r->saccade_fixations;
  });
  const std::optional<double> final_rate =
      stages.empty() ? std::nullopt : saccade_rate(stages.back().stage);
  j["saccade_fixation_rate_final"] = final_rate ? nlohmann::json(*final_rate) : nullptr;
  j["stage_transitions"] = transitions;
  return j;
}

void InfantResults::add_recognition(nlohmann::json& j) const {
  auto rate = [&](auto pred) {
    return per_stage([&, pred](int s) {
      return share(count_trials(s, pred), count_trials(s, [](const TrialRecord&) { return true; }));
    });
  };
  j["recognition_success_per_stage"] = rate([](const TrialRecord& t) { return t.success; });
  j["recognition_certainty_per_stage"] =
      rate([](const TrialRecord& t) { return t.how == "visual" || t.how == "grasp"; });
  j["ambiguous_share_per_stage"] = rate([](const TrialRecord& t) { return t.ambiguous; });
  for (const char* how : {"visual", "guess", "grasp"}) {
    const std::string h = how;
    j[fmt::format("recognition_success_{}_per_stage", h)] = per_stage([&](int s) {
      return stage(s) ? std::optional<double>(count_trials(
                            s, [&](const TrialRecord& t) { return t.success && t.how == h; }))
                      : std::nullopt;
    });
  }
  j["grasp_resolved_per_stage"] = j["recognition_success_grasp_per_stage"];
  nlohmann::json failures;
  for (const char* cause : {"vision", "guess", "grasp"}) {
    const std::string c = cause;
    failures[c] = per_stage([&](int s) {
      return stage(s) ? std::optional<double>(count_trials(
                            s, [&](const TrialRecord& t) { return failure_cause(t) == c; }))
                      : std::nullopt;
    });
  }
  j["recognition_failures_per_stage"] = failures;
  int successes = 0;
  for (const TrialRecord& t : trials) successes += t.success ? 1 : 0;
  j["recognition_trials"] = static_cast<int>(trials.size());
  j["recognition_success_total"] =
      number_or_null(share(successes, static_cast<int>(trials.size())));
}

// Spec §7 (O4d): more proto-objects later ask for more reaches, so requests may rise while each
// proto-object asks less; the requests per proto-object that asked tell the two apart.
void InfantResults::add_requests_per_proto_object(nlohmann::json& j) const {
  j["reach_asking_proto_objects_per_stage"] = per_stage([&](int s) -> std::optional<double> {
    return stage(s) ? std::optional<double>(request_counts(s).asking) : std::nullopt;
  });
  j["reach_requests_per_asking_proto_object_per_stage"] = per_stage([&](int s) {
    const RequestCounts c = request_counts(s);
    return share(c.requests, c.asking);
  });
  auto pooled = [&](int first, int last) {
    RequestCounts sum;
    for (int s = first; s <= last; ++s) {
      if (stage(s) == nullptr) return std::optional<double>();
      const RequestCounts c = request_counts(s);
      sum.requests += c.requests;
      sum.asking += c.asking;
    }
    return share(sum.requests, sum.asking);
  };
  j["reach_requests_per_asking_proto_object_stages_2_to_4"] = number_or_null(pooled(2, 4));
  j["reach_requests_per_asking_proto_object_stages_8_to_10"] = number_or_null(pooled(8, 10));
}

void InfantResults::add_proto_objects(nlohmann::json& j) const {
  std::vector<std::string> labels = toys;
  labels.insert(labels.end(), {"hand", "background"});
  nlohmann::json created;
  for (const std::string& label : labels) {
    created[label] = per_stage([&](int s) -> std::optional<double> {
      if (!stage(s)) return std::nullopt;
      int n = 0;
      for (const PoEvent& e : po_events) n += e.stage == s && e.created && e.label == label;
      return n;
    });
  }
  j["new_proto_objects_per_stage"] = created;
  int total = 0;
  for (const PoEvent& e : po_events) total += e.created ? 1 : 0;
  j["proto_objects_total"] = total;
}

void InfantResults::add_body(nlohmann::json& j) const {
  for (int t = 0; t < static_cast<int>(toys.size()); ++t) {
    const std::vector<double> c = closures(t);
    j["closure_percent_" + toys[t]] = number_or_null(core::mean(c));
    j["closure_sd_" + toys[t]] = number_or_null(core::sample_standard_deviation(c));
    j["grasps_held_" + toys[t]] = static_cast<int>(c.size());
  }
  j["left_k_fields_per_stage"] = per_stage([&](int s) -> std::optional<double> {
    return stage(s) ? std::optional<double>(stage(s)->k_left) : std::nullopt;
  });
  j["right_k_fields_per_stage"] = per_stage([&](int s) -> std::optional<double> {
    return stage(s) ? std::optional<double>(stage(s)->k_right) : std::nullopt;
  });
}

std::vector<TableFile> InfantResults::tables() const {
  core::SeriesTable st({"stage", "hand_regard_s", "learning_frames", "valid_frames",
                        "hand_in_view_frames", "hand_recognised_frames", "k_left", "k_right",
                        "v_left", "v_right", "features_sum", "features_graphs", "seconds",
                        "saccade_fixations", "saccade_saturated", "saccade_targets",
                        "saccade_within_two"});
  for (const StageRecord& r : stages) {
    st.add_row({double(r.stage), r.hand_regard_s, double(r.learning_frames), double(r.valid_frames),
                double(r.hand_in_view_frames), double(r.hand_recognised_frames), double(r.k_left),
                double(r.k_right), double(r.v_left), double(r.v_right), double(r.features_sum),
                double(r.features_graphs), r.seconds, double(r.saccade_fixations),
                double(r.saccade_saturated), double(r.saccade_targets),
                double(r.saccade_within_two)});
  }
  // Labels as numbers: a toy's index, -1 the hand, -2 the background.
  auto label_code = [&](const std::string& label) {
    for (std::size_t t = 0; t < toys.size(); ++t) {
      if (toys[t] == label) return double(t);
    }
    return label == "hand" ? -1.0 : -2.0;
  };
  core::SeriesTable pe({"stage", "phase", "time_s", "session_toy", "po", "created", "features",
                        "label", "hand_associated"});
  for (const PoEvent& e : po_events) {
    pe.add_row({double(e.stage), double(e.phase), e.time_s, double(e.session_toy), double(e.po),
                double(e.created), double(e.features), label_code(e.label),
                double(e.hand_associated)});
  }
  core::SeriesTable rq({"stage",
                        "phase",
                        "po",
                        "toy",
                        "left",
                        "kind",
                        "toy_fixated",
                        "links_near",
                        "nearest_link_deg",
                        "within_reach",
                        "carried_out",
                        "corrections",
                        "correction_stop",
                        "touched",
                        "grasped",
                        "held",
                        "closure_percent",
                        "error_m",
                        "toy_x_m",
                        "toy_y_m",
                        "toy_z_m"});
  for (const StudyRequest& q : requests) {
    rq.add_row({double(q.reach.stage),
                double(q.phase),
                double(q.po),
                double(q.reach.toy),
                double(q.reach.left),
                double(q.reach.kind),
                double(q.reach.toy_fixated),
                double(q.reach.links_near),
                q.reach.nearest_link_deg,
                double(q.reach.within_reach),
                double(q.reach.carried_out),
                double(q.reach.corrections),
                double(q.reach.correction_stop),
                double(q.reach.touched),
                double(q.grasped),
                double(q.held),
                q.closure_percent,
                q.reach.error_m,
                q.reach.toy_x_m,
                q.reach.toy_y_m,
                q.reach.toy_z_m});
  }
  core::SeriesTable gr({"stage", "phase", "toy", "po", "held", "closure_percent"});
  for (const GraspRow& g : grasps) {
    gr.add_row({double(g.stage), double(g.phase), double(g.toy), double(g.po), double(g.held),
                g.closure_percent});
  }
  // How, as a number: 0 none, 1 visual, 2 guess, 3 grasp.
  auto how_code = [](const std::string& h) {
    return h == "visual" ? 1.0 : h == "guess" ? 2.0 : h == "grasp" ? 3.0 : 0.0;
  };
  core::SeriesTable tr(
      {"stage",        "toy",           "trial",          "close",           "hand_distance_m",
       "fixated",      "features_seen", "features_known", "strongest_pair",  "graphs",
       "candidates",   "guess",         "runner_up",      "runner_up_label", "ambiguous",
       "certainty",    "reached",       "held",           "closure_percent", "answer",
       "answer_label", "how",           "success"});
  for (const TrialRecord& t : trials) {
    tr.add_row({double(t.stage),
                double(t.toy),
                double(t.trial),
                double(t.close),
                t.hand_distance_m,
                double(t.fixated),
                double(t.features_seen),
                double(t.features_known),
                t.strongest_pair,
                double(t.graphs),
                double(t.candidates),
                double(t.guess),
                double(t.runner_up),
                t.runner_up_label.empty() ? std::nan("") : label_code(t.runner_up_label),
                double(t.ambiguous),
                t.certainty,
                double(t.reached),
                double(t.held),
                t.closure_percent,
                double(t.answer),
                t.answer_label.empty() ? std::nan("") : label_code(t.answer_label),
                how_code(t.how),
                double(t.success)});
  }
  return {{"stages.csv", st},
          {"po_events.csv", pe},
          {"reach_requests.csv", rq},
          {"grasps.csv", gr},
          {"recognition_trials.csv", tr}};
}

std::vector<JsonFile> InfantResults::documents() const { return {{"memory.json", memory}}; }

std::string InfantResults::report_title() const {
  return "infant: paper 000's whole study (ten stages under LCAS)";
}

std::string InfantResults::caption() const {
  if (stages.empty()) return "stage 1";
  const StageRecord& r = stages.back();
  return fmt::format("stage {} done\nK left {} right {}\ntrials {}", r.stage, r.k_left, r.k_right,
                     trials.size());
}

}  // namespace ontogeny::experiments::infant
