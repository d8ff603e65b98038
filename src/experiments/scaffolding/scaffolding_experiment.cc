#include "experiments/scaffolding/scaffolding_experiment.h"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "core/progress.h"
#include "experiments/scaffolding/scaffolding_trial.h"
#include "learning/scaffolding/gravity_compensation.h"
#include "learning/scaffolding/handle_classifier.h"
#include "perception/image_io.h"
#include "perception/range_image.h"
#include "report/report.h"
#include "sim/object_file.h"
#include "sim/range_camera.h"
#include "sim/scaffolding_platform.h"

namespace ontogeny::experiments {

namespace n = sim::scaffolding_names;
namespace gc = learning::scaffolding;

core::ConfigSchema ScaffoldingExperiment::schema() const {
  core::ConfigSchema s = common_schema();
  s.add_double("gravity.step_deg", 10.0, 1.0, 60.0,
               "grid step of the scan over q5, q6 (+-60 deg) and q7 (+-180 deg) (paper: 10)")
      .add_double("gravity.settle_seconds", 0.1, 0.002, 1.0,
                  "time the arm rests at each scan posture before the reading, s")
      .add_double("gravity.force_noise", 0.05, 0.0, 5.0,
                  "standard deviation of the noise added to each force reading, N (ours: a "
                  "Nitta sensor's resolution is of this order)")
      .add_double("gravity.moment_noise", 0.005, 0.0, 0.5,
                  "standard deviation of the noise added to each moment reading, N m")
      .add_int("gravity.repeats", 500, 1, 5000,
               "random halvings of the two-fold cross-validation (paper: 500)")
      .add_bool("gravity.offset", false,
                "fit a constant sensor offset too (a tenth input fixed at 1); eq. 1 has none")
      .add_string_list("objects.training", {"mug_medium", "mug_large"},
                       "training mugs (guided trials, in turn); the first is the training mug of "
                       "the lookup table and the autonomous lifts")
      .add_string_list("objects.novel", {"mug_small", "jug", "pan", "bucket", "box", "ball"},
                       "novel objects: object files in models/objects, by name")
      .add_string("objects.extra_dir", "", {},
                  "a folder whose *.xml object files join the novel objects")
      .add_double("objects.x", sim::kDefaultObjectPosition.x(), -2.0, 2.0,
                  "where each object stands for perception, robot frame x, m")
      .add_double("objects.y", sim::kDefaultObjectPosition.y(), -2.0, 2.0,
                  "where each object stands for perception, robot frame y, m")
      .add_double("objects.yaw_deg", 30.0, -180.0, 180.0,
                  "each object's turn about the vertical, degrees")
      .add_double("perception.min_confidence", 0.5, 0.0, 1.0,
                  "range pixels below this confidence are dropped (paper: empirical)")
      .add_double("perception.edge_depth", 0.02, 0.001, 10.0,
                  "the depth filters average only pixels within this depth of the window's "
                  "centre, m (ours; 10: the paper's plain 5x5 windows)")
      .add_int("guided.trials", 30, 0, 1000,
               "guided reach-grasp-lift trials (and as many unguided)")
      .add_double("guided.yaw_min", -130.0, -180.0, 180.0,
                  "the mugs' orientations are drawn in [yaw_min, yaw_max], degrees (-90: the "
                  "handle towards the robot's right, the hand's side)")
      .add_double("guided.yaw_max", -50.0, -180.0, 180.0, "see guided.yaw_min")
      .add_double("guided.reach_seconds", 8.0, 0.5, 60.0, "a reach closes the hand after this, s")
      .add_bool("robot.yield_to_guidance", true,
                "the robot's own path to the object waits while the wrist feels a push")
      .add_double("robot.carry_back", 0.15, 0.0, 0.4,
                  "after the lift the hand carries the object this far back towards the body "
                  "before the robot looks at the table, m")
      .add_double("guidance.k_p", 0.0002, 0.0, 0.01,
                  "force-guided motion: m of hand displacement per N per control period")
      .add_double("guidance.k_theta", 0.01, 0.0, 1.0,
                  "force-guided motion: rad of hand rotation per N m per control period")
      .add_double("guidance.force_deadband", 1.0, 0.0, 20.0,
                  "compensated forces below this are not a push, N")
      .add_double("caregiver.help_probability", 0.6, 0.0, 1.0,
                  "partial guidance: the chance that the caregiver pushes in each 0.2 s window")
      .add_double("caregiver.aim_noise", 0.004, 0.0, 0.1,
                  "the caregiver's aim error per axis, m (drawn once per trial)")
      .add_double("caregiver.max_force", 8.0, 0.0, 500.0, "the caregiver's strongest push, N")
      .add_double("caregiver.force_gain", 250.0, 0.0, 100000.0,
                  "the caregiver's push per m of the palm's distance from its target, N/m")
      .add_double("caregiver.grasp_out", 0.012, -0.1, 0.2,
                  "the caregiver's handle grasp: the palm this far outside the handle's bar, m")
      .add_double("caregiver.grasp_back", 0.052, -0.1, 0.3,
                  "the caregiver's handle grasp: the palm this far back from the bar along the "
                  "fingers, m")
      .add_double("caregiver.grasp_height", 0.0, -0.1, 0.1,
                  "the caregiver's handle grasp: the palm this far above the handle's middle, m")
      .add_double("caregiver.hold_radius", 0.015, 0.0, 0.1,
                  "once the palm is this near its grasp the caregiver holds the wrist: it pushes "
                  "at every moment for the rest of the reach, m (0: never holds)")
      .add_double("caregiver.hold_press", 0.005, 0.0, 0.05,
                  "while holding, the caregiver aims this much nearer the object, so that the "
                  "hand rests against the handle, m")
      .add_double("robot.safety_force", 40.0, 1.0, 1000.0,
                  "a compensated sensor force beyond this stops the arm; the trial is aborted, N")
      .add_double("classifier.voxel", 0.005, 0.001, 0.05,
                  "voxel size, m: the cubes that are scored, and grouped into regions for the "
                  "lookup table")
      .add_bool("classifier.on_points", true,
                "the classifier's voxels are the perceived range points themselves (the paper: "
                "\"three dimensional points (i.e. voxels)\"); a cube of classifier.voxel is then "
                "called handle when one of its points is. false: the cubes' centres, each "
                "labelled handle when one of its points was touched first")
      .add_double("classifier.delta", 0.02, 0.002, 0.2,
                  "neighbourhood radius delta of the distance histograms, m (not in the paper)")
      .add_double("classifier.pool_radius", 0.02, 0.0, 0.2,
                  "each voxel's distance counts are pooled with those of the voxels within this "
                  "radius before the test, m (ours; 0: the paper's per-voxel histogram)")
      .add_bool("classifier.diagnostic_true_labels", false,
                "DIAGNOSTIC, not the robot: train on the true handle labels of the perceived "
                "views instead of the first-touch labels, to measure the feature's ceiling; "
                "summary.json says classifier_labels = true_handle_diagnostic")
      .add_int("autonomous.trials", 5, 0, 100,
               "autonomous lifts of the training mug in new orientations (paper: 5)")
      .add_string("autonomous.table_key", "first_touch", {"first_touch", "classifier"},
                  "what keys a guided lift in the lookup table: its largest first-touch region "
                  "(paper) or, ours, the largest region the trained classifier calls handle in "
                  "its view, so every lift of the training mug is an entry, touched or not, and "
                  "entries and new views are described by the same function")
      .add_bool("autonomous.measured_replay", false,
                "ours: the chosen lift's reach is replayed as the arm was measured to move "
                "during it (its joint positions, plus the servos' sag there measured on an empty "
                "platform), not as it was told to (the set-points, from which the caregiver's "
                "push had deflected it); it blends into the set-points over the last 0.2 s "
                "before the close, where the arm was when the caregiver let go")
      .add_bool("autonomous.turn_replay", false,
                "ours (the paper replays the chosen trajectory as recorded): the chosen "
                "trajectory's palm path is turned about the object's vertical axis by the "
                "azimuth from the entry's key to the new view's largest handle region, and "
                "moved from the entry's perceived centre to the new one, then solved back to "
                "joint set-points");
  return s;
}

namespace {

struct NamedObject {
  sim::ObjectModel model;
  bool training = false;
};

// Every object the run uses, training mugs first. Throws sim::ModelError naming the file.
std::vector<NamedObject> load_objects(const core::Config& c) {
  std::vector<NamedObject> out;
  for (const std::string& name : c.get_string_list("objects.training")) {
    out.push_back({sim::load_object_file(sim::objects_dir() / (name + ".xml")), true});
  }
  for (const std::string& name : c.get_string_list("objects.novel")) {
    out.push_back({sim::load_object_file(sim::objects_dir() / (name + ".xml")), false});
  }
  if (const std::string& dir = c.get_string("objects.extra_dir"); !dir.empty()) {
    for (const auto& file : sim::list_object_files(dir)) {
      out.push_back({sim::load_object_file(file), false});
    }
  }
  return out;
}

// The volume over the table (Sec. II-C's region of interest), the filters from the config.
perception::RangeSegmentationOptions segmentation_options(const core::Config& c) {
  perception::RangeSegmentationOptions o = scaffolding::table_segmentation();
  o.min_confidence = static_cast<float>(c.get_double("perception.min_confidence"));
  o.edge_depth = c.get_double("perception.edge_depth");
  return o;
}

std::string pct(double fraction) { return fmt::format("{:.1f}", 100.0 * fraction); }

}  // namespace

void ScaffoldingExperiment::validate(const core::Config& c) const {
  try {
    if (load_objects(c).empty()) throw core::ConfigError("objects: no objects to perceive");
  } catch (const sim::ModelError& e) {
    throw core::ConfigError(e.what());
  }
  gc::GravityScanOptions scan;
  scan.step_deg = c.get_double("gravity.step_deg");
  if (const std::string problem = scan.validate(); !problem.empty()) {
    throw core::ConfigError("gravity." + problem);
  }
  if (c.get_string_list("objects.training").empty()) {
    throw core::ConfigError("objects.training: at least one training mug is needed");
  }
  if (c.get_double("guided.yaw_min") > c.get_double("guided.yaw_max")) {
    throw core::ConfigError("guided.yaw_min must not exceed guided.yaw_max");
  }
}

bool ScaffoldingExperiment::run(const LegacyRunContext& ctx) {
  const core::Config& c = ctx.config;
  const RunClock clock;
  require_plotting_library();
  ctx.folder.remove_stale({"summary.json", "series.csv", "objects.csv", "report.html"});
  std::mt19937_64 rng(static_cast<std::uint64_t>(c.get_int("seed")));
  const std::vector<NamedObject> objects = load_objects(c);
  double sim_seconds = 0.0;

  // 1. The gravity scan (Sec. II-B.2): the arm rests at each posture of the grid and the sensor's
  // reading, plus noise, is stored with the sensor's orientation from the kinematics.
  gc::GravityScanOptions scan;
  scan.step_deg = c.get_double("gravity.step_deg");
  const std::vector<Eigen::VectorXd> poses = gc::gravity_scan_poses(scan);
  const double settle = c.get_double("gravity.settle_seconds");
  std::normal_distribution<double> force_noise(0.0, c.get_double("gravity.force_noise"));
  std::normal_distribution<double> moment_noise(0.0, c.get_double("gravity.moment_noise"));
  std::vector<gc::GravitySample> samples;
  samples.reserve(poses.size());
  {
    auto body = sim::make_scaffolding_platform({});
    core::Progress progress("scaffolding: gravity scan", static_cast<int>(poses.size()),
                            ctx.show_progress);
    for (std::size_t i = 0; i < poses.size() && !ctx.stop_requested; ++i) {
      body->world().set_joint_positions(n::kArm, poses[i]);
      body->advance(settle);
      const body::ForceTorqueReading r = body->force_torque(n::kWristForceTorque);
      gc::GravitySample s;
      s.R_BS = r.R_BS;
      for (int k = 0; k < 3; ++k) {
        s.force[k] = r.force[k] + force_noise(rng);
        s.moment[k] = r.moment[k] + moment_noise(rng);
      }
      samples.push_back(s);
      if (i % 50 == 0) progress.update(static_cast<int>(i));
    }
    progress.finish();
    sim_seconds += body->time();
  }
  bool complete = !ctx.stop_requested;

  // Table I and Fig. 2: two-fold cross-validation of eq. 1.
  gc::CrossValidationOptions cv;
  cv.repeats = static_cast<int>(c.get_int("gravity.repeats"));
  cv.seed = static_cast<std::uint64_t>(c.get_int("seed"));
  cv.fit.offset = c.get_bool("gravity.offset");
  std::optional<gc::GravityCrossValidation> table_one;
  if (samples.size() >= 2) table_one = gc::cross_validate_gravity(samples, cv);

  // The trials' options from the config.
  namespace st = scaffolding;
  st::TrialOptions topt;
  topt.reach.gains.k_p = c.get_double("guidance.k_p");
  topt.reach.gains.k_theta = c.get_double("guidance.k_theta");
  topt.reach.gains.max_step = 0.01;  // rad per control period: 1 rad/s at most
  topt.reach.force_deadband = c.get_double("guidance.force_deadband");
  topt.reach_seconds = c.get_double("guided.reach_seconds");
  topt.carry_back = c.get_double("robot.carry_back");
  topt.reach.yield_to_guidance = c.get_bool("robot.yield_to_guidance");
  topt.reach.safety_force = c.get_double("robot.safety_force");
  topt.segmentation = segmentation_options(c);
  topt.caregiver.help_probability = c.get_double("caregiver.help_probability");
  topt.caregiver.aim_noise = c.get_double("caregiver.aim_noise");
  topt.caregiver.max_force = c.get_double("caregiver.max_force");
  topt.caregiver.force_gain = c.get_double("caregiver.force_gain");
  topt.caregiver.grasp_out = c.get_double("caregiver.grasp_out");
  topt.caregiver.grasp_back = c.get_double("caregiver.grasp_back");
  topt.caregiver.grasp_height = c.get_double("caregiver.grasp_height");
  topt.caregiver.hold_radius = c.get_double("caregiver.hold_radius");
  topt.caregiver.hold_press = c.get_double("caregiver.hold_press");
  const gc::GravityModel gravity = samples.empty()
                                       ? gc::GravityModel::fit({gc::GravitySample{}}, cv.fit)
                                       : gc::GravityModel::fit(samples, cv.fit);
  const Eigen::Vector3d at(c.get_double("objects.x"), c.get_double("objects.y"), sim::kTableTop);
  std::uniform_real_distribution<double> yaw_draw(c.get_double("guided.yaw_min"),
                                                  c.get_double("guided.yaw_max"));
  std::vector<const sim::ObjectModel*> training, novel;
  for (const NamedObject& o : objects) (o.training ? training : novel).push_back(&o.model);
  const double voxel = c.get_double("classifier.voxel");

  // 2. Guided and unguided trials over the training mugs in varied orientations.
  const int trials = static_cast<int>(c.get_int("guided.trials"));
  const int autonomous = static_cast<int>(c.get_int("autonomous.trials"));
  core::Progress progress("scaffolding: trials", 2 * trials + autonomous + 1, ctx.show_progress);
  core::SeriesTable trial_table({"trial", "condition", "object", "yaw_deg", "seen", "touched",
                                 "lifted", "aborted", "physics_failed", "table_seen", "load_gain",
                                 "rise_true", "touch_points", "touch_on_handle"});
  struct Stored {
    st::TrialResult result;
    std::string object;
    bool touched = false;  // a first touch was detected: the classifier learns from it
  };
  std::vector<Stored> guided_ok;  // successful guided lifts: the robot's experience
  int guided_done = 0, guided_lifts = 0, unguided_done = 0, unguided_lifts = 0, aborted = 0;
  int physics_failed = 0, touch_total = 0, touch_on_handle = 0;
  std::vector<std::vector<std::uint8_t>> trial_pngs;
  std::vector<std::string> trial_captions;
  nlohmann::json skipped = nlohmann::json::array();
  auto record = [&](int index, int condition, const sim::ObjectModel& model, double yaw,
                    const st::TrialResult& r) {
    int on_handle = 0, touched = 0;
    for (std::size_t i = 0; i < r.first_touch.size(); ++i) {
      if (!r.first_touch[i]) continue;
      ++touched;
      on_handle += r.true_handle[i] ? 1 : 0;
    }
    trial_table.add_row(
        {double(index), double(condition),
         double(std::find_if(objects.begin(), objects.end(),
                             [&](const NamedObject& o) { return o.model.name == model.name; }) -
                objects.begin()),
         yaw, r.seen ? 1.0 : 0.0, r.touched ? 1.0 : 0.0, r.lifted ? 1.0 : 0.0,
         r.aborted ? 1.0 : 0.0, r.physics_failed ? 1.0 : 0.0, r.table_seen, r.load_gain,
         r.rise_true, double(touched), touched ? double(on_handle) / touched : std::nan("")});
    aborted += r.aborted ? 1 : 0;
    physics_failed += r.physics_failed ? 1 : 0;
    sim_seconds += r.sim_seconds;
    if (!r.seen) {
      fmt::print(stderr,
                 "scaffolding: warning: object '{}' at ({}, {}) is outside the range camera's "
                 "view; trial skipped\n",
                 model.name, at.x(), at.y());
      skipped.push_back(model.name);
    }
    return std::make_pair(touched, on_handle);
  };
  for (int i = 0; i < trials && !ctx.stop_requested; ++i) {
    const sim::ObjectModel& model = *training[static_cast<std::size_t>(i) % training.size()];
    const double yaw = yaw_draw(rng);
    for (int condition = 1; condition >= 0 && !ctx.stop_requested; --condition) {
      st::TrialSetup setup{&model, at, yaw, condition == 1};
      std::mt19937_64 trial_rng(rng());
      const st::TrialResult r = st::run_trial(setup, topt, gravity, trial_rng);
      const auto [touched, on_handle] = record(i, condition, model, yaw, r);
      if (r.seen) {
        if (condition == 1) {
          ++guided_done;
          guided_lifts += r.lifted ? 1 : 0;
          if (r.lifted) {
            touch_total += touched;
            touch_on_handle += on_handle;
            guided_ok.push_back({r, model.name, touched > 0});
          }
        } else {
          ++unguided_done;
          unguided_lifts += r.lifted ? 1 : 0;
        }
      }
      if (trial_pngs.size() < 10 && r.seen) {
        trial_pngs.push_back(perception::encode_png(r.before));
        trial_captions.push_back(fmt::format("{} {} yaw {:.0f}: {}",
                                             condition ? "guided" : "unguided", model.name, yaw,
                                             r.lifted ? "lifted" : "failed"));
        if (!r.after.empty()) {
          trial_pngs.push_back(perception::encode_png(r.after));
          trial_captions.push_back("after the lift");
        }
      }
      progress.update(2 * i + (1 - condition),
                      fmt::format("trial {}/{}: {} lifts guided, {} unguided", i + 1, trials,
                                  guided_lifts, unguided_lifts));
    }
  }

  // 3. The classifier from the first-touch points of the successful guided lifts (eq. 2).
  gc::HandleClassifierOptions copt;
  copt.delta = c.get_double("classifier.delta");
  copt.pool_radius = c.get_double("classifier.pool_radius");
  gc::HandleClassifier classifier(copt);
  // The diagnostic reads the ground truth that is otherwise kept for scoring only.
  const bool true_labels = c.get_bool("classifier.diagnostic_true_labels");
  const bool on_points = c.get_bool("classifier.on_points");
  for (const Stored& s : guided_ok) {
    if (!s.touched) continue;
    const std::vector<bool>& labels = true_labels ? s.result.true_handle : s.result.first_touch;
    if (on_points) {
      classifier.add_interaction({s.result.points, labels});
    } else {
      const gc::VoxelCloud v = gc::voxelize(s.result.points, voxel);
      classifier.add_interaction({v.centres, gc::voxel_labels(v, labels)});
    }
  }
  // The cubes of `v` (a voxelization of `points`) that the classifier calls handle.
  auto handle_cubes = [&](const gc::Points& points, const gc::VoxelCloud& v) {
    return on_points ? gc::voxel_labels(v, classifier.handle_labels(points))
                     : classifier.handle_labels(v.centres);
  };
  struct Scored {
    std::string name;
    bool training = false, has_handle = false;
    gc::LabelScore score;
    std::vector<std::uint8_t> png;
  };
  std::vector<Scored> scored;
  // Classifies one perceived object; draws the pixels: true handle green, predicted magenta,
  // both white.
  auto score_object = [&](const std::string& name, bool is_training, bool has_handle,
                          const st::TrialResult& r) {
    const gc::VoxelCloud v = gc::voxelize(r.points, voxel);
    const auto truth = gc::voxel_labels(v, r.true_handle);
    const auto predicted = handle_cubes(r.points, v);
    Scored out{name, is_training, has_handle, gc::score_labels(predicted, truth), {}};
    // Each point's pixel painted by its voxel's labels: handle found (yellow), handle missed
    // (green), body called handle (magenta), body (red).
    body::ImageRGB img = r.before;
    for (std::size_t i = 0; i < r.points.size() && i < r.pixels.size(); ++i) {
      const std::size_t k = static_cast<std::size_t>(v.voxel_of[i]);
      const bool t = truth[k], p = predicted[k];
      std::uint8_t* px = img.at(r.pixels[i].x(), r.pixels[i].y());
      const std::uint8_t colour[4][3] = {{200, 40, 40}, {230, 0, 230}, {0, 200, 0}, {250, 220, 0}};
      const int label = (t ? 2 : 0) + (p ? 1 : 0);
      px[0] = colour[label][0], px[1] = colour[label][1], px[2] = colour[label][2];
    }
    out.png = perception::encode_png(img);
    return out;
  };
  if (classifier.trained()) {
    for (const Stored& s : guided_ok) {
      if (s.touched) scored.push_back(score_object(s.object, true, true, s.result));
    }
    for (const sim::ObjectModel* model : novel) {
      if (ctx.stop_requested) break;
      st::TrialSetup setup{model, at, yaw_draw(rng), false, true};
      std::mt19937_64 trial_rng(rng());
      const st::TrialResult r = st::run_trial(setup, topt, gravity, trial_rng);
      sim_seconds += r.sim_seconds;
      if (!r.seen) {
        fmt::print(stderr,
                   "scaffolding: warning: object '{}' at ({}, {}) is outside the range camera's "
                   "view; skipped\n",
                   model->name, at.x(), at.y());
        skipped.push_back(model->name);
        continue;
      }
      scored.push_back(score_object(model->name, false, model->has_handle(), r));
    }
  }
  progress.update(2 * trials);

  // 4. Autonomous lifts: the lookup table of the training mug's guided lifts (Sec. III-C).
  const double link = 1.5 * voxel;
  gc::GraspLookupTable table(gc::LookupKey::kAzimuth);
  std::vector<int> table_close;
  std::vector<Eigen::Vector3d> table_centre;  // each entry's perceived object centre
  const bool key_by_classifier = c.get_string("autonomous.table_key") == "classifier";
  const bool replay_measured = c.get_bool("autonomous.measured_replay");
  for (const Stored& s : guided_ok) {
    if (s.object != training.front()->name) continue;
    if (key_by_classifier ? !classifier.trained() : !s.touched) continue;
    const gc::VoxelCloud v = gc::voxelize(s.result.points, voxel);
    const std::vector<bool> grasped = key_by_classifier ? handle_cubes(s.result.points, v)
                                                        : gc::voxel_labels(v, s.result.first_touch);
    const auto offset = gc::largest_region_offset(v.centres, grasped, link);
    if (!offset) continue;
    table.add(*offset,
              {0.01, replay_measured ? st::measured_replay(s.result.trajectory, s.result.measured,
                                                           s.result.close_step)
                                     : s.result.trajectory});
    table_close.push_back(s.result.close_step);
    table_centre.push_back(s.result.centroid);
  }
  const bool turn_replay = c.get_bool("autonomous.turn_replay");
  int autonomous_done = 0, autonomous_lifts = 0;
  for (int i = 0; i < autonomous && table.size() > 0 && classifier.trained() && !ctx.stop_requested;
       ++i) {
    const double yaw = yaw_draw(rng);
    std::mt19937_64 trial_rng(rng());
    st::TrialSetup look{training.front(), at, yaw, false, true};
    const st::TrialResult seen = st::run_trial(look, topt, gravity, trial_rng);
    sim_seconds += seen.sim_seconds;
    if (!seen.seen) continue;
    const gc::VoxelCloud v = gc::voxelize(seen.points, voxel);
    const auto offset = gc::largest_region_offset(v.centres, handle_cubes(seen.points, v), link);
    if (!offset) {
      ++autonomous_done;  // no handle found: no trajectory to choose, a failed lift
      record(trials + i, 2, *training.front(), yaw, seen);
      continue;
    }
    const auto match = table.nearest(*offset);
    const std::size_t entry = static_cast<std::size_t>(match->index);
    st::TurnedTrajectory turned;
    if (turn_replay) {
      const Eigen::Vector3d& key = table.offset(match->index);
      const double angle = std::remainder(
          std::atan2(offset->y(), offset->x()) - std::atan2(key.y(), key.x()), 2.0 * M_PI);
      turned = st::turn_trajectory(table.trajectory(match->index).q, table_close[entry],
                                   table_centre[entry], seen.centroid, angle);
    }
    st::TrialSetup setup{training.front(),
                         at,
                         yaw,
                         false,
                         false,
                         turn_replay ? &turned.q : &table.trajectory(match->index).q,
                         table_close[entry]};
    const st::TrialResult r = st::run_trial(setup, topt, gravity, trial_rng);
    record(trials + i, 2, *training.front(), yaw, r);
    ++autonomous_done;
    autonomous_lifts += r.lifted ? 1 : 0;
    if (r.seen) {
      trial_pngs.push_back(perception::encode_png(r.after.empty() ? r.before : r.after));
      trial_captions.push_back(
          fmt::format("autonomous yaw {:.0f}: {}", yaw, r.lifted ? "lifted" : "failed"));
    }
    progress.update(2 * trials + 1 + i);
  }
  complete = complete && !ctx.stop_requested;
  progress.finish(complete ? "done" : "stopped");

  // Scores: pooled over the voxels of the training objects and of the novel ones.
  gc::LabelScore train_score, novel_score, no_handle_score;
  nlohmann::json per_object = nlohmann::json::array();
  auto add = [](gc::LabelScore& a, const gc::LabelScore& b) {
    a.true_positive += b.true_positive, a.false_positive += b.false_positive;
    a.false_negative += b.false_negative, a.true_negative += b.true_negative;
  };
  for (const Scored& s : scored) {
    if (s.training) {
      add(train_score, s.score);
    } else if (s.has_handle) {
      add(novel_score, s.score);
    } else {
      add(no_handle_score, s.score);
    }
    if (!s.training) {
      per_object.push_back({{"name", s.name},
                            {"has_handle", s.has_handle},
                            {"precision", s.score.precision()},
                            {"recall", s.score.recall()},
                            {"called_handle_fraction",
                             double(s.score.true_positive + s.score.false_positive) /
                                 std::max(1, s.score.true_positive + s.score.false_positive +
                                                 s.score.false_negative + s.score.true_negative)}});
    }
  }
  const bool scored_any = classifier.trained();
  auto or_null = [](bool ok, double v) { return ok ? nlohmann::json(v) : nlohmann::json(nullptr); };

  nlohmann::json out =
      clock.summary_header("scaffolding", c.get_int("seed"), complete, sim_seconds);
  out["gravity_samples"] = samples.size();
  out["gravity_force_rel_error"] = table_one ? nlohmann::json(table_one->force_mean) : nullptr;
  out["gravity_moment_rel_error"] = table_one ? nlohmann::json(table_one->moment_mean) : nullptr;
  out["guided_trials"] = guided_done;
  out["guided_lifts"] = guided_lifts;
  out["guided_lift_success_rate"] =
      or_null(guided_done > 0, double(guided_lifts) / std::max(1, guided_done));
  out["unguided_trials"] = unguided_done;
  out["unguided_lift_success_rate"] =
      or_null(unguided_done > 0, double(unguided_lifts) / std::max(1, unguided_done));
  out["trials_aborted"] = aborted;
  out["trials_physics_failed"] = physics_failed;
  out["first_touch_on_handle_fraction"] =
      or_null(touch_total > 0, double(touch_on_handle) / std::max(1, touch_total));
  out["classifier_interactions"] = classifier.interactions();
  out["classifier_labels"] = true_labels ? "true_handle_diagnostic" : "first_touch";
  out["handle_precision_train"] = or_null(scored_any, train_score.precision());
  out["handle_recall_train"] = or_null(scored_any, train_score.recall());
  out["handle_precision_novel"] = or_null(scored_any, novel_score.precision());
  out["handle_recall_novel"] = or_null(scored_any, novel_score.recall());
  out["false_handle_fraction_no_handle"] = or_null(scored_any, no_handle_score.false_fraction());
  out["lookup_entries"] = table.size();
  out["autonomous_trials"] = autonomous_done;
  out["autonomous_lift_success"] = autonomous_lifts;
  out["objects"] = per_object;
  out["objects_skipped"] = skipped;
  ctx.folder.write_json("summary.json", out);
  core::SeriesTable series({"sample", "R00", "R01", "R02", "R10", "R11", "R12", "R20", "R21", "R22",
                            "fx", "fy", "fz", "mx", "my", "mz"});
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& s = samples[i];
    series.add_row({static_cast<double>(i), s.R_BS(0, 0), s.R_BS(0, 1), s.R_BS(0, 2), s.R_BS(1, 0),
                    s.R_BS(1, 1), s.R_BS(1, 2), s.R_BS(2, 0), s.R_BS(2, 1), s.R_BS(2, 2),
                    s.force.x(), s.force.y(), s.force.z(), s.moment.x(), s.moment.y(),
                    s.moment.z()});
  }
  ctx.folder.write_text("series.csv", series.to_csv());
  ctx.folder.write_text("trials.csv", trial_table.to_csv());

