#include "experiments/saccades/saccades_experiment.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "body/motion.h"
#include "core/progress.h"
#include "core/stage_controller.h"
#include "experiments/saccades/saccades_results.h"
#include "experiments/saccades/saccades_settings.h"
#include "experiments/saccades/saccades_world.h"
#include "learning/saccades/saccade_learner.h"
#include "perception/developing_vision.h"
#include "perception/image_io.h"
#include "sim/icub_platform.h"

namespace ontogeny::experiments {

using learning::saccades::Fixation;
using learning::saccades::SaccadeLearner;
using learning::saccades::SaccadeOptions;
using saccades::learner_field_of_view;
using saccades::look_around;
using saccades::Posture;
using saccades::SaccadesResults;
using saccades::SaccadesSettings;
using saccades::SaccadeTest;
using saccades::SaccadeWorld;
using saccades::StageResult;
using saccades::StimulusKind;
namespace names = sim::icub_names;

core::ConfigSchema SaccadesExperiment::schema() const {
  return core::declare_keys<SaccadesSettings>();
}

void SaccadesExperiment::validate(const core::Config& c) const {
  const SaccadesSettings s = core::read_keys<SaccadesSettings>(c);
  core::require_valid(s.robot, "robot.");
  require_model_builds([&] { sim::make_icub_platform(s.robot); });
  s.vision_table();
  s.stimulus_kinds();
  if (s.first_stage > s.last_stage) {
    throw core::ConfigError(fmt::format(
        "config keys 'lcas.first_stage' and 'lcas.last_stage': the first stage ({}) is after the "
        "last ({})",
        s.first_stage, s.last_stage));
  }
  if (s.detectors.canny_low > s.detectors.canny_high) {
    throw core::ConfigError(fmt::format(
        "config keys 'detectors.canny_low' and 'detectors.canny_high': low ({}) is above high ({})",
        s.detectors.canny_low, s.detectors.canny_high));
  }
  if (s.world.min_depth > s.world.max_depth) {
    throw core::ConfigError(fmt::format(
        "config keys 'stimuli.min_depth' and 'stimuli.max_depth': min ({}) is above max ({})",
        s.world.min_depth, s.world.max_depth));
  }
  core::require_valid(s.learner, "saccades.");
}

std::unique_ptr<Results> SaccadesExperiment::make_results(const core::Config& c) const {
  return std::make_unique<SaccadesResults>(core::read_keys<SaccadesSettings>(c));
}

namespace {

const std::vector<std::string> kNeckJoints = {"neck_pitch", "neck_yaw"};

std::vector<saccades::MapField> retina_fields(const SaccadeLearner& learner) {
  std::vector<saccades::MapField> out;
  const core::FieldMap& eye = learner.retina_eye_map();
  const core::FieldMap& neck = learner.retina_neck_map();
  for (int i = 0; i < eye.capacity(); ++i) {
    const bool e = eye.field(i).learned, n = neck.field(i).learned;
    if (!e && !n) continue;
    const Eigen::VectorXd c = eye.to_raw_units(eye.field(i).centre);
    out.push_back({Eigen::Vector2d(c[0], c[1]), eye.field(i).radius * eye.unit()[0], e, n});
  }
  return out;
}

std::vector<saccades::MapField> motor_fields(const core::FieldMap& map) {
  std::vector<saccades::MapField> out;
  for (const core::Field& f : map.fields()) {
    if (!f.learned) continue;
    const Eigen::VectorXd c = map.to_raw_units(f.centre);
    out.push_back({Eigen::Vector2d(c[0], c[1]), f.radius * map.unit()[0], true, false});
  }
  return out;
}

// The protocol's parts, over one run's body, world, learner and LCAS schedule.
struct Protocol {
  const RunContext& ctx;
  const SaccadesSettings& settings;
  sim::MujocoBody& body;
  const perception::DevelopingVision& vision;
  SaccadeWorld& world;
  SaccadeLearner& learner;
  core::StageController& lcas;
  core::Progress& progress;
  SaccadesResults& results;
  std::vector<StimulusKind> kinds;
  body::CameraIntrinsics camera;
  std::int64_t trial = 0;  // across the run, for the kinds' turn and LCAS steps
  bool neck_free = true;

