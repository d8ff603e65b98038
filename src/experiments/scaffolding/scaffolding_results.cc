#include "experiments/scaffolding/scaffolding_results.h"

#include <fmt/format.h>

#include <algorithm>

namespace ontogeny::experiments::scaffolding {
namespace {

using learning::scaffolding::LabelScore;

// n / of, none when of is 0.
std::optional<double> rate(int n, int of) {
  if (of <= 0) return std::nullopt;
  return static_cast<double>(n) / of;
}

// `value` when the classifier scored anything, none otherwise.
std::optional<double> if_scored(bool scored, double value) {
  if (!scored) return std::nullopt;
  return value;
}

void add(LabelScore& a, const LabelScore& b) {
  a.true_positive += b.true_positive, a.false_positive += b.false_positive;
  a.false_negative += b.false_negative, a.true_negative += b.true_negative;
}

// Share of an object's voxels called handle.
double called_handle_fraction(const LabelScore& s) {
  const int called = s.true_positive + s.false_positive;
  return static_cast<double>(called) / std::max(1, called + s.false_negative + s.true_negative);
}

}  // namespace

nlohmann::json ScaffoldingResults::summary() const {
  // The scores pooled over the voxels of the training objects and of the novel ones.
  LabelScore train_score, novel_score, no_handle_score;
  int train_occluded = 0, train_occluded_handle = 0;
  nlohmann::json per_object = nlohmann::json::array();
  for (const ScoredObject& s : scored) {
    add(s.training ? train_score : s.has_handle ? novel_score : no_handle_score, s.score);
    if (s.training) train_occluded += s.occluded_voxels;
    if (s.training) train_occluded_handle += s.occluded_handle_voxels;
    if (s.training) continue;
    per_object.push_back({{"name", s.name},
                          {"has_handle", s.has_handle},
                          {"precision", s.score.precision()},
                          {"recall", s.score.recall()},
                          {"called_handle_fraction", called_handle_fraction(s.score)}});
  }
  const bool any = classifier_trained;
  nlohmann::json out;
  out["gravity_samples"] = samples.size();
  out["gravity_force_rel_error"] =
      number_or_null(table_one ? std::optional(table_one->force_mean) : std::nullopt);
  out["gravity_moment_rel_error"] =
      number_or_null(table_one ? std::optional(table_one->moment_mean) : std::nullopt);
  out["guided_trials"] = guided_done;
  out["guided_lifts"] = guided_lifts;
  out["guided_lift_success_rate"] = number_or_null(rate(guided_lifts, guided_done));
  out["unguided_trials"] = unguided_done;
  out["unguided_lift_success_rate"] = number_or_null(rate(unguided_lifts, unguided_done));
  out["trials_aborted"] = aborted;
  out["first_touch_on_handle_fraction"] = number_or_null(rate(touch_on_handle, touch_total));
  out["classifier_interactions"] = classifier_interactions;
  out["classifier_labels"] =
      settings.diagnostic_true_labels ? "true_handle_diagnostic" : "first_touch";
  out["handle_precision_train"] = number_or_null(if_scored(any, train_score.precision()));
  out["handle_recall_train"] = number_or_null(if_scored(any, train_score.recall()));
  out["handle_precision_novel"] = number_or_null(if_scored(any, novel_score.precision()));
  out["handle_recall_novel"] = number_or_null(if_scored(any, novel_score.recall()));
  out["false_handle_fraction_no_handle"] =
      number_or_null(if_scored(any, no_handle_score.false_fraction()));
  const int train_voxels = train_score.true_positive + train_score.false_positive +
                           train_score.false_negative + train_score.true_negative;
  const int train_handle = train_score.true_positive + train_score.false_negative;
  out["classifier_occlusion"] = settings.occlusion;
  out["occluded_voxel_fraction_train"] =
      number_or_null(if_scored(any, *rate(train_occluded, std::max(1, train_voxels))));
  out["occluded_handle_voxel_fraction_train"] =
      number_or_null(if_scored(any, *rate(train_occluded_handle, std::max(1, train_handle))));
  out["lookup_entries"] = lookup_entries;
  out["autonomous_trials"] = autonomous_done;
  out["autonomous_lift_success"] = autonomous_lifts;
  out["objects"] = per_object;
  out["objects_skipped"] = skipped;
  return out;
}

std::vector<TableFile> ScaffoldingResults::tables() const {
  core::SeriesTable series({"sample", "R00", "R01", "R02", "R10", "R11", "R12", "R20", "R21", "R22",
                            "fx", "fy", "fz", "mx", "my", "mz"});
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Eigen::Matrix3d& R = samples[i].R_BS;
    const Eigen::Vector3d &f = samples[i].force, &m = samples[i].moment;
    series.add_row({static_cast<double>(i), R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2),
                    R(2, 0), R(2, 1), R(2, 2), f.x(), f.y(), f.z(), m.x(), m.y(), m.z()});
  }
  return {{"series.csv", std::move(series)}, {"trials.csv", trials}};
}

std::string ScaffoldingResults::report_title() const {
  return "Ontogeny: learning to grasp with parental scaffolding (paper 003)";
}

std::string ScaffoldingResults::caption() const {
  if (guided_done + unguided_done + autonomous_done == 0) {
    return fmt::format("gravity scan: {} postures", samples.size());
  }
  return fmt::format("lifts: guided {}/{}, unguided {}/{}, autonomous {}/{}", guided_lifts,
                     guided_done, unguided_lifts, unguided_done, autonomous_lifts, autonomous_done);
}

}  // namespace ontogeny::experiments::scaffolding
