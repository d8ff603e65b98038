// infant's report.html: the counterparts of paper 000's Fig. 7-12 and Table IV, each with what
// the paper states (its figures survive only as captions and prose).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/stats.h"
#include "experiments/grasping/grasping_results.h"
#include "experiments/infant/infant_results.h"
#include "report/report.h"

namespace ontogeny::experiments::infant {

namespace {

constexpr int kStages = 10;

std::vector<std::string> stage_labels() {
  std::vector<std::string> out;
  for (int s = 1; s <= kStages; ++s) out.push_back(std::to_string(s));
  return out;
}

// A per-stage list of the summary as numbers (NaN for null).
std::vector<double> values(const nlohmann::json& list) {
  std::vector<double> out;
  for (const auto& v : list) out.push_back(v.is_number() ? v.get<double>() : std::nan(""));
  return out;
}

std::vector<double> stage_x() {
  std::vector<double> x;
  for (int s = 1; s <= kStages; ++s) x.push_back(s);
  return x;
}

std::string percent(std::optional<double> v) { return v ? fmt::format("{:.1f}", *v) : "n/a"; }

// Whether any series has a value above zero: a chart of zeros and gaps says nothing a sentence
// cannot, and a reader might take it for a chart that failed to draw.
bool anything(const std::vector<report::Series>& series) {
  for (const auto& s : series) {
    for (const double y : s.y) {
      if (y > 0.0) return true;
    }
  }
  return false;
}

// A bar chart, or the sentence that there is nothing to draw.
void bars_or_none(report::Report& page, const std::string& title, const std::string& y_label,
                  const std::vector<report::Series>& series, const std::string& caption,
                  bool stacked = false) {
  if (!anything(series)) {
    page.add_paragraph(title + ": nothing to draw (all zero) in this run. " + caption);
    return;
  }
  page.add_bar_chart(title, {.label = "stage"}, {.label = y_label, .min = 0.0}, stage_labels(),
                     series, caption, stacked);
}

// Fig. 8's later bars: the object sessions' requests that reached the toy, or whose grasp held.
std::vector<double> per_stage_count(const InfantResults& r,
                                    int InfantResults::RequestCounts::*count) {
  std::vector<double> out;
  for (int s = 1; s <= kStages; ++s) {
    out.push_back(r.stage(s) ? r.request_counts(s).*count : std::nan(""));
  }
  return out;
}

void table_iv(const InfantResults& r, report::Report& page) {
  std::vector<std::vector<std::string>> rows;
  for (int t = 0; t < static_cast<int>(r.toys.size()); ++t) {
    const std::vector<double> c = r.closures(t);
    std::string paper = "n/a";
    for (const auto& p : grasping::kTableIV) {
      if (r.toys[t] == p.toy) paper = fmt::format("{:.0f} (σ {:.3f})", p.mean, p.sd);
    }
    rows.push_back({r.toys[t], std::to_string(c.size()), percent(core::mean(c)),
                    percent(core::sample_standard_deviation(c)), paper});
  }
  page.add_table({"toy", "held grasps", "closure %", "σ", "paper (Table IV)"}, rows,
                 "Table IV's counterpart from the study's own grasps (object sessions and tests).");
}

}  // namespace

void InfantResults::draw_report(report::Report& page, const RunStatus&) const {
  const nlohmann::json s = summary();
  page.add_paragraph(fmt::format(
      "{} stages completed; {} proto-objects; {} recognition trials, {} of them successful. "
      "docs/experiments/infant.md lists every departure from the paper.",
      stages.size(), s["proto_objects_total"].get<int>(), trials.size(),
      s["recognition_success_total"].is_number()
          ? fmt::format("{:.0f}%", 100.0 * s["recognition_success_total"].get<double>())
          : "n/a"));
  page.add_line_chart("Fig. 7: the hand recognised during hand regard",
                      {.label = "stage", .min = 1, .max = 10},
                      {.label = "share of frames", .min = 0.0, .max = 1.0},
                      {{.label = "hand recognised (of frames with a hand in view)",
                        .x = stage_x(),
                        .y = values(s["hand_recognised_per_stage"])},
                       {.label = "a hand in view (of all frames)",
                        .x = stage_x(),
                        .y = values(s["hand_in_view_share_per_stage"]),
                        .dashed = true}},
                      "The paper: the hand is recognised from stage 1 on, with a dip at stage 7.");
  bars_or_none(page, "Fig. 8: reach requests, carried out, succeeded and held", "requests",
               {{.label = "requested", .y = values(s["reach_requests_per_stage"])},
                {.label = "carried out", .y = values(s["reaches_carried_out_per_stage"])},
                {.label = "succeeded (reached the toy)",
                 .y = per_stage_count(*this, &RequestCounts::reached)},
                {.label = "held (a grasp)", .y = per_stage_count(*this, &RequestCounts::held)}},
               "The paper: no reach at stage 1; every request succeeds after stage 6; "
               "requests drop as the toys become habitual.");
  std::vector<report::Series> created;
  for (auto it = s["new_proto_objects_per_stage"].begin();
       it != s["new_proto_objects_per_stage"].end(); ++it) {
    created.push_back({.label = it.key(), .y = values(it.value())});
  }
  bars_or_none(page, "Fig. 9: new proto-objects per stage, by what they show", "new proto-objects",
               created,
               "The paper: more new proto-objects as vision develops; the ball the fewest.");
  const std::vector<double> features = values(s["features_per_graph_per_stage"]);
  if (std::none_of(features.begin(), features.end(), [](double v) { return std::isfinite(v); })) {
    page.add_paragraph("Fig. 10: no graph made or triggered a proto-object in this run.");
  } else {
    page.add_line_chart(
        "Fig. 10: features per graph", {.label = "stage", .min = 1, .max = 10},
        {.label = "features (N^o)", .min = 0.0},
        {{.label = "graphs that made or triggered a PO", .x = stage_x(), .y = features}},
        "The paper: more features at stages 6-8, when edges are seen.");
  }
  bars_or_none(
      page, "Fig. 11: recognition successes by how they were resolved", "successful trials",
      {{.label = "by sight (confident)",
        .y = values(s["recognition_success_visual_per_stage"]),
        .color = "#222222"},
       {.label = "educated guess",
        .y = values(s["recognition_success_guess_per_stage"]),
        .color = "#e6b800"},
       {.label = "resolved by a grasp",
        .y = values(s["recognition_success_grasp_per_stage"]),
        .color = "#2a9d3a"}},
      "The paper: low certainty early; from stage 6 grasps resolve ambiguity, and confident "
      "visual successes rise.",
      true);
  page.add_line_chart("Fig. 11's certainty", {.label = "stage", .min = 1, .max = 10},
                      {.label = "share of trials", .min = 0.0, .max = 1.0},
                      {{.label = "certain (by sight or grasp)",
                        .x = stage_x(),
                        .y = values(s["recognition_certainty_per_stage"])},
                       {.label = "ambiguous (eq. 5)",
                        .x = stage_x(),
                        .y = values(s["ambiguous_share_per_stage"]),
                        .dashed = true}});
  const nlohmann::json& f = s["recognition_failures_per_stage"];
  bars_or_none(page, "Fig. 12: recognition failures by cause", "failed trials",
               {{.label = "vision", .y = values(f["vision"])},
                {.label = "wrong guess", .y = values(f["guess"])},
                {.label = "grasp information", .y = values(f["grasp"])}},
               "The paper: most failures at stage 5 are due to the underdeveloped vision.", true);
  table_iv(*this, page);
  if (s["saccade_fixation_rate_final"].is_number()) {
    page.add_line_chart("The saccade phase: test targets fixated within two saccades",
                        {.label = "stage", .min = 1, .max = 10},
                        {.label = "share of targets", .min = 0.0, .max = 1.0},
                        {{.label = "fixated within two (by ground truth, at the fovea)",
                          .x = stage_x(),
                          .y = values(s["saccade_fixation_rate_per_stage"])}},
                        "Issue 17's target: at least 0.9 at stage 10.");
  }
  bars_or_none(page, "K fields per hand", "K fields",
               {{.label = "left", .y = values(s["left_k_fields_per_stage"])},
                {.label = "right", .y = values(s["right_k_fields_per_stage"])}},
               "K_stop = 200.");
}

}  // namespace ontogeny::experiments::infant