  StimulusKind next_kind() const {
    return kinds[static_cast<std::size_t>(trial % static_cast<std::int64_t>(kinds.size()))];
  }

  void add_row(int phase, int stage, std::int64_t n, StimulusKind kind, bool seen, int saccades,
               bool fixated, bool within_two, double first_error, double true_error) {
    const auto m = learner.measures();
    results.series.add_row(
        {static_cast<double>(phase), static_cast<double>(stage), static_cast<double>(n),
         static_cast<double>(kind), seen ? 1.0 : 0.0, static_cast<double>(saccades),
         fixated ? 1.0 : 0.0, within_two ? 1.0 : 0.0, first_error, true_error,
         static_cast<double>(m.retina_fields), static_cast<double>(m.eye_fields),
         static_cast<double>(m.neck_fields), static_cast<double>(m.links),
         learner.progress_ready() ? learner.progress_measure() : NAN, body.time()});
  }

  // Step 0, for the report: one scene with every toy, developed at every stage of the schedule.
  void develop_scene(const std::vector<core::Constraints>& schedule) {
    world.show_all_toys();
    const body::ImageRGB scene = world.capture_raw();
    for (const core::Constraints& s : schedule) {
      results.developed_stage.push_back(s.vision_stage);
      results.developed_png.push_back(
          perception::encode_png(vision.apply(s.vision_stage, scene).image));
    }
    world.clear();
  }

  // The stage's constraints applied to the world and the learner, and its result begun.
  StageResult& begin_stage(const core::Constraints& k) {
    const perception::StageFilter& f = vision.filter(k.vision_stage);
    world.set_stage(k.vision_stage);
    const Eigen::Vector2d fov =
        learner_field_of_view(f, camera.width, camera.height, learner.options());
    learner.set_field_of_view(fov.x(), fov.y());
    learner.set_locked_joints(k.locked_joints);
    neck_free = !k.locked("neck_pitch") || !k.locked("neck_yaw");
    learner.reset_measures();

    StageResult st;
    st.vision_stage = k.vision_stage;
    const perception::VisionStage& row = vision.table().at(k.vision_stage);
    st.age_weeks = row.age_weeks;
    st.field_deg = row.field_deg;
    st.acuity_cpd = row.acuity_cpd;
    st.effective_field_deg = f.field_deg;
    st.effective_acuity_cpd = f.acuity_cpd;
    st.field_radius_px = f.field_radius_px;
    st.blur_sigma_px = f.blur_sigma_px;
    st.field_of_view_px = fov;
    results.stages.push_back(st);
    return results.stages.back();
  }

  // Step 1: learning fixations of stage `index` (1-based) until LCAS lifts its constraint, the
  // last stage saturates, or the cap. Returns whether LCAS lifted it.
  bool learn(int index, const core::Constraints& k, StageResult& out, std::mt19937_64& rng) {
    const double field_radius_px = vision.filter(k.vision_stage).field_radius_px;
    const int cap = settings.max_fixations;
    for (int n = 0; n < cap && !ctx.stop_requested; ++n) {
      if (n % settings.look_around_every == 0) look_around(body, neck_free, rng);
      const StimulusKind kind = next_kind();
      ++trial;
      if (!world.present(kind, field_radius_px, rng)) {
        ++out.presentations_failed;
        continue;
      }
      const Fixation fx = learner.fixate(world.locator(), rng);
      ++out.fixations;
      if (fx.fixated) ++out.fixated;
      add_row(0, k.vision_stage, n, kind, !fx.lost || fx.saccades > 0, fx.saccades, fx.fixated,
              fx.fixated && fx.saccades <= 2, fx.first_error_px, NAN);
      progress.update(
          (index - 1) * cap + n,
          fmt::format("stage {}: fixations {} fields {} error {:.1f}px", k.vision_stage,
                      out.fixations, learner.retina_field_count(), learner.progress_measure()));
      if (!learner.progress_ready()) continue;
      const bool last_stage = index == lcas.stage_count();
      if (lcas.report("saccades", learner.progress_measure(), body.time(), trial)) {
        out.saturated = true;
        return true;
      }
      if (last_stage && lcas.finished()) {
        out.saturated = true;
        return false;
      }
    }
    return false;
  }

