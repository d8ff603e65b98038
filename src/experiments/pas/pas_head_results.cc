#include "experiments/pas/pas_head_results.h"

#include <fmt/format.h>

#include "core/stats.h"
#include "report/report.h"

namespace ontogeny::experiments::pas {

namespace {

core::SeriesTable series(const PasHeadResults& r) {
  core::SeriesTable t({"t", "phase", "true_error", "observed_error", "seen", "resting",
                       "hidden_behind_occluder", "head_0", "head_1"});
  for (const TrackingStep& s : r.steps) {
    t.add_row({s.t, s.evading ? 1.0 : 0.0, s.true_error, s.observed_error, s.seen ? 1.0 : 0.0,
               s.resting ? 1.0 : 0.0, s.hidden_behind_occluder ? 1.0 : 0.0, s.head_0, s.head_1});
  }
  return t;
}

std::string loss_text(std::optional<double> loss) {
  return loss ? fmt::format("{:.2g}", *loss) : "n/a";
}

}  // namespace

nlohmann::json PasHeadResults::summary() const {
  nlohmann::json j;
  j["exploration_samples"] = smp.samples;
  j["sequences"] = smp.sequences;
  j["exploration_feature_missing"] = smp.feature_missing;
  j["mtrnn_final_loss"] = number_or_null(smp.final_loss);
  j["mtrnn_train_wall_seconds"] = smp.train_wall_seconds;
  j["smp_recall_error"] = number_or_null(smp.recall_error);
  j["trfp_trajectories"] = trfp_trajectories;
  j["trfp_final_loss"] = number_or_null(trfp_final_loss);
  j["tracking_residual_error"] = number_or_null(core::mean(residual_errors));
  j["tracking_error_occluded"] = number_or_null(core::mean(occluded_errors));
  j["occluded_steps"] = occluded_errors.size();
  j["reacquire_seconds"] = number_or_null(core::mean(reacquire_seconds));
  j["reacquisitions"] = reacquire_seconds.size();
  j["occlusion_onset_error"] = number_or_null(core::mean(onset_errors));
  j["reappearance_error"] = number_or_null(core::mean(reappearance_errors));
  // (error at reappearance - 0.05) / reacquisition time, per reacquisition: feature units per s.
  std::vector<double> closing;
  for (std::size_t i = 0; i < reacquire_seconds.size() && i < reappearance_errors.size(); ++i) {
    if (reacquire_seconds[i] > 0) {
      closing.push_back((reappearance_errors[i] - 0.05) / reacquire_seconds[i]);
    }
  }
  j["reacquire_closing_rate"] = number_or_null(core::mean(closing));
  j["evading_min_distance"] = number_or_null(evading_min_distance);
  return j;
}

std::vector<TableFile> PasHeadResults::tables() const { return {{"series.csv", series(*this)}}; }

std::string PasHeadResults::report_title() const {
  return "Ontogeny: PAS head control (paper 002)";
}

void PasHeadResults::draw_report(report::Report& r, const RunStatus& /*status*/) const {
  const core::SeriesTable s = series(*this);
  r.add_paragraph(fmt::format("Seed {}. {} exploration samples in {} sequences; SMP loss {}.",
                              settings.seed, smp.samples, smp.sequences,
                              loss_text(smp.final_loss)));
  r.add_line_chart(
      "Fig. 3: visual error while tracking, then evading", {.label = "time, s"},
      {.label = "normalised visual error", .min = 0.0, .max = 1.0},
      {{.label = "true error", .x = s.column("t"), .y = s.column("true_error")},
       {.label = "cup hidden behind the occluder",
        .x = s.column("t"),
        .y = s.column("hidden_behind_occluder"),
        .dashed = true},
       {.label = "cup resting", .x = s.column("t"), .y = s.column("resting"), .dashed = true}},
      fmt::format("Tracking until {:.0f} s, then evading. The axis stops at 1: beyond "
                  "about 0.71 the cup is outside the view. Paper: 1-2% residual error "
                  "once the cup rests; tracking survives an occlusion.",
                  tracking_seconds));
}

std::string PasHeadResults::caption() const {
  if (steps.empty()) return "learning the SMP and the TRFP";
  const TrackingStep& s = steps.back();
  return fmt::format("tracking {:.1f} s: error {:.3f}{}{}", s.t, s.true_error,
                     s.evading   ? ", evading"
                     : s.resting ? ", cup resting"
                                 : "",
                     s.seen ? "" : ", cup not seen");
}

}  // namespace ontogeny::experiments::pas
