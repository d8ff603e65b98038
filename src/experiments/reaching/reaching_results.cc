#include "experiments/reaching/reaching_results.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>

#include "core/stage_controller.h"
#include "core/stats.h"
#include "report/report.h"

namespace ontogeny::experiments::reaching {
namespace {

// A bar the report leaves out (Chart.js leaves a gap): the stage had nothing to measure.
constexpr double kNoBar = std::numeric_limits<double>::quiet_NaN();

// One value per stage 1-10, null where the stage did not run or `value` has nothing.
nlohmann::json per_stage(const std::function<std::optional<double>(int)>& value) {
  nlohmann::json out = nlohmann::json::array();
  for (int stage = 1; stage <= 10; ++stage) out.push_back(number_or_null(value(stage)));
  return out;
}

std::optional<double> share(int part, int whole) {
  if (whole <= 0) return std::nullopt;
  return static_cast<double>(part) / whole;
}

const StageRecord* stage_record(const ReachingResults& r, int stage) {
  for (const StageRecord& s : r.stages) {
    if (s.stage == stage) return &s;
  }
  return nullptr;
}

// Over hand regard's movements (a request's movement follows whether it could be carried out).
std::optional<double> kind_share(const ReachingResults& r, int stage, int kind) {
  int n = 0, of = 0;
  for (const MovementRecord& m : r.movements) {
    if (m.stage != stage || m.request) continue;
    ++of;
    n += m.kind == kind ? 1 : 0;
  }
  return share(n, of);
}

struct RequestCounts {
  int requests = 0, carried_out = 0, succeeded = 0, fixated = 0, within_reach = 0;
  std::vector<double> errors, hand_errors;
};
RequestCounts request_counts(const ReachingResults& r, int stage) {
  RequestCounts c;
  for (const RequestRecord& q : r.requests) {
    if (q.stage != stage) continue;
    ++c.requests;
    c.fixated += q.toy_fixated ? 1 : 0;
    c.within_reach += q.within_reach ? 1 : 0;
    if (!q.carried_out) continue;
    ++c.carried_out;
    c.succeeded += q.success ? 1 : 0;
    c.errors.push_back(q.error_m);
    c.hand_errors.push_back(q.hand_error_m);
  }
  return c;
}

std::optional<double> hand_fixated_share(const ReachingResults& r, int stage) {
  int n = 0, of = 0;
  for (const MovementRecord& m : r.movements) {
    if (m.stage != stage || m.request) continue;
    ++of;
    n += m.hand_fixated ? 1 : 0;
  }
  return share(n, of);
}

// Of the hand fixations of hand regard, the share whose fixated point is on the hand: its centre
// projects within kOnHandPx of the image centre. The wiggle moves the fingers most, whose middle
// lies about 6 cm from the hand's centre: 50 px at 0.3 m (f = 257 px).
constexpr double kOnHandPx = 50.0;
std::optional<double> on_hand_share(const ReachingResults& r, int stage) {
  int n = 0, of = 0;
  for (const MovementRecord& m : r.movements) {
    if (m.stage != stage || m.request || !m.hand_fixated) continue;
    ++of;
    n += m.fixation_truth_px <= kOnHandPx ? 1 : 0;
  }
  return share(n, of);
}

template <class F>
std::optional<double> from_stage(const ReachingResults& r, int stage, F f) {
  const StageRecord* s = stage_record(r, stage);
  if (!s) return std::nullopt;
  return static_cast<double>(f(*s));
}

}  // namespace

nlohmann::json ReachingResults::summary() const {
  nlohmann::json j;
  j["toys"] = toys;
  j["study_advance"] = settings.advance;
  for (int k = 0; k < kMovementKinds; ++k) {
    const std::string key = k == 0 ? "reflex" : k == 1 ? "elbow_locked" : "visual";
    j[key + "_share_per_stage"] = per_stage([&](int s) { return kind_share(*this, s, k); });
  }
  const auto& table = core::paper000_arm_timeline();
  j["paper_reflex_share_per_stage"] = per_stage([&](int s) {
    return std::optional(table[static_cast<std::size_t>(std::min(s, 7) - 1)].reflex / 100.0);
  });
  j["movements_per_stage"] = per_stage([&](int s) -> std::optional<double> {
    if (!stage_record(*this, s)) return std::nullopt;
    int n = 0;
    for (const MovementRecord& m : movements) n += m.stage == s ? 1 : 0;
    return n;
  });
  // Table II's hand posture: the share of the stage's movements made with the hand closing.
  j["fist_share_per_stage"] = per_stage([&](int s) -> std::optional<double> {
    int n = 0, of = 0;
    for (const MovementRecord& m : movements) {
      if (m.stage != s) continue;
      ++of;
      n += std::isnan(m.fist_percent) ? 0 : 1;
    }
    return share(n, of);
  });
  j["hand_fixated_per_stage"] = per_stage([&](int s) { return hand_fixated_share(*this, s); });
  j["hand_fixation_on_hand_per_stage"] = per_stage([&](int s) { return on_hand_share(*this, s); });
  j["hand_fixation_offset_px_per_stage"] = per_stage([&](int s) {
    std::vector<double> px;
    for (const MovementRecord& m : movements) {
      if (m.stage == s && !m.request && m.hand_fixated) px.push_back(m.fixation_truth_px);
    }
    return core::median(px);
  });
  // Spec O2's reading of issue 16's "final reach error": hand regard's visually elicited
  // movements, from the hand (by the arm's kinematics) to their target in K at the end.
  j["hand_regard_reach_error_m_per_stage"] = per_stage([&](int s) {
    std::vector<double> e;
    for (const MovementRecord& m : movements) {
      if (m.stage == s && !m.request && m.kind == 2) e.push_back(m.target_error_m);
    }
    return core::median(e);
  });
  j["reach_estimate_error_m_per_stage"] = per_stage([&](int s) {
    std::vector<double> e;
    for (const RequestRecord& q : requests) {
      if (q.stage == s && q.within_reach) e.push_back(q.estimate_error_m);
    }
    return core::median(e);
  });
  j["reach_requests_per_stage"] = per_stage([&](int s) -> std::optional<double> {
    if (!stage_record(*this, s)) return std::nullopt;
    return request_counts(*this, s).requests;
  });
  j["toys_fixated_per_stage"] = per_stage([&](int s) -> std::optional<double> {
    if (!stage_record(*this, s)) return std::nullopt;
    return request_counts(*this, s).fixated;
  });
  j["within_reach_per_stage"] = per_stage([&](int s) -> std::optional<double> {
    if (!stage_record(*this, s)) return std::nullopt;
    return request_counts(*this, s).within_reach;
  });
  j["reaches_carried_out_per_stage"] = per_stage([&](int s) -> std::optional<double> {
    if (!stage_record(*this, s)) return std::nullopt;
    return request_counts(*this, s).carried_out;
  });
  j["reach_success_per_stage"] = per_stage([&](int s) {
    const RequestCounts c = request_counts(*this, s);
    return share(c.succeeded, c.carried_out);
  });
  // Fig. 8's target pools the later stages (issue 16: >= 0.9 of the reaches at 7-10 succeed).
  RequestCounts late;
  for (int s = 7; s <= 10; ++s) {
    const RequestCounts c = request_counts(*this, s);
    late.carried_out += c.carried_out;
    late.succeeded += c.succeeded;
  }
  j["reaches_carried_out_stages_7_to_10"] = late.carried_out;
  j["reach_success_stages_7_to_10"] = number_or_null(share(late.succeeded, late.carried_out));
  j["reach_error_m_per_stage"] =
      per_stage([&](int s) { return core::median(request_counts(*this, s).errors); });
  j["reach_hand_error_m_per_stage"] =
      per_stage([&](int s) { return core::median(request_counts(*this, s).hand_errors); });
  j["left_k_fields_per_stage"] =
      per_stage([&](int s) { return from_stage(*this, s, [](auto& x) { return x.k_left; }); });
  j["right_k_fields_per_stage"] =
      per_stage([&](int s) { return from_stage(*this, s, [](auto& x) { return x.k_right; }); });
  j["left_m_fields_per_stage"] =
      per_stage([&](int s) { return from_stage(*this, s, [](auto& x) { return x.m_left; }); });
  j["right_m_fields_per_stage"] =
      per_stage([&](int s) { return from_stage(*this, s, [](auto& x) { return x.m_right; }); });
  j["left_v_fields_per_stage"] =
      per_stage([&](int s) { return from_stage(*this, s, [](auto& x) { return x.v_left; }); });
  j["right_v_fields_per_stage"] =
      per_stage([&](int s) { return from_stage(*this, s, [](auto& x) { return x.v_right; }); });
  j["hand_regard_seconds_per_stage"] = per_stage(
      [&](int s) { return from_stage(*this, s, [](auto& x) { return x.hand_regard_s; }); });
  j["stage_transitions"] = transitions;
  j["movements"] = movements.size();
  j["reach_requests"] = requests.size();
  return j;
}

std::vector<TableFile> ReachingResults::tables() const {
  core::SeriesTable m({"stage", "left", "kind", "request", "target_error_m", "steps", "new_k",
                       "hand_fixated", "new_v", "sight_miss_m", "fixation_truth_px", "k_pop",
                       "v_pop", "fist_percent"});
  for (const MovementRecord& r : movements) {
    m.add_row({double(r.stage), r.left ? 1.0 : 0.0, double(r.kind), r.request ? 1.0 : 0.0,
               r.target_error_m, double(r.steps), r.new_k ? 1.0 : 0.0, r.hand_fixated ? 1.0 : 0.0,
               r.new_v ? 1.0 : 0.0, r.sight_miss_m, r.fixation_truth_px, double(r.k_pop),
               double(r.v_pop), r.fist_percent});
  }
  core::SeriesTable q({"stage",
                       "toy",
                       "left",
                       "kind",
                       "toy_centred",
                       "toy_fixated",
                       "within_reach",
                       "carried_out",
                       "touched",
                       "success",
                       "error_m",
                       "hand_error_m",
                       "estimate_error_m",
                       "links_near",
                       "nearest_link_deg",
                       "corrections",
                       "correction_stop",
                       "toy_x_m",
                       "toy_y_m",
                       "toy_z_m"});
  for (const RequestRecord& r : requests) {
    q.add_row({double(r.stage),
               double(r.toy),
               r.left ? 1.0 : 0.0,
               double(r.kind),
               r.toy_centred ? 1.0 : 0.0,
               r.toy_fixated ? 1.0 : 0.0,
               r.within_reach ? 1.0 : 0.0,
               r.carried_out ? 1.0 : 0.0,
               r.touched ? 1.0 : 0.0,
               r.success ? 1.0 : 0.0,
               r.error_m,
               r.hand_error_m,
               r.estimate_error_m,
               double(r.links_near),
               r.nearest_link_deg,
               double(r.corrections),
               double(r.correction_stop),
               r.toy_x_m,
               r.toy_y_m,
               r.toy_z_m});
  }
  return {{"movements.csv", std::move(m)}, {"requests.csv", std::move(q)}};
}

std::string ReachingResults::report_title() const {
  return "Ontogeny: reaching by hand regard over ten stages (paper 000, Alg. 1, Table II, Fig. 8)";
}

void ReachingResults::draw_report(report::Report& r, const RunStatus& /*status*/) const {
  std::vector<std::string> labels;
  std::vector<double> reflex, elbow, visual, paper_reflex, k_left, k_right, requested, carried,
      succeeded, fixated;
  const auto& table = core::paper000_arm_timeline();
  for (const StageRecord& s : stages) {
    labels.push_back(fmt::format("{}", s.stage));
    reflex.push_back(kind_share(*this, s.stage, 0).value_or(kNoBar));
    elbow.push_back(kind_share(*this, s.stage, 1).value_or(kNoBar));
    visual.push_back(kind_share(*this, s.stage, 2).value_or(kNoBar));
    paper_reflex.push_back(table[static_cast<std::size_t>(std::min(s.stage, 7) - 1)].reflex / 100);
    k_left.push_back(s.k_left);
    k_right.push_back(s.k_right);
    const RequestCounts c = request_counts(*this, s.stage);
    requested.push_back(c.requests);
    carried.push_back(c.carried_out);
    succeeded.push_back(c.succeeded);
    fixated.push_back(hand_fixated_share(*this, s.stage).value_or(kNoBar));
  }
  const std::string regard =
      settings.advance == "saturation"
          ? fmt::format("hand regard until both arms' maps saturate, {} s at most",
                        settings.max_hand_regard_s)
          : fmt::format("{} s of hand regard", settings.hand_regard_s);
  r.add_paragraph(fmt::format(
      "Seed {}. Each stage: {} (arm movements of Table II's kinds, each followed by a look at the "
      "hand), then {} reach requests per toy, the toy held within reach by the experimenter; a "
      "request is carried out only when a visually elicited movement is drawn and the V links "
      "place the toy within reach, and up to {} corrective reaches follow one that ends without "
      "a touch. Stage advance: {}.",
      settings.seed, regard, settings.requests_per_toy, settings.corrections, settings.advance));
  r.add_bar_chart("Movements by kind per stage (Table II)", {.label = "stage"},
                  {.label = "share of movements", .min = 0.0, .max = 1.0}, labels,
                  {{.label = "reflex (R)", .y = reflex},
                   {.label = "elbow locked (E)", .y = elbow},
                   {.label = "visually elicited (V)", .y = visual},
                   {.label = "paper: R", .y = paper_reflex, .dashed = true}},
                  "A stage with no hand-regard movements has no bars.");
  r.add_bar_chart("K fields per hand (K_pop; K_stop = 200)", {.label = "stage"},
                  {.label = "K fields", .min = 0.0}, labels,
                  {{.label = "left", .y = k_left}, {.label = "right", .y = k_right}});
  r.add_bar_chart("Reach requests, carried out and succeeded (Fig. 8's counterpart)",
                  {.label = "stage"}, {.label = "requests", .min = 0.0}, labels,
                  {{.label = "requested", .y = requested},
                   {.label = "carried out", .y = carried},
                   {.label = "succeeded", .y = succeeded}},
                  "Paper: no reach carried out at stage 1; all succeed after stage 6.");
  r.add_bar_chart("Hand fixated with both eyes after a hand-regard movement", {.label = "stage"},
                  {.label = "share", .min = 0.0, .max = 1.0}, labels,
                  {{.label = "fixated", .y = fixated}},
                  "A stage with no hand-regard movements has no bar.");
  std::vector<std::vector<std::string>> rows;
  for (const nlohmann::json& t : transitions) {
    rows.push_back({fmt::format("{} -> {}", t["from"].get<int>(), t["to"].get<int>()),
                    t["reason"].get<std::string>()});
  }
  r.add_table({"transition", "reason"}, rows);
}

std::string ReachingResults::caption() const {
  if (movements.empty()) return fmt::format("stage {}: the first movement", settings.first_stage);
  const MovementRecord& m = movements.back();
  static constexpr const char* kKinds[] = {"R (reflex)", "E (elbow locked)", "V"};
  return fmt::format("stage {}: movement {} {} of the {} arm, K {} fields\nreach requests {}",
                     m.stage, movements.size(), kKinds[std::clamp(m.kind, 0, 2)],
                     m.left ? "left" : "right", m.k_pop, requests.size());
}

}  // namespace ontogeny::experiments::reaching