  // The learner's own measures and its retina map at the end of a stage's learning.
  void end_learning(StageResult& out) {
    world.clear();
    const auto m = learner.measures();
    out.learning_median_first_error_px = m.median_first_error_px;
    out.learning_mean_saccades_to_fixate = m.mean_saccades_to_fixate;
    out.retina_fields = m.retina_fields;
    out.retina_fields_in_view = learner.retina_fields_in_view();
    out.eye_fields = m.eye_fields;
    out.neck_fields = m.neck_fields;
    out.links = m.links;
    out.retina_map = retina_fields(learner);
  }

  // Steps 1 and 2 for stage `index` (1-based): learning, then the stage's test with its
  // constraints still in force; LCAS is forced on at the cap. False when stopped.
  bool run_stage(int index, std::mt19937_64& rng, std::mt19937_64& test_rng) {
    const core::Constraints k = lcas.constraints();
    StageResult& out = begin_stage(k);
    const bool lifted = learn(index, k, out, rng);
    end_learning(out);
    if (ctx.stop_requested) return false;
    out.test = test(1, k.vision_stage, settings.stage_targets, test_rng);
    if (ctx.stop_requested) return false;
    out.complete = true;
    if (index < lcas.stage_count() && !lifted) {
      lcas.force_advance(fmt::format("cap: {} fixations at vision stage {} without saturation",
                                     settings.max_fixations, k.vision_stage),
                         body.time(), trial);
    }
    return true;
  }

  // The test with learning frozen: `targets` held-out targets from `rng`'s own stream.
  SaccadeTest test(int phase, int stage, int targets, std::mt19937_64& rng) {
    SaccadeTest t;
    t.planned = targets;
    learner.set_online_learning(false);
    const double radius = world.field_radius_px();
    const double fovea = learner.options().fovea_radius_px;
    for (int k = 0; k < targets && !ctx.stop_requested; ++k) {
      look_around(body, neck_free, rng);
      const Posture start = saccades::posture(body);
      const StimulusKind kind = kinds[static_cast<std::size_t>(k) % kinds.size()];
      if (!world.present(kind, radius, rng)) continue;
      ++t.presented;
      const auto locate = world.locator();
      // One learned saccade, scored by ground truth.
      const auto before = world.locate();
      if (!before) {
        add_row(phase, stage, k, kind, false, 0, false, false, NAN, NAN);
        continue;
      }
      ++t.seen;
      learner.saccade(locate);
      const auto truth = world.true_retina();
      const double error = truth ? truth->norm() : NAN;
      if (truth) t.one_saccade_error_px.push_back(error);
      // From the same posture, a full fixation: fixated when the learner's fovea holds the
      // target and, by ground truth, it is there.
      saccades::restore(body, start);
      std::mt19937_64 babble(static_cast<std::uint64_t>(k));
      const Fixation f = learner.fixate(locate, babble);
      const auto end = world.true_retina();
      const bool fixated = f.fixated && end && end->norm() <= settings.scoring_radius_foveas * fovea;
      if (fixated) {
        ++t.fixated;
        t.saccades_to_fixate.push_back(f.saccades);
        if (f.saccades <= 2) ++t.fixated_within_two;
      }
      if (f.fixated && f.saccades <= 2 && end && end->norm() <= 2.0 * fovea) {
        ++t.fixated_within_two_at_two_foveas;
      }
      add_row(phase, stage, k, kind, true, f.saccades, fixated, fixated && f.saccades <= 2,
              f.first_error_px, error);
    }
    learner.set_online_learning(true);
    world.clear();
    return t;
  }
};

// Keeps in the results what LCAS and the camera counted, when the protocol ends and also when
// a PhysicsError unwinds it: the stage transitions so far and the camera counters.
class CountsKeeper {
 public:
  CountsKeeper(SaccadesResults& results, const core::StageController& lcas,
               const SaccadeWorld& world)
      : results_(results), lcas_(lcas), world_(world) {}
  ~CountsKeeper() {
    results_.transitions = lcas_.transitions();
    results_.camera = world_.counters();
  }
  CountsKeeper(const CountsKeeper&) = delete;
  CountsKeeper& operator=(const CountsKeeper&) = delete;