  // report.html: Table I, Fig. 2-7 counterparts.
  report::Report r("Ontogeny: learning to grasp with parental scaffolding (paper 003)");
  r.add_paragraph(fmt::format(
      "Seed {}. Gravity scan: {} postures, noise {} N / {} N m; eq. 1 by two-fold "
      "cross-validation with {} repeats. {} guided trials ({} lifted) and {} unguided centre "
      "grasps ({} lifted); {} aborted for force, {} physics failures. Classifier from {} "
      "guided lifts; {} of {} autonomous lifts.",
      c.get_int("seed"), samples.size(), c.get_double("gravity.force_noise"),
      c.get_double("gravity.moment_noise"), cv.repeats, guided_done, guided_lifts, unguided_done,
      unguided_lifts, aborted, physics_failed, classifier.interactions(), autonomous_lifts,
      autonomous_done));
  if (table_one) {
    r.add_heading("Table I: relative errors on the test folds, percent (mean / std)");
    std::vector<std::vector<std::string>> rows;
    const char* axes[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
      rows.push_back({axes[a], pct(table_one->force[a].mean), pct(table_one->force[a].stddev),
                      pct(table_one->moment[a].mean), pct(table_one->moment[a].stddev)});
    }
    r.add_table({"axis", "force mean", "force std", "moment mean", "moment std"}, rows,
                "Paper: a few percent for force, somewhat more for moment (Table I).");
    auto histogram_series = [](const gc::ErrorHistogram& h, const char* label) {
      report::Series s{.label = label};
      for (std::size_t i = 0; i < h.fraction.size(); ++i) {
        s.x.push_back(100.0 * (i + 0.5) * h.bin_width());
        s.y.push_back(h.fraction[i]);
      }
      return s;
    };
    r.begin_row();
    r.add_line_chart("Fig. 2 (left): E^F, axis-averaged force error",
                     {.label = "relative error, %"}, {.label = "fraction", .min = 0.0},
                     {histogram_series(table_one->force_histogram, "E^F")});
    r.add_line_chart("Fig. 2 (right): E^M, axis-averaged moment error",
                     {.label = "relative error, %"}, {.label = "fraction", .min = 0.0},
                     {histogram_series(table_one->moment_histogram, "E^M")});
    r.end_row();
  }
  r.add_heading("Fig. 3: trials in the range image (object red, first touch yellow) and after");
  r.begin_row();
  for (std::size_t i = 0; i < trial_pngs.size(); ++i) {
    r.add_image(trial_captions[i], trial_pngs[i], "image/png");
  }
  r.end_row();
  if (classifier.trained()) {
    auto bins = [&](const std::vector<double>& h) {
      std::vector<double> x;
      for (std::size_t i = 0; i < h.size(); ++i) x.push_back((i + 0.5) / h.size());
      return x;
    };
    const auto pH = classifier.p_handle(), pB = classifier.p_body();
    r.add_line_chart(true_labels ? "Fig. 4-5: p_H (true handle voxels: the diagnostic) and p_B"
                                 : "Fig. 4-5: p_H (first-touch voxels) and p_B (the rest)",
                     {.label = "distance / delta"}, {.label = "share", .min = 0.0},
                     {{.label = "p_H", .x = bins(pH), .y = pH, .color = "#d55e00"},
                      {.label = "p_B", .x = bins(pB), .y = pB, .color = "#0072b2"}});
    std::vector<std::vector<std::string>> rows;
    for (const Scored& s : scored) {
      rows.push_back({s.name, s.training ? "training" : "novel", s.has_handle ? "yes" : "no",
                      fmt::format("{:.2f}", s.score.precision()),
                      fmt::format("{:.2f}", s.score.recall()),
                      fmt::format("{:.3f}", s.score.false_fraction())});
    }
    r.add_table({"object", "set", "handle", "precision", "recall", "false handle fraction"}, rows,
                "Fig. 6: voxels called handle against the handle geoms (ground truth by a ray "
                "per range pixel).");
    r.add_heading(
        "Fig. 6: handle voxels found (yellow), missed (green), false (magenta), body (red)");
    r.begin_row();
    for (const Scored& s : scored) r.add_image(s.name, s.png, "image/png");
    r.end_row();
  }
  r.add_paragraph(
      fmt::format("Fig. 7: {} of {} autonomous lifts with the lookup table ({} "
                  "entries); the paper: 4 of 5.",
                  autonomous_lifts, autonomous_done, table.size()));
  r.write(ctx.folder.file("report.html"));
  return complete;
}

}  // namespace ontogeny::experiments
