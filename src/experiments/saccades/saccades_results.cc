#include "experiments/saccades/saccades_results.h"

#include <fmt/format.h>

#include "core/stats.h"

namespace ontogeny::experiments::saccades {
namespace {

template <typename F>
nlohmann::json per_stage(const SaccadesResults& r, F value) {
  nlohmann::json a = nlohmann::json::array();
  for (const StageResult& s : r.stages) a.push_back(value(s));
  return a;
}

nlohmann::json summarise(const SaccadesResults& r) {
  nlohmann::json j;
  j["vision_scaling"] = r.settings.vision_scaling;
  j["stages"] = per_stage(r, [](const StageResult& s) { return s.vision_stage; });
  j["stages_completed"] = per_stage(r, [](const StageResult& s) { return s.complete; });
  j["fields_per_stage"] = per_stage(r, [](const StageResult& s) { return s.retina_fields; });
  j["retina_fields_in_view_per_stage"] =
      per_stage(r, [](const StageResult& s) { return s.retina_fields_in_view; });
  j["eye_fields_per_stage"] = per_stage(r, [](const StageResult& s) { return s.eye_fields; });
  j["neck_fields_per_stage"] = per_stage(r, [](const StageResult& s) { return s.neck_fields; });
  j["links_per_stage"] = per_stage(r, [](const StageResult& s) { return s.links; });
  j["saccade_error_px_per_stage"] =
      per_stage(r, [](const StageResult& s) { return number_or_null(s.test.median_error_px()); });
  j["saccades_to_fixate_per_stage"] = per_stage(
      r, [](const StageResult& s) { return number_or_null(s.test.mean_saccades_to_fixate()); });
  j["fixation_success_rate_per_stage"] = per_stage(
      r, [](const StageResult& s) { return number_or_null(s.test.success_rate_within_two()); });
  j["fixation_success_rate_of_presented_per_stage"] = per_stage(
      r, [](const StageResult& s) { return number_or_null(s.test.success_rate_of_presented()); });
  j["detection_rate_per_stage"] =
      per_stage(r, [](const StageResult& s) { return number_or_null(s.test.detection_rate()); });
  j["stage_test_targets_per_stage"] =
      per_stage(r, [](const StageResult& s) { return s.test.presented; });
  j["learning_fixations_per_stage"] =
      per_stage(r, [](const StageResult& s) { return s.fixations; });
  j["learning_error_px_per_stage"] =
      per_stage(r, [](const StageResult& s) { return s.learning_median_first_error_px; });
  j["learning_saccades_to_fixate_per_stage"] =
      per_stage(r, [](const StageResult& s) { return s.learning_mean_saccades_to_fixate; });
  j["stage_saturated"] = per_stage(r, [](const StageResult& s) { return s.saturated; });
  j["field_deg_per_stage"] = per_stage(r, [](const StageResult& s) { return s.field_deg; });
  j["acuity_cpd_per_stage"] = per_stage(r, [](const StageResult& s) { return s.acuity_cpd; });
  j["effective_field_deg_per_stage"] =
      per_stage(r, [](const StageResult& s) { return s.effective_field_deg; });
  j["effective_acuity_cpd_per_stage"] =
      per_stage(r, [](const StageResult& s) { return s.effective_acuity_cpd; });
  j["field_radius_px_per_stage"] = per_stage(
      r, [](const StageResult& s) { return number_or_null(s.field_radius_px); });  // inf: null
  j["blur_sigma_px_per_stage"] = per_stage(r, [](const StageResult& s) { return s.blur_sigma_px; });
  int failed = 0;
  for (const StageResult& s : r.stages) failed += s.presentations_failed;
  j["presentations_failed"] = failed;

  const SaccadeTest& f = r.final_test;
  j["final_test_run"] = r.final_test_run;
  j["final_test_stage"] =
      r.stages.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.stages.back().vision_stage);
  j["final_test_targets"] = f.planned;
  j["final_test_presented"] = f.presented;
  j["final_test_seen"] = f.seen;
  j["learning_frozen_in_tests"] = true;
  j["fixation_success_rate_final"] = number_or_null(f.success_rate_within_two());
  j["fixation_scoring_radius_foveas"] = r.settings.scoring_radius_foveas;
  j["fixation_success_rate_final_at_two_foveas"] =
      number_or_null(f.success_rate_within_two_at_two_foveas());
  j["fixation_success_rate_final_of_presented"] = number_or_null(f.success_rate_of_presented());
  j["detection_rate_final"] = number_or_null(f.detection_rate());
  j["saccade_error_px_final"] = number_or_null(f.median_error_px());
  j["saccades_to_fixate_final"] = number_or_null(f.mean_saccades_to_fixate());
  j["fixated_final"] = f.fixated;