 private:
  SaccadesResults& results_;
  const core::StageController& lcas_;
  const SaccadeWorld& world_;
};

// The schedule: the paper's ten stages from first to last, the neck locked before its stage.
std::vector<core::Constraints> schedule_of(const SaccadesSettings& s) {
  std::vector<core::Constraints> all = core::paper000_stages();
  core::lock_until(all, kNeckJoints, s.neck_free_stage);
  return {all.begin() + (s.first_stage - 1), all.begin() + s.last_stage};
}

}  // namespace

bool SaccadesExperiment::run(const RunContext& ctx, Results& results) const {
  auto& out = results_as<SaccadesResults>(results);
  const SaccadesSettings& settings = out.settings;
  const auto seed = static_cast<std::uint64_t>(settings.seed);
  std::mt19937_64 rng(seed);
  std::mt19937_64 test_rng(seed ^ 0x7e57'5eed'0000'0000ULL);  // held-out targets: own stream
  std::unique_ptr<sim::MujocoBody> body = sim::make_icub_platform(settings.robot);
  const SimTimeKeeper time(out.sim_seconds, *body);
  const body::CameraIntrinsics camera = body->camera_intrinsics(names::kLeftCamera);
  const perception::DevelopingVision vision(settings.vision_table(), camera,
                                            settings.vision_options());
  SaccadeWorld world(*body, vision, settings.detectors, settings.world, seed ^ 0xd809'0000ULL);
  if (out.keep_views) world.keep_views(&out.views);
  SaccadeLearner learner(*body, settings.learner);
  const std::vector<core::Constraints> schedule = schedule_of(settings);
  core::StageController lcas(schedule);
  lcas.watch("saccades", settings.saturation);
  const int stage_count = lcas.stage_count();
  core::Progress progress("saccades", stage_count * settings.max_fixations, ctx.show_progress);
  const CountsKeeper counts(out, lcas, world);
  Protocol protocol{ctx,     settings, *body,    vision, world,
                    learner, lcas,     progress, out,    settings.stimulus_kinds(),
                    camera};

  sim::hang_icub_arms(*body);  // out of the toys' way (the hands are edged shapes too)
  learner.rest();
  protocol.develop_scene(schedule);
  for (int index = 1; index <= stage_count && !ctx.stop_requested; ++index) {
    if (!protocol.run_stage(index, rng, test_rng)) break;
  }
  out.transitions = lcas.transitions();
  for (const core::StageTransition& t : out.transitions) {
    out.transition_forced.push_back(t.learner.empty());
  }
  out.lcas_finished = lcas.finished();

  // Step 3: the final test, at the last stage.
  if (!ctx.stop_requested && !out.stages.empty() && out.stages.back().complete) {
    out.final_test =
        protocol.test(2, out.stages.back().vision_stage, settings.final_targets, test_rng);
    out.final_test_run = !ctx.stop_requested;
  }
  out.eye_motor_map = motor_fields(learner.eye_motor_map());
  out.neck_motor_map = motor_fields(learner.neck_motor_map());
  const bool finished = !ctx.stop_requested;
  progress.finish(finished ? "done" : "stopped");
  return finished;
}

}  // namespace ontogeny::experiments
