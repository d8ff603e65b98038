#include "experiments/saccades/saccades_experiment.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>

#include "body/motion.h"
#include "core/progress.h"
#include "core/stage_controller.h"
#include "experiments/saccades/saccades_report.h"
#include "experiments/saccades/saccades_results.h"
#include "experiments/saccades/saccades_world.h"
#include "learning/saccades/saccade_learner.h"
#include "perception/developing_vision.h"
#include "perception/image_io.h"
#include "sim/icub_platform.h"

namespace ontogeny::experiments {

using learning::saccades::Fixation;
using learning::saccades::SaccadeLearner;
using learning::saccades::SaccadeOptions;
using saccades::SaccadesResults;
using saccades::SaccadeTest;
using saccades::SaccadeWorld;
using saccades::StageResult;
using saccades::StimulusKind;
namespace names = sim::icub_names;

namespace {

std::vector<std::string> numbers_as_strings(const std::vector<double>& v) {
  std::vector<std::string> out;
  for (double x : v) out.push_back(fmt::format("{}", x));
  return out;
}

std::vector<std::string> default_column(double perception::VisionStage::*column) {
  std::vector<double> v;
  const perception::VisionTable table = perception::VisionTable::infant();
  for (const auto& s : table.stages()) v.push_back(s.*column);
  return numbers_as_strings(v);
}

}  // namespace

core::ConfigSchema SaccadesExperiment::schema() const {
  const sim::IcubPlatformParams robot;
  const SaccadeOptions learner;
  const saccades::WorldOptions world;
  core::ConfigSchema s = common_schema();
  s.add_double("robot.camera_fovy", robot.camera_fovy, 20.0, 100.0,
               "eye cameras' vertical field of view, degrees")
      .add_int("robot.image_width", robot.image_width, 64, 1280, "eye camera width, pixels")
      .add_int("robot.image_height", robot.image_height, 48, 960, "eye camera height, pixels")
      .add_string("vision.scaling", "relative", {"relative", "physical"},
                  "infant degrees on the camera: relative (stage 10 = whole image and the "
                  "camera's acuity, as paper 000 Fig. 2) or physical (the camera's own degrees)")
      .add_string_list("vision.field_deg", default_column(&perception::VisionStage::field_deg),
                       "visual field per stage 1-10, degrees (10 numbers, never decreasing)")
      .add_string_list("vision.acuity_cpd", default_column(&perception::VisionStage::acuity_cpd),
                       "grating acuity per stage 1-10, cycles/degree (10 numbers, never "
                       "decreasing)")
      .add_int("lcas.first_stage", 1, 1, 10, "first vision stage of the schedule")
      .add_int("lcas.last_stage", 10, 1, 10, "last vision stage of the schedule")
      .add_int("lcas.neck_free_stage", 1, 1, 11,
               "the neck is locked (eyes only) before this stage; 11: locked throughout")
      .add_int("lcas.window", 100, 1, 100000,
               "progress reports without progress that mean saturation (one per fixation)")
      .add_double("lcas.threshold_px", 0.25, 0.0, 100.0,
                  "least fall of the progress measure over the window that counts as progress, "
                  "px")
      .add_int("lcas.max_fixations", 300, 1, 1000000,
               "fixations per stage before LCAS is forced to lift the constraint")
      .add_int("saccades.progress_window", learner.progress_window, 1, 10000,
               "fixations in the learner's rolling error (its progress measure)")
      .add_double("saccades.fovea_radius_px", learner.fovea_radius_px, 0.5, 50.0,
                  "fovea radius: a target this near the centre is fixated, 320x240 px")
      .add_int("saccades.max_saccades", learner.max_saccades, 1, 50,
               "movements before a fixation gives up")
      .add_double("saccades.neck_babble_share", learner.neck_babble_share, 0.0, 1.0,
                  "share of babbling movements made by the neck")
      .add_string_list("stimuli.kinds", {"colour", "bright", "edge", "motion"},
                       "stimuli the experimenter shows, in turn: colour, bright, edge, motion")
      .add_double("stimuli.min_depth", world.min_depth, 0.2, 2.0, "nearest toy distance, m")
      .add_double("stimuli.max_depth", world.max_depth, 0.2, 2.0, "farthest toy distance, m")
      .add_double("stimuli.rim_margin_px", world.rim_margin_px, 0.0, 100.0,
                  "toys are placed this far inside the field's rim, image px")
      .add_double("stimuli.motion_step_m", world.motion_step_m, 0.001, 0.1,
                  "the shaken toy's displacement between two frames, m")
      .add_double("detectors.canny_low", 20.0, 1.0, 1000.0,
                  "Canny hysteresis low threshold (edge shapes), 8-bit grey gradient")
      .add_double("detectors.canny_high", 60.0, 1.0, 1000.0,
                  "Canny hysteresis high threshold (edge shapes), 8-bit grey gradient")
      .add_double("detectors.min_solidity", 0.6, 0.0, 1.0,
                  "enclosed area / hull area an edge outline needs to count as a shape")
      .add_int("detectors.edge_prune_px", 2, 0, 20,
               "0: edge shapes are closed outlines; N: the regions edges enclose, opened by a "
               "disc of radius N px (prunes lines touching a toy's outline)")
      .add_int("detectors.edge_gap_px", 2, 0, 10,
               "gaps in edge outlines closed by a square of 2N+1 px before shapes are traced")
      .add_int("stimuli.look_around_every", 5, 1, 100000,
               "every N fixations the robot looks elsewhere (a random posture)")
      .add_int("test.stage_targets", 20, 0, 100000,
               "held-out targets in the test at the end of each stage (learning frozen)")
      .add_int("test.final_targets", 100, 1, 100000,
               "held-out targets in the final test after the last stage (learning frozen)")
      .add_double("camera.dropout_rate", world.dropout_rate, 0.0, 1.0,
                  "chance per frame that the camera stops delivering frames for a while")
      .add_int("camera.dropout_frames", world.dropout_frames, 1, 100000,
               "frames a camera outage lasts")
      .add_int("camera.retry_frames", world.retry_frames, 0, 1000,
               "frames to wait for a frame before the target counts as not in view");
  return s;
}

namespace {

sim::IcubPlatformParams platform_params(const core::Config& c) {
  sim::IcubPlatformParams p;
  p.camera_fovy = c.get_double("robot.camera_fovy");
  p.image_width = static_cast<int>(c.get_int("robot.image_width"));
  p.image_height = static_cast<int>(c.get_int("robot.image_height"));
  return p;
}

// The vision table of the config; throws core::ConfigError naming the key and the stage.
perception::VisionTable vision_table(const core::Config& c) {
  auto column = [&](const std::string& key) {
    const std::vector<std::string>& items = c.get_string_list(key);
    if (items.size() != static_cast<std::size_t>(perception::kVisionStageCount)) {
      throw core::ConfigError(
          fmt::format("config key '{}': expected {} numbers (stages 1-10), "
                      "got {}",
                      key, perception::kVisionStageCount, items.size()));
    }
    std::vector<double> v;
    for (std::size_t i = 0; i < items.size(); ++i) {
      std::istringstream in(items[i]);
      double x = 0.0;
      if (!(in >> x) || !(in >> std::ws).eof()) {
        throw core::ConfigError(fmt::format(
            "config key '{}': stage {}: expected a number, got '{}'", key, i + 1, items[i]));
      }
      v.push_back(x);
    }
    return v;
  };
  const std::vector<double> field = column("vision.field_deg");
  const std::vector<double> acuity = column("vision.acuity_cpd");
  const perception::VisionTable infant = perception::VisionTable::infant();
  std::vector<perception::VisionStage> stages = infant.stages();
  for (std::size_t i = 0; i < stages.size(); ++i) {
    stages[i].field_deg = field[i];
    stages[i].acuity_cpd = acuity[i];
  }
  if (const std::string problem = perception::VisionTable::validate(stages); !problem.empty()) {
    throw core::ConfigError("config keys 'vision.field_deg' / 'vision.acuity_cpd': " + problem);
  }
  return perception::VisionTable(stages);
}

std::vector<StimulusKind> stimulus_kinds(const core::Config& c) {
  std::vector<StimulusKind> kinds;
  for (const std::string& name : c.get_string_list("stimuli.kinds")) {
    try {
      kinds.push_back(saccades::stimulus_from_name(name));
    } catch (const std::invalid_argument& e) {
      throw core::ConfigError(std::string("config key 'stimuli.kinds': ") + e.what());
    }
  }
  if (kinds.empty()) {
    throw core::ConfigError(
        "config key 'stimuli.kinds': expected at least one of colour, bright, edge, motion");
  }
  return kinds;
}

}  // namespace

void SaccadesExperiment::validate(const core::Config& c) const {
  if (const std::string problem = platform_params(c).validate(); !problem.empty()) {
    throw core::ConfigError("robot." + problem);
  }
  vision_table(c);
  stimulus_kinds(c);
  if (c.get_int("lcas.first_stage") > c.get_int("lcas.last_stage")) {
    throw core::ConfigError(fmt::format(
        "config keys 'lcas.first_stage' and 'lcas.last_stage': the first stage ({}) is after the "
        "last ({})",
        c.get_int("lcas.first_stage"), c.get_int("lcas.last_stage")));
  }
  if (c.get_double("detectors.canny_low") > c.get_double("detectors.canny_high")) {
    throw core::ConfigError(fmt::format(
        "config keys 'detectors.canny_low' and 'detectors.canny_high': low ({}) is above high ({})",
        c.get_double("detectors.canny_low"), c.get_double("detectors.canny_high")));
  }
  if (c.get_double("stimuli.min_depth") > c.get_double("stimuli.max_depth")) {
    throw core::ConfigError(fmt::format(
        "config keys 'stimuli.min_depth' and 'stimuli.max_depth': min ({}) is above max ({})",
        c.get_double("stimuli.min_depth"), c.get_double("stimuli.max_depth")));
  }
}

namespace {

const std::vector<std::string> kNeckJoints = {"neck_pitch", "neck_yaw"};

// The infant looks elsewhere: the eyes anywhere in their range, the neck (if free) within a
// range that keeps the gaze about the table.
void look_around(sim::MujocoBody& body, bool neck_free, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  constexpr double kDeg = std::numbers::pi / 180.0;
  const body::JointGroupInfo& eyes = body.joint_group(names::kEyes);
  Eigen::VectorXd e = body.joint_positions(names::kEyes);
  e[0] = eyes.lower[0] + u(rng) * (eyes.upper[0] - eyes.lower[0]);  // tilt
  e[1] = eyes.lower[1] + u(rng) * (eyes.upper[1] - eyes.lower[1]);  // version
  e[2] = 0.0;                                                       // vergence
  body::MoveOptions move;
  move.tolerance = 0.002;
  move.settle_speed = 0.02;
  move.timeout = 2.0;
  if (neck_free) {
    Eigen::VectorXd n = body.joint_positions(names::kNeck);
    n[0] = (-20.0 + 30.0 * u(rng)) * kDeg;  // pitch -20..10 deg
    n[1] = 0.0;                             // roll
    n[2] = (-25.0 + 50.0 * u(rng)) * kDeg;  // yaw -25..25 deg
    body.command_positions(names::kEyes, e);
    body::move_joints(body, names::kNeck, n, move);
  }
  body::move_joints(body, names::kEyes, e, move);
}

struct Posture {
  Eigen::VectorXd eyes, neck;
};
Posture posture(const sim::MujocoBody& body) {
  return {body.joint_positions(names::kEyes), body.joint_positions(names::kNeck)};
}
void restore(sim::MujocoBody& body, const Posture& p) {
  body::MoveOptions move;
  move.tolerance = 0.002;
  move.settle_speed = 0.02;
  move.timeout = 2.0;
  body.command_positions(names::kEyes, p.eyes);
  body::move_joints(body, names::kNeck, p.neck, move);
  body::move_joints(body, names::kEyes, p.eyes, move);
}

// The learner's field of view for a stage: the developed field's bounding box within the image,
// in retina px.
Eigen::Vector2d learner_field_of_view(const perception::StageFilter& f, int width, int height,
                                      const SaccadeOptions& o) {
  const Eigen::Vector2d scale(static_cast<double>(o.retina_width) / width,
                              static_cast<double>(o.retina_height) / height);
  const double r = f.field_radius_px;
  const double w = std::isinf(r) ? width : std::min<double>(width, 2.0 * r);
  const double h = std::isinf(r) ? height : std::min<double>(height, 2.0 * r);
  return {w * scale.x(), h * scale.y()};
}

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

// Everything one run needs, in one place.
struct Run {
  const core::Config& c;
  const LegacyRunContext& ctx;
  sim::MujocoBody& body;
  SaccadeWorld& world;
  SaccadeLearner& learner;
  SaccadesResults& results;
  std::vector<StimulusKind> kinds;
  std::int64_t trial = 0;  // across the run, for the kinds' turn and LCAS steps
  bool neck_free = true;

