// report.html of the `scaffolding` experiment: our counterparts of paper 003's Table I and
// Fig. 2-7.
#include <fmt/format.h>

#include <string>
#include <vector>

#include "experiments/scaffolding/scaffolding_results.h"
#include "perception/image_io.h"
#include "report/report.h"

namespace ontogeny::experiments::scaffolding {
namespace {

std::string pct(double fraction) { return fmt::format("{:.1f}", 100.0 * fraction); }

// The run in one paragraph: what was scanned, tried, learned and lifted.
void overview(report::Report& rep, const ScaffoldingResults& r) {
  const ScaffoldingSettings& s = r.settings;
  rep.add_paragraph(fmt::format(
      "Seed {}. Gravity scan: {} postures, noise {} N / {} N m; eq. 1 by two-fold "
      "cross-validation with {} repeats. {} guided trials ({} lifted) and {} unguided centre "
      "grasps ({} lifted); {} aborted for force. Classifier from {} "
      "guided lifts; {} of {} autonomous lifts.",
      s.seed, r.samples.size(), s.force_noise, s.moment_noise, s.cv.repeats, r.guided_done,
      r.guided_lifts, r.unguided_done, r.unguided_lifts, r.aborted,
      r.classifier_interactions, r.autonomous_lifts, r.autonomous_done));
}

report::Series histogram_series(const learning::scaffolding::ErrorHistogram& h, const char* label) {
  report::Series s{.label = label};
  for (std::size_t i = 0; i < h.fraction.size(); ++i) {
    s.x.push_back(100.0 * (i + 0.5) * h.bin_width());
    s.y.push_back(h.fraction[i]);
  }
  return s;
}

// Table I and Fig. 2: the cross-validated relative errors of eq. 1.
void gravity_errors(report::Report& rep, const learning::scaffolding::GravityCrossValidation& t) {
  rep.add_heading("Table I: relative errors on the test folds, percent (mean / std)");
  std::vector<std::vector<std::string>> rows;
  const char* axes[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    rows.push_back({axes[a], pct(t.force[a].mean), pct(t.force[a].stddev), pct(t.moment[a].mean),
                    pct(t.moment[a].stddev)});
  }
  rep.add_table({"axis", "force mean", "force std", "moment mean", "moment std"}, rows,
                "Paper: a few percent for force, somewhat more for moment (Table I).");
  rep.begin_row();
  rep.add_line_chart("Fig. 2 (left): E^F, axis-averaged force error",
                     {.label = "relative error, %"}, {.label = "fraction", .min = 0.0},
                     {histogram_series(t.force_histogram, "E^F")});
  rep.add_line_chart("Fig. 2 (right): E^M, axis-averaged moment error",
                     {.label = "relative error, %"}, {.label = "fraction", .min = 0.0},
                     {histogram_series(t.moment_histogram, "E^M")});
  rep.end_row();
}

// Fig. 3: the trials' range images.
void trial_views(report::Report& rep, const ScaffoldingResults& r) {
  rep.add_heading("Fig. 3: trials in the range image (object red, first touch yellow) and after");
  rep.begin_row();
  for (const TrialImage& t : r.trial_images) {
    rep.add_image(t.caption, perception::encode_png(t.image), "image/png");
  }
  rep.end_row();
}

// A scored object's view, each perceived point's pixel painted by its voxel's labels: handle
// found (yellow), handle missed (green), body called handle (magenta), body (red).
std::vector<std::uint8_t> labelled_view_png(const ScoredObject& s) {
  static constexpr std::uint8_t kColour[4][3] = {
      {200, 40, 40}, {230, 0, 230}, {0, 200, 0}, {250, 220, 0}};
  body::ImageRGB img = s.view;
  for (std::size_t i = 0; i < s.pixels.size(); ++i) {
    std::uint8_t* px = img.at(s.pixels[i].x(), s.pixels[i].y());
    const auto& c = kColour[s.labels[i]];
    px[0] = c[0], px[1] = c[1], px[2] = c[2];
  }
  return perception::encode_png(img);
}

// Fig. 4-6: the classifier's histograms, its scores and the labelled views.
void classifier_scores(report::Report& rep, const ScaffoldingResults& r) {
  auto bins = [](const std::vector<double>& h) {
    std::vector<double> x;
    for (std::size_t i = 0; i < h.size(); ++i) x.push_back((i + 0.5) / h.size());
    return x;
  };
  rep.add_line_chart(r.settings.diagnostic_true_labels
                         ? "Fig. 4-5: p_H (true handle voxels: the diagnostic) and p_B"
                         : "Fig. 4-5: p_H (first-touch voxels) and p_B (the rest)",
                     {.label = "distance / delta"}, {.label = "share", .min = 0.0},
                     {{.label = "p_H", .x = bins(r.p_handle), .y = r.p_handle, .color = "#d55e00"},
                      {.label = "p_B", .x = bins(r.p_body), .y = r.p_body, .color = "#0072b2"}});
  std::vector<std::vector<std::string>> rows;
  for (const ScoredObject& s : r.scored) {
    rows.push_back({s.name, s.training ? "training" : "novel", s.has_handle ? "yes" : "no",
                    fmt::format("{:.2f}", s.score.precision()),
                    fmt::format("{:.2f}", s.score.recall()),
                    fmt::format("{:.3f}", s.score.false_fraction())});
  }
  rep.add_table({"object", "set", "handle", "precision", "recall", "false handle fraction"}, rows,
                "Fig. 6: voxels called handle against the handle geoms (ground truth by a ray "
                "per range pixel).");
  rep.add_heading(
      "Fig. 6: handle voxels found (yellow), missed (green), false (magenta), body (red)");
  rep.begin_row();
  for (const ScoredObject& s : r.scored) rep.add_image(s.name, labelled_view_png(s), "image/png");
  rep.end_row();
}

}  // namespace

void ScaffoldingResults::draw_report(report::Report& rep, const RunStatus& /*status*/) const {
  overview(rep, *this);
  if (table_one) gravity_errors(rep, *table_one);
  trial_views(rep, *this);
  if (classifier_trained) classifier_scores(rep, *this);
  rep.add_paragraph(
      fmt::format("Fig. 7: {} of {} autonomous lifts with the lookup table ({} "
                  "entries); the paper: 4 of 5.",
                  autonomous_lifts, autonomous_done, lookup_entries));
}

}  // namespace ontogeny::experiments::scaffolding