  nlohmann::json transitions = nlohmann::json::array();
  for (std::size_t i = 0; i < r.transitions.size(); ++i) {
    const core::StageTransition& t = r.transitions[i];
    const auto vision = [&](int index) {
      return index >= 1 && index <= static_cast<int>(r.stages.size())
                 ? nlohmann::json(r.stages[static_cast<std::size_t>(index - 1)].vision_stage)
                 : nlohmann::json(nullptr);
    };
    transitions.push_back({{"from_index", t.from},
                           {"to_index", t.to},
                           {"from_vision_stage", vision(t.from)},
                           {"to_vision_stage", vision(t.to)},
                           {"sim_time", t.time},
                           {"step", t.step},
                           {"learner", t.learner},
                           {"measure_px", t.measure},
                           {"lifted", t.lifted},
                           {"reason", t.reason},
                           {"forced", i < r.transition_forced.size() && r.transition_forced[i]}});
  }
  j["stage_transitions"] = transitions;
  j["lcas_finished"] = r.lcas_finished;

  j["camera_frames"] = r.camera.frames;
  j["camera_frames_dropped"] = r.camera.frames_dropped;
  j["camera_outages"] = r.camera.outages;
  j["camera_looks_without_frame"] = r.camera.gave_up;
  j["looks"] = r.camera.looks;
  j["looks_seen"] = r.camera.looks_seen;
  return j;
}

}  // namespace

std::optional<double> SaccadeTest::success_rate_within_two() const {
  if (seen == 0) return std::nullopt;
  return static_cast<double>(fixated_within_two) / seen;
}

std::optional<double> SaccadeTest::success_rate_within_two_at_two_foveas() const {
  if (seen == 0) return std::nullopt;
  return static_cast<double>(fixated_within_two_at_two_foveas) / seen;
}

std::optional<double> SaccadeTest::success_rate_of_presented() const {
  if (presented == 0) return std::nullopt;
  return static_cast<double>(fixated_within_two) / presented;
}

std::optional<double> SaccadeTest::detection_rate() const {
  if (presented == 0) return std::nullopt;
  return static_cast<double>(seen) / presented;
}

std::optional<double> SaccadeTest::median_error_px() const {
  return core::median(one_saccade_error_px);
}

std::optional<double> SaccadeTest::mean_saccades_to_fixate() const {
  return core::mean(std::vector<double>(saccades_to_fixate.begin(), saccades_to_fixate.end()));
}

nlohmann::json SaccadesResults::summary() const { return summarise(*this); }

std::vector<TableFile> SaccadesResults::tables() const { return {{"series.csv", series}}; }

std::string SaccadesResults::caption() const {
  if (final_test_run) return "final test";
  if (stages.empty()) return "stage 1";
  const StageResult& s = stages.back();
  return fmt::format(
      "vision stage {} ({:.0f} weeks): fixations {}, fixated {}\nretina fields {}, "
      "links {}",
      s.vision_stage, s.age_weeks, s.fixations, s.fixated, s.retina_fields, s.links);
}

}  // namespace ontogeny::experiments::saccades