  StimulusKind next_kind() {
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

  // The test with learning frozen: `targets` held-out targets from `rng`'s own stream.
  SaccadeTest test(int phase, int stage, int targets, std::mt19937_64& rng) {
    SaccadeTest t;
    t.planned = targets;
    learner.set_online_learning(false);
    const double radius = world.field_radius_px();
    const double fovea = learner.options().fovea_radius_px;
    for (int k = 0; k < targets && !ctx.stop_requested; ++k) {
      look_around(body, neck_free, rng);
      const Posture start = posture(body);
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
      restore(body, start);
      std::mt19937_64 babble(static_cast<std::uint64_t>(k));
      const Fixation f = learner.fixate(locate, babble);
      const auto end = world.true_retina();
      const bool fixated = f.fixated && end && end->norm() <= 2.0 * fovea;
      if (fixated) {
        ++t.fixated;
        t.saccades_to_fixate.push_back(f.saccades);
        if (f.saccades <= 2) ++t.fixated_within_two;
      }
      add_row(phase, stage, k, kind, true, f.saccades, fixated, fixated && f.saccades <= 2,
              f.first_error_px, error);
    }
    learner.set_online_learning(true);
    world.clear();
    return t;
  }
};

}  // namespace

bool SaccadesExperiment::run(const LegacyRunContext& ctx) {
  const core::Config& c = ctx.config;
  const RunClock clock;
  require_plotting_library();  // fail before simulating, not after
  ctx.folder.remove_stale({"summary.json", "series.csv", "report.html"});
  const auto seed = static_cast<std::uint64_t>(c.get_int("seed"));
  std::mt19937_64 rng(seed);
  std::mt19937_64 test_rng(seed ^ 0x7e57'5eed'0000'0000ULL);  // held-out targets: own stream
  std::unique_ptr<sim::MujocoBody> body = sim::make_icub_platform(platform_params(c));
  const body::CameraIntrinsics camera = body->camera_intrinsics(names::kLeftCamera);
  perception::DevelopingVisionOptions vision_options;
  vision_options.scaling = c.get_string("vision.scaling") == "physical"
                               ? perception::VisionScaling::kPhysical
                               : perception::VisionScaling::kRelativeToMature;
  const perception::DevelopingVision vision(vision_table(c), camera, vision_options);
  saccades::WorldOptions world_options;
  world_options.min_depth = c.get_double("stimuli.min_depth");
  world_options.max_depth = c.get_double("stimuli.max_depth");
  world_options.rim_margin_px = c.get_double("stimuli.rim_margin_px");
  world_options.motion_step_m = c.get_double("stimuli.motion_step_m");
  world_options.dropout_rate = c.get_double("camera.dropout_rate");
  world_options.dropout_frames = static_cast<int>(c.get_int("camera.dropout_frames"));
  world_options.retry_frames = static_cast<int>(c.get_int("camera.retry_frames"));
  perception::FeatureOptions detector_options;
  detector_options.canny_low = c.get_double("detectors.canny_low");
  detector_options.canny_high = c.get_double("detectors.canny_high");
  detector_options.min_solidity = c.get_double("detectors.min_solidity");
  detector_options.edge_prune_px = static_cast<int>(c.get_int("detectors.edge_prune_px"));
  detector_options.edge_gap_px = static_cast<int>(c.get_int("detectors.edge_gap_px"));
  SaccadeWorld world(*body, vision, detector_options, world_options, seed ^ 0xd809'0000ULL);
  SaccadeOptions learner_options;
  learner_options.progress_window = static_cast<int>(c.get_int("saccades.progress_window"));
  learner_options.fovea_radius_px = c.get_double("saccades.fovea_radius_px");
  learner_options.max_saccades = static_cast<int>(c.get_int("saccades.max_saccades"));
  learner_options.neck_babble_share = c.get_double("saccades.neck_babble_share");
  SaccadeLearner learner(*body, learner_options);
  SaccadesResults results;
  Run run{c, ctx, *body, world, learner, results, stimulus_kinds(c)};

  // The schedule: the paper's ten stages from first to last, the neck locked before its stage.
  const int first = static_cast<int>(c.get_int("lcas.first_stage"));
  const int last = static_cast<int>(c.get_int("lcas.last_stage"));
  std::vector<core::Constraints> all = core::paper000_stages();
  core::lock_until(all, kNeckJoints, static_cast<int>(c.get_int("lcas.neck_free_stage")));
  std::vector<core::Constraints> schedule(all.begin() + (first - 1), all.begin() + last);
  core::StageController lcas(schedule);
  core::SaturationOptions saturation;
  saturation.window = static_cast<int>(c.get_int("lcas.window"));
  saturation.threshold = c.get_double("lcas.threshold_px");
  lcas.watch("saccades", saturation);
  const int cap = static_cast<int>(c.get_int("lcas.max_fixations"));
  const int look_every = static_cast<int>(c.get_int("stimuli.look_around_every"));
  const int stage_targets = static_cast<int>(c.get_int("test.stage_targets"));
  const int final_targets = static_cast<int>(c.get_int("test.final_targets"));
  const int stage_count = lcas.stage_count();
  core::Progress progress("saccades", stage_count * cap, ctx.show_progress);

  auto write_outputs = [&] {
    results.camera = world.counters();
    results.sim_seconds = body->time();
    ctx.folder.write_json("summary.json", saccades::summarise(results, c, clock));
    ctx.folder.write_text("series.csv", results.series.to_csv());
    saccades::write_report(ctx.folder.file("report.html"), results, c);
  };

  try {
    sim::hang_icub_arms(*body);  // out of the toys' way (the hands are edged shapes too)
    learner.rest();
    // The report's developed images: one scene, every stage of the schedule.
    world.show_all_toys();
    const body::ImageRGB scene = world.capture_raw();
    for (const core::Constraints& s : schedule) {
      results.developed_stage.push_back(s.vision_stage);
      results.developed_png.push_back(
          perception::encode_png(vision.apply(s.vision_stage, scene).image));
    }
    world.clear();

    for (int index = 1; index <= stage_count && !ctx.stop_requested; ++index) {
      // Apply the stage's constraints.
      const core::Constraints& k = lcas.constraints();
      const perception::StageFilter& f = vision.filter(k.vision_stage);
      world.set_stage(k.vision_stage);
      const Eigen::Vector2d fov =
          learner_field_of_view(f, camera.width, camera.height, learner.options());
      learner.set_field_of_view(fov.x(), fov.y());
      learner.set_locked_joints(k.locked_joints);
      run.neck_free = !k.locked("neck_pitch") || !k.locked("neck_yaw");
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
      StageResult& out = results.stages.back();

      // Learning: fixations until LCAS lifts the constraint, or the cap.
      bool lifted = false;
      for (int n = 0; n < cap && !ctx.stop_requested; ++n) {
        if (n % look_every == 0) look_around(*body, run.neck_free, rng);
        const StimulusKind kind = run.next_kind();
        ++run.trial;
        if (!world.present(kind, f.field_radius_px, rng)) {
          ++out.presentations_failed;
          continue;
        }
        const Fixation fx = learner.fixate(world.locator(), rng);
        ++out.fixations;
        if (fx.fixated) ++out.fixated;
        run.add_row(0, k.vision_stage, n, kind, !fx.lost || fx.saccades > 0, fx.saccades,
                    fx.fixated, fx.fixated && fx.saccades <= 2, fx.first_error_px, NAN);
        progress.update(
            (index - 1) * cap + n,
            fmt::format("stage {}: fixations {} fields {} error {:.1f}px", k.vision_stage,
                        out.fixations, learner.retina_field_count(), learner.progress_measure()));
        if (!learner.progress_ready()) continue;
        const bool last_stage = index == stage_count;
        if (lcas.report("saccades", learner.progress_measure(), body->time(), run.trial)) {
          lifted = true;
          out.saturated = true;
          break;
        }
        if (last_stage && lcas.finished()) {
          out.saturated = true;
          break;
        }
      }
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
      if (ctx.stop_requested) break;
      // The stage's test, with its constraints still in force.
      out.test = run.test(1, k.vision_stage, stage_targets, test_rng);
      if (ctx.stop_requested) break;
      out.complete = true;
      if (index < stage_count && !lifted) {
        lcas.force_advance(fmt::format("cap: {} fixations at vision stage {} without saturation",
                                       cap, k.vision_stage),
                           body->time(), run.trial);
      }
    }
    results.transitions = lcas.transitions();
    for (const core::StageTransition& t : results.transitions) {
      results.transition_forced.push_back(t.learner.empty());
    }
    results.lcas_finished = lcas.finished();

    // The final test, at the last stage.
    if (!ctx.stop_requested && !results.stages.empty() && results.stages.back().complete) {
      results.final_test = run.test(2, results.stages.back().vision_stage, final_targets, test_rng);
      results.final_test_run = !ctx.stop_requested;
    }
    results.eye_motor_map = motor_fields(learner.eye_motor_map());
    results.neck_motor_map = motor_fields(learner.neck_motor_map());
    results.complete = !ctx.stop_requested;
    progress.finish(results.complete ? "done" : "stopped");
  } catch (const body::PhysicsError& e) {
    results.complete = false;
    results.error = e.what();
    results.transitions = lcas.transitions();
    write_outputs();
    throw;
  }
  write_outputs();
  return results.complete;
}

}  // namespace ontogeny::experiments
