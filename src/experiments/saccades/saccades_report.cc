// report.html of the `saccades` experiment: our counterparts of paper 000's Fig. 2 and its
// saccade measures per stage.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "experiments/saccades/saccades_results.h"
#include "report/report.h"

namespace ontogeny::experiments::saccades {
namespace {

using report::Axis;
using report::Circle;
using report::Series;

std::string fmt_opt(std::optional<double> v, const char* spec = "{:.2f}") {
  return v && std::isfinite(*v) ? fmt::format(fmt::runtime(spec), *v) : "n/a";
}

std::vector<double> stage_axis(const SaccadesResults& r) {
  std::vector<double> x;
  for (const StageResult& s : r.stages) x.push_back(s.vision_stage);
  return x;
}

std::vector<double> values(const SaccadesResults& r,
                           std::optional<double> (*get)(const StageResult&)) {
  std::vector<double> y;
  for (const StageResult& s : r.stages) y.push_back(get(s).value_or(NAN));
  return y;
}

// A retina map: learned fields (blue: eye value, orange: neck value too) and the stage's field
// of view (its bounding box's inscribed circle, outlined).
void retina_map(report::Report& rep, const StageResult& s) {
  std::vector<Circle> circles;
  const double fov_r = 0.5 * std::min(s.field_of_view_px.x(), s.field_of_view_px.y());
  circles.push_back({0.0, 0.0, fov_r, "", "rgba(0,0,0,0)", "rgba(0,0,0,0.6)"});
  for (const MapField& f : s.retina_map) {
    const bool both = f.eye && f.neck;
    circles.push_back({f.centre.x(), -f.centre.y(), f.radius, "",
                       both ? "rgba(230,140,30,0.35)" : "rgba(70,110,220,0.35)",
                       both ? "rgba(230,140,30,0.8)" : "rgba(70,110,220,0.8)"});
  }
  rep.add_field_map(
      fmt::format("Retina map after stage {}: {} fields", s.vision_stage, s.retina_map.size()),
      {.label = "retina x, px", .min = -160.0, .max = 160.0},
      {.label = "retina y (up), px", .min = -120.0, .max = 120.0}, circles, {},
      fmt::format("Learned retina fields (blue: eye movement; orange: neck movement too). The "
                  "outline is the field of view ({:.0f} x {:.0f} px of 320 x 240).",
                  s.field_of_view_px.x(), s.field_of_view_px.y()));
}

// A motor map's activated fields; a map with none (a short run whose saccades never centred a
// target with it) is a sentence, not an empty plot.
void motor_map(report::Report& rep, const std::string& title, const std::vector<MapField>& fields,
               const std::string& x, const std::string& y) {
  if (fields.empty()) {
    rep.add_paragraph(title +
                      ": no field activated (no saccade of this run centred its target "
                      "with this map), so there is nothing to draw.");
    return;
  }
  std::vector<Circle> circles;
  for (const MapField& f : fields) circles.push_back({f.centre.x(), f.centre.y(), f.radius});
  rep.add_field_map(fmt::format("{}: {} activated fields", title, fields.size()), {.label = x},
                    {.label = y}, circles, {},
                    "Fields activated by saccades that centred their target (relative movements, "
                    "rad); each is linked from the retina field the target was in.");
}

// The opening lines: what ran and the final test's headline numbers.
void overview(report::Report& rep, const SaccadesResults& r, const RunStatus& status) {
  const SaccadeTest& f = r.final_test;
  rep.add_paragraph(fmt::format(
      "Seed {}{}. {} stages run, {} transitions ({} forced by the per-stage cap). Final test at "
      "stage {} with learning frozen: {} of {} held-out targets the detectors saw fixated within "
      "two saccades ({}); {} targets placed; median error after one saccade {} px (320x240). "
      "Camera: {} frames, {} dropped.",
      r.settings.seed, status.complete ? "" : " (stopped early: partial results)", r.stages.size(),
      r.transitions.size(),
      std::count(r.transition_forced.begin(), r.transition_forced.end(), true),
      r.stages.empty() ? 0 : r.stages.back().vision_stage, f.fixated_within_two, f.seen,
      fmt_opt(f.success_rate_within_two()), f.presented, fmt_opt(f.median_error_px(), "{:.1f}"),
      r.camera.frames, r.camera.frames_dropped));
  if (!status.error.empty()) rep.add_paragraph("The simulation failed: " + status.error);
}

// Fig. 2: the developed images, and the table behind them.
void developing_vision(report::Report& rep, const SaccadesResults& r) {
  rep.add_heading("Developing vision (paper 000 Fig. 2)");
  rep.begin_row();
  for (std::size_t i = 0; i < r.developed_png.size(); ++i) {
    const int stage = r.developed_stage[i];
    std::string caption;
    for (const StageResult& s : r.stages) {
      if (s.vision_stage == stage) {
        caption = fmt::format(
            "field {:.0f} deg ({:.1f} on this camera), acuity {:.1f} cpd "
            "(blur sigma {:.1f} px)",
            s.field_deg, s.effective_field_deg, s.acuity_cpd, s.blur_sigma_px);
      }
    }
    rep.add_image(fmt::format("Stage {}", stage), r.developed_png[i], "image/png", caption);
  }
  rep.end_row();
  const std::vector<double> x = stage_axis(r);
  std::vector<double> field, eff_field, acuity, eff_acuity;
  for (const StageResult& s : r.stages) {
    field.push_back(s.field_deg);
    eff_field.push_back(s.effective_field_deg);
    acuity.push_back(s.acuity_cpd);
    eff_acuity.push_back(s.effective_acuity_cpd);
  }
  rep.begin_row();
  rep.add_line_chart("Field of view per stage", {.label = "stage"},
                     {.label = "degrees", .min = 0.0},
                     {{.label = "infant (table)", .x = x, .y = field, .dashed = true},
                      {.label = "on the camera", .x = x, .y = eff_field}},
                     fmt::format("Scaling: {}. The literature's values are in "
                                 "perception/developing_vision.cc.",
                                 r.settings.vision_scaling));
  rep.add_line_chart("Acuity per stage", {.label = "stage"},
                     {.label = "cycles per degree", .min = 0.0},
                     {{.label = "infant (table)", .x = x, .y = acuity, .dashed = true},
                      {.label = "on the camera", .x = x, .y = eff_acuity}},
                     "Detail finer than this is blurred away (Gaussian, 10% contrast left at the "
                     "limit).");
  rep.end_row();
}

// The tests at the end of each stage, with learning frozen.
void saccades_per_stage(report::Report& rep, const SaccadesResults& r) {
  const std::vector<double> x = stage_axis(r);
  rep.add_heading("Saccades per stage (tests with learning frozen, held-out targets)");
  rep.begin_row();
  rep.add_line_chart(
      "Median error after one saccade", {.label = "stage"}, {.label = "px (320x240)", .min = 0.0},
      {{.label = "error",
        .x = x,
        .y = values(r, [](const StageResult& s) { return s.test.median_error_px(); })},
       {.label = "target (stage 10)",
        .x = x,
        .y = std::vector<double>(x.size(), 8.0),
        .dashed = true}},
      "Ground truth: where the toy's centre projects after the learner's saccade. Targets lie "
      "anywhere in the stage's field, so later stages test larger movements.");
  rep.add_line_chart(
      "Fixated within two saccades", {.label = "stage"}, {.label = "share", .min = 0.0, .max = 1.0},
      {{.label = "fixated within 2",
        .x = x,
        .y = values(r, [](const StageResult& s) { return s.test.success_rate_within_two(); })},
       {.label = "target (stage 10)",
        .x = x,
        .y = std::vector<double>(x.size(), 0.95),
        .dashed = true}},
      "Of the targets the detectors saw in the field of view (detection rates are in "
      "summary.json).");
  rep.add_line_chart(
      "Saccades to fixate", {.label = "stage"}, {.label = "movements", .min = 0.0},
      {{.label = "mean, fixated targets", .x = x, .y = values(r, [](const StageResult& s) {
                                                    return s.test.mean_saccades_to_fixate();
                                                  })}});
  rep.end_row();
}

// The maps' growth per stage and the progress measure LCAS watched.
void growth(report::Report& rep, const SaccadesResults& r) {
  std::vector<std::string> stage_names;
  std::vector<double> retina, eye, neck, links;
  for (const StageResult& s : r.stages) {
    stage_names.push_back(std::to_string(s.vision_stage));
    retina.push_back(s.retina_fields);
    eye.push_back(s.eye_fields);
    neck.push_back(s.neck_fields);
    links.push_back(s.links);
  }
  rep.begin_row();
  rep.add_bar_chart("The maps grow as vision develops", {.label = "stage"},
                    {.label = "fields", .min = 0.0}, stage_names,
                    {{.label = "retina fields", .y = retina},
                     {.label = "eye motor fields", .y = eye},
                     {.label = "neck motor fields", .y = neck},
                     {.label = "links", .y = links}},
                    "At the end of each stage. Paper: \"the learned body maps grow in "
                    "population\" with the progressive improvements to vision.");
  std::vector<double> t, measure;
  const auto phase = r.series.column("phase");
  const auto pm = r.series.column("progress_measure");
  for (std::size_t i = 0; i < phase.size(); ++i) {
    if (phase[i] != 0.0) continue;
    t.push_back(static_cast<double>(t.size()));
    measure.push_back(pm[i]);
  }
  rep.add_line_chart("LCAS progress measure", {.label = "learning fixation"},
                     {.label = "rolling median error after one movement, px", .min = 0.0},
                     {{.label = "progress measure", .x = t, .y = measure}},
                     "What the learner reports to LCAS after each fixation (its own, detector "
                     "measured error); a stage ends when it stops falling.");
  rep.end_row();
}

// The retina map at the first, middle and last stage, and the motor maps.
void maps(report::Report& rep, const SaccadesResults& r) {
  rep.add_heading("The maps");
  rep.begin_row();
  if (!r.stages.empty()) {
    std::vector<std::size_t> shown = {0, r.stages.size() / 2, r.stages.size() - 1};
    shown.erase(std::unique(shown.begin(), shown.end()), shown.end());
    for (std::size_t i : shown) retina_map(rep, r.stages[i]);
  }
  rep.end_row();
  rep.begin_row();
  motor_map(rep, "Eye motor map", r.eye_motor_map, "delta version, rad", "delta tilt, rad");
  motor_map(rep, "Neck motor map", r.neck_motor_map, "delta pitch, rad", "delta yaw, rad");
  rep.end_row();
}

// LCAS: the transitions, and how each stage ended.
void stage_tables(report::Report& rep, const SaccadesResults& r) {
  rep.add_heading("Stage transitions (LCAS)");
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < r.transitions.size(); ++i) {
    const core::StageTransition& t = r.transitions[i];
    rows.push_back({std::to_string(t.from) + " -> " + std::to_string(t.to),
                    fmt::format("{:.1f}", t.time), std::to_string(t.step), t.lifted, t.reason});
  }
  rep.add_table({"schedule stage", "sim time, s", "fixation", "lifted", "reason"}, rows);
  std::vector<std::vector<std::string>> stage_rows;
  for (const StageResult& s : r.stages) {
    stage_rows.push_back(
        {std::to_string(s.vision_stage), std::to_string(s.fixations),
         s.saturated ? "saturated" : (s.complete ? "cap" : "stopped"),
         std::to_string(s.retina_fields), fmt_opt(s.test.median_error_px(), "{:.1f}"),
         fmt_opt(s.test.success_rate_within_two()), fmt_opt(s.test.mean_saccades_to_fixate())});
  }
  rep.add_table({"stage", "learning fixations", "ended by", "retina fields",
                 "error after one saccade, px", "fixated within 2", "saccades to fixate"},
                stage_rows);
}

}  // namespace

std::string SaccadesResults::report_title() const {
  return "Ontogeny: learned saccades across developing vision (paper 000)";
}

void SaccadesResults::draw_report(report::Report& rep, const RunStatus& status) const {
  overview(rep, *this, status);
  developing_vision(rep, *this);
  saccades_per_stage(rep, *this);
  growth(rep, *this);
  maps(rep, *this);
  stage_tables(rep, *this);
}

}  // namespace ontogeny::experiments::saccades
