#include "experiments/scaffolding/scaffolding_experiment.h"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <optional>
#include <random>

#include "body/body.h"
#include "core/progress.h"
#include "experiments/scaffolding/scaffolding_results.h"
#include "experiments/scaffolding/scaffolding_settings.h"
#include "experiments/scaffolding/scaffolding_trial.h"
#include "learning/scaffolding/gravity_compensation.h"
#include "learning/scaffolding/handle_classifier.h"
#include "sim/object_file.h"
#include "sim/scaffolding_platform.h"

namespace ontogeny::experiments {

namespace n = sim::scaffolding_names;
namespace gc = learning::scaffolding;
namespace st = scaffolding;
using st::ScaffoldingResults;
using st::ScaffoldingSettings;

core::ConfigSchema ScaffoldingExperiment::schema() const {
  return core::declare_keys<ScaffoldingSettings>();
}

namespace {

struct NamedObject {
  sim::ObjectModel model;
  bool training = false;
};

// Every object the run uses, training mugs first. Throws sim::ModelError naming the file.
std::vector<NamedObject> load_objects(const ScaffoldingSettings& s) {
  std::vector<NamedObject> out;
  for (const std::string& name : s.training) {
    out.push_back({sim::load_object_file(sim::objects_dir() / (name + ".xml")), true});
  }
  for (const std::string& name : s.novel) {
    out.push_back({sim::load_object_file(sim::objects_dir() / (name + ".xml")), false});
  }
  if (!s.extra_dir.empty()) {
    for (const auto& file : sim::list_object_files(s.extra_dir)) {
      out.push_back({sim::load_object_file(file), false});
    }
  }
  return out;
}

}  // namespace

void ScaffoldingExperiment::validate(const core::Config& c) const {
  const ScaffoldingSettings s = core::read_keys<ScaffoldingSettings>(c);
  std::vector<NamedObject> objects;
  try {
    objects = load_objects(s);
  } catch (const sim::ModelError& e) {
    throw core::ConfigError(e.what());
  }
  if (objects.empty()) throw core::ConfigError("objects: no objects to perceive");
  // Each object in the platform, as a trial places it: an object file whose geoms name a class
  // the platform lacks, say, compiles alone but not there.
  for (const NamedObject& o : objects) {
    require_model_builds([&] {
      sim::ScaffoldingPlatformParams params = s.trial.platform;
      params.objects = {{o.model, s.object_position(), s.yaw_min}};
      sim::make_scaffolding_platform(params);
    });
  }
  core::require_valid(s.scan, "gravity.");
  if (s.training.empty()) {
    throw core::ConfigError("objects.training: at least one training mug is needed");
  }
  if (s.yaw_min > s.yaw_max) {
    throw core::ConfigError("guided.yaw_min must not exceed guided.yaw_max");
  }
}

std::unique_ptr<Results> ScaffoldingExperiment::make_results(const core::Config& c) const {
  return std::make_unique<ScaffoldingResults>(core::read_keys<ScaffoldingSettings>(c));
}

namespace {

// A successful guided lift: the robot's experience.
struct GuidedLift {
  st::TrialResult result;
  std::string object;
  bool touched = false;  // a first touch was detected: the classifier learns from it
};

// A trial's first-touch points, and those on a handle geom (ground truth).
struct Touch {
  int points = 0, on_handle = 0;
};

// The protocol's phases, in the order they run, over one run's objects, random stream, learned
// gravity model, classifier and lookup table. Each phase fills `out` as it goes, so a stop or a
// physics failure leaves in it what was measured.
class Protocol {
 public:
  Protocol(const RunContext& ctx, ScaffoldingResults& out)
      : ctx_(ctx),
        out_(out),
        s_(out.settings),
        rng_(static_cast<std::uint64_t>(s_.seed)),
        objects_(load_objects(s_)),
        topt_(s_.trial_options()),
        at_(s_.object_position()),
        yaw_draw_(s_.yaw_min, s_.yaw_max),
        classifier_(s_.classifier) {
    for (const NamedObject& o : objects_) (o.training ? training_ : novel_).push_back(&o.model);
  }

  // 1. The gravity scan (Sec. II-B.2): the arm rests at each posture of the grid and the
  // sensor's reading, plus noise, is stored with the sensor's orientation from the kinematics.
  void gravity_scan() {
    const std::vector<Eigen::VectorXd> poses = gc::gravity_scan_poses(s_.scan);
    std::normal_distribution<double> force_noise(0.0, s_.force_noise);
    std::normal_distribution<double> moment_noise(0.0, s_.moment_noise);
    out_.samples.reserve(poses.size());
    auto body = sim::make_scaffolding_platform(s_.trial.platform);
    const SimTimeKeeper time(out_.sim_seconds, *body);
    core::Progress progress("scaffolding: gravity scan", static_cast<int>(poses.size()),
                            ctx_.show_progress);
    for (std::size_t i = 0; i < poses.size() && !ctx_.stop_requested; ++i) {
      body->world().set_joint_positions(n::kArm, poses[i]);
      body->advance(s_.settle_seconds);
      const body::ForceTorqueReading r = body->force_torque(n::kWristForceTorque);
      gc::GravitySample sample;
      sample.R_BS = r.R_BS;
      for (int k = 0; k < 3; ++k) {
        sample.force[k] = r.force[k] + force_noise(rng_);
        sample.moment[k] = r.moment[k] + moment_noise(rng_);
      }
      out_.samples.push_back(sample);
      if (i % 50 == 0) progress.update(static_cast<int>(i));
    }
    progress.finish();
  }

  // Table I and Fig. 2: two-fold cross-validation of eq. 1; then eq. 1 fitted to every sample,
  // the model the trials compensate the sensor's reading with.
  void fit_gravity() {
    const gc::CrossValidationOptions cv = stoppable(s_.cross_validation(), ctx_.stop_requested);
    if (out_.samples.size() >= 2 && !ctx_.stop_requested.was_requested()) {
      gc::GravityCrossValidation table = gc::cross_validate_gravity(out_.samples, cv);
      if (!table.stopped) out_.table_one = std::move(table);  // a stopped one is not Table I
    }
    gravity_ = out_.samples.empty() ? gc::GravityModel::fit({gc::GravitySample{}}, cv.fit)
                                    : gc::GravityModel::fit(out_.samples, cv.fit);
  }

  // 2. Guided and unguided trials over the training mugs in varied orientations: per pair one
  // orientation, the guided trial first.
  void guided_trials() {
    const int trials = s_.guided_trials;
    progress_.emplace("scaffolding: trials", 2 * trials + s_.autonomous_trials + 1,
                      ctx_.show_progress);
    for (int i = 0; i < trials && !ctx_.stop_requested; ++i) {
      const sim::ObjectModel& model = *training_[static_cast<std::size_t>(i) % training_.size()];
      const double yaw = yaw_draw_(rng_);
      for (int condition = st::kGuided; condition >= st::kUnguided && !ctx_.stop_requested;
           --condition) {
        guided_trial(i, condition, model, yaw);
      }
    }
  }

  // 3. The classifier from the first-touch points of the successful guided lifts (eq. 2).
  void train_classifier() {
    for (const GuidedLift& g : guided_ok_) {
      if (!g.touched) continue;
      // The diagnostic reads the ground truth that is otherwise kept for scoring only.
      const std::vector<bool>& labels =
          s_.diagnostic_true_labels ? g.result.true_handle : g.result.first_touch;
      const std::vector<bool> truncated = barred(g.result);
      if (s_.on_points) {
        classifier_.add_interaction({g.result.points, labels, truncated});
      } else {
        const gc::VoxelCloud v = gc::voxelize(g.result.points, s_.voxel);
        classifier_.add_interaction(
            {v.centres, gc::voxel_labels(v, labels), cube_labels(v, truncated)});
      }
    }
    out_.classifier_interactions = classifier_.interactions();
    out_.classifier_trained = classifier_.trained();
    out_.p_handle = classifier_.p_handle();
    out_.p_body = classifier_.p_body();
  }

  // The trained classifier scored on the guided lifts it learned from and on each novel object,
  // perceived in an orientation of its own.
  void score_objects() {
    if (classifier_.trained()) {
      for (const GuidedLift& g : guided_ok_) {
        if (g.touched) out_.scored.push_back(score(g.object, true, true, g.result));
      }
      for (const sim::ObjectModel* model : novel_) {
        if (ctx_.stop_requested) break;
        const st::TrialSetup setup{model, at_, yaw_draw_(rng_), false, true};
        std::mt19937_64 trial_rng(rng_());
        const st::TrialResult r = run_trial(setup, trial_rng);
        if (r.stopped) break;
        if (!r.seen) {
          skip_unseen(*model, "skipped");
          continue;
        }
        out_.scored.push_back(score(model->name, false, model->has_handle(), r));
      }
    }
    progress_->update(2 * s_.guided_trials);
  }

  // 4. The lookup table of the training mug's guided lifts (Sec. III-C): each keyed by the
  // offset of its largest first-touch region (or, ours, classifier-called handle region) from
  // the perceived centre.
  void build_lookup_table() {
    const bool by_classifier = s_.table_key == "classifier";
    for (const GuidedLift& g : guided_ok_) {
      if (g.object != training_.front()->name) continue;
      if (by_classifier ? !classifier_.trained() : !g.touched) continue;
      const gc::VoxelCloud v = gc::voxelize(g.result.points, s_.voxel);
      const std::vector<bool> grasped = by_classifier ? handle_cubes(g.result, v)
                                                      : gc::voxel_labels(v, g.result.first_touch);
      const auto offset = gc::largest_region_offset(v.centres, grasped, region_link());
      if (!offset) continue;
      table_.add(*offset, {0.01, s_.measured_replay
                                     ? st::measured_replay(g.result.trajectory, g.result.measured,
                                                           g.result.close_step)
                                     : g.result.trajectory});
      table_close_.push_back(g.result.close_step);
      table_centre_.push_back(g.result.centroid);
    }
    out_.lookup_entries = table_.size();
  }

  // The autonomous lifts of the training mug in new orientations, by the lookup table.
  void autonomous_lifts() {
    for (int i = 0; i < s_.autonomous_trials && table_.size() > 0 && classifier_.trained() &&
                    !ctx_.stop_requested;
         ++i) {
      autonomous_lift(i);
    }
  }

  // Whether the protocol ran to its end.
  bool finish() {
    const bool complete = !ctx_.stop_requested;
    if (progress_) progress_->finish(complete ? "done" : "stopped");
    return complete;
  }

 private:
  // Runs one trial on a fresh platform; its simulated time joins the run's, once per trial in
  // the order the trials run.
  // A trial that a stop request ended (`stopped`) is not counted by its caller.
  st::TrialResult run_trial(st::TrialSetup setup, std::mt19937_64& trial_rng) {
    setup.stop_requested = ctx_.stop_requested.as_callback();
    st::TrialResult r = st::run_trial(setup, topt_, *gravity_, trial_rng);
    out_.sim_seconds += r.sim_seconds;
    return r;
  }

  // One guided (condition 1) or unguided (condition 0) trial of pair `i`.
  void guided_trial(int i, int condition, const sim::ObjectModel& model, double yaw) {
    const st::TrialSetup setup{&model, at_, yaw, condition == st::kGuided};
    std::mt19937_64 trial_rng(rng_());
    const st::TrialResult r = run_trial(setup, trial_rng);
    if (r.stopped) return;
    const Touch touch = record(i, condition, model, yaw, r);
    if (r.seen) {
      if (condition == st::kGuided) {
        ++out_.guided_done;
        out_.guided_lifts += r.lifted ? 1 : 0;
        if (r.lifted) {
          out_.touch_total += touch.points;
          out_.touch_on_handle += touch.on_handle;
          guided_ok_.push_back({r, model.name, touch.points > 0});
        }
      } else {
        ++out_.unguided_done;
        out_.unguided_lifts += r.lifted ? 1 : 0;
      }
      keep_images(condition, model, yaw, r);
    }
    progress_->update(2 * i + (1 - condition),
                      fmt::format("trial {}/{}: {} lifts guided, {} unguided", i + 1,
                                  s_.guided_trials, out_.guided_lifts, out_.unguided_lifts));
  }

  // Fig. 3: the range images of the first seen trials (ten, and the last one's after image).
  void keep_images(int condition, const sim::ObjectModel& model, double yaw,
                   const st::TrialResult& r) {
    if (out_.trial_images.size() >= 10) return;
    out_.trial_images.push_back(
        {fmt::format("{} {} yaw {:.0f}: {}", condition ? "guided" : "unguided", model.name, yaw,
                     r.lifted ? "lifted" : "failed"),
         r.before});
    if (!r.after.empty()) out_.trial_images.push_back({"after the lift", r.after});
  }

  // One autonomous lift (`i` from 0): the mug perceived in a new orientation, its largest
  // classifier-called handle region looked up in the table, the nearest entry's trajectory
  // replayed.
  void autonomous_lift(int i) {
    const sim::ObjectModel& mug = *training_.front();
    const int index = s_.guided_trials + i;
    const double yaw = yaw_draw_(rng_);
    std::mt19937_64 trial_rng(rng_());
    const st::TrialSetup look{&mug, at_, yaw, false, true};
    const st::TrialResult seen = run_trial(look, trial_rng);
    if (seen.stopped || !seen.seen) return;
    const gc::VoxelCloud v = gc::voxelize(seen.points, s_.voxel);
    const auto offset =
        gc::largest_region_offset(v.centres, handle_cubes(seen, v), region_link());
    if (!offset) {
      ++out_.autonomous_done;  // no handle found: no trajectory to choose, a failed lift
      record(index, st::kAutonomous, mug, yaw, seen);
      return;
    }
    const int entry = table_.nearest(*offset)->index;
    st::TurnedTrajectory turned;
    if (s_.turn_replay) turned = turned_to_view(entry, *offset, seen.centroid);
    const st::TrialSetup setup{&mug,
                               at_,
                               yaw,
                               false,
                               false,
                               s_.turn_replay ? &turned.q : &table_.trajectory(entry).q,
                               table_close_[static_cast<std::size_t>(entry)]};
    const st::TrialResult r = run_trial(setup, trial_rng);
    if (r.stopped) return;
    record(index, st::kAutonomous, mug, yaw, r);
    ++out_.autonomous_done;
    out_.autonomous_lifts += r.lifted ? 1 : 0;
    if (r.seen) {
      out_.trial_images.push_back(
          {fmt::format("autonomous yaw {:.0f}: {}", yaw, r.lifted ? "lifted" : "failed"),
           r.after.empty() ? r.before : r.after});
    }
    progress_->update(2 * s_.guided_trials + 1 + i);
  }

  // Table entry `entry`'s set-points turned about the object's vertical by the azimuth from the
  // entry's key to the new view's `offset`, and moved to the new view's `centre`.
  st::TurnedTrajectory turned_to_view(int entry, const Eigen::Vector3d& offset,
                                      const Eigen::Vector3d& centre) const {
    const Eigen::Vector3d& key = table_.offset(entry);
    const double angle = std::remainder(
        std::atan2(offset.y(), offset.x()) - std::atan2(key.y(), key.x()), 2.0 * M_PI);
    const auto e = static_cast<std::size_t>(entry);
    return st::turn_trajectory(table_.trajectory(entry).q, table_close_[e], table_centre_[e],
                               centre, angle);
  }

  // A trial's row of trials.csv and its counts; an object out of view is reported and skipped.
  Touch record(int index, int condition, const sim::ObjectModel& model, double yaw,
               const st::TrialResult& r) {
    Touch t;
    for (std::size_t i = 0; i < r.first_touch.size(); ++i) {
      if (!r.first_touch[i]) continue;
      ++t.points;
      t.on_handle += r.true_handle[i] ? 1 : 0;
    }
    const auto object = std::find_if(objects_.begin(), objects_.end(), [&](const NamedObject& o) {
      return o.model.name == model.name;
    });
    out_.trials.add_row({double(index), double(condition), double(object - objects_.begin()), yaw,
                         r.seen ? 1.0 : 0.0, r.touched ? 1.0 : 0.0, r.lifted ? 1.0 : 0.0,
                         r.aborted ? 1.0 : 0.0, r.table_seen,
                         r.load_gain, r.rise_true, double(t.points),
                         t.points ? double(t.on_handle) / t.points : std::nan("")});
    out_.aborted += r.aborted ? 1 : 0;
    if (!r.seen) skip_unseen(model, "trial skipped");
    return t;
  }

  void skip_unseen(const sim::ObjectModel& model, const char* what) {
    fmt::print(stderr,
               "scaffolding: warning: object '{}' at ({}, {}) is outside the range camera's "
               "view; {}\n",
               model.name, at_.x(), at_.y(), what);
    out_.skipped.push_back(model.name);
  }

  // The points of a perceived view that the classifier bars (classifier.occlusion), or none.
  std::vector<bool> barred(const st::TrialResult& r) const {
    if (s_.occlusion == "none") return {};
    if (s_.occlusion == "occluders") return r.occluded;
    std::vector<bool> out(r.points.size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = r.occluded[i] || r.cut[i];
    return out;
  }

  // The cubes of `v` (a voxelization of view `r`'s points) that the classifier calls handle.
  std::vector<bool> handle_cubes(const st::TrialResult& r, const gc::VoxelCloud& v) const {
    const std::vector<bool> truncated = barred(r);
    if (s_.on_points) return gc::voxel_labels(v, classifier_.handle_labels(r.points, truncated));
    return classifier_.handle_labels(v.centres, cube_labels(v, truncated));
  }

  // Point flags as cube flags (a cube is flagged when one of its points is); none stays none.
  static std::vector<bool> cube_labels(const gc::VoxelCloud& v, const std::vector<bool>& flags) {
    return flags.empty() ? flags : gc::voxel_labels(v, flags);
  }

  // Classifies one perceived object and scores it against the handle geoms.
  st::ScoredObject score(const std::string& name, bool training, bool has_handle,
                         const st::TrialResult& r) const {
    const gc::VoxelCloud v = gc::voxelize(r.points, s_.voxel);
    const std::vector<bool> truth = gc::voxel_labels(v, r.true_handle);
    const std::vector<bool> predicted = handle_cubes(r, v);
    st::ScoredObject out{name,     training, has_handle, gc::score_labels(predicted, truth),
                         r.before, {},       {}};
    const std::vector<bool> occluded = gc::voxel_labels(v, r.occluded);
    for (std::size_t k = 0; k < occluded.size(); ++k) {
      out.occluded_voxels += occluded[k] ? 1 : 0;
      out.occluded_handle_voxels += occluded[k] && truth[k] ? 1 : 0;
    }
    for (std::size_t i = 0; i < r.points.size() && i < r.pixels.size(); ++i) {
      const auto k = static_cast<std::size_t>(v.voxel_of[i]);
      out.pixels.push_back(r.pixels[i]);
      out.labels.push_back((truth[k] ? 2 : 0) + (predicted[k] ? 1 : 0));
    }
    return out;
  }

  // Voxels this near belong to one region (the lookup table's keys).
  double region_link() const { return 1.5 * s_.voxel; }

  const RunContext& ctx_;
  ScaffoldingResults& out_;
  const ScaffoldingSettings& s_;
  std::mt19937_64 rng_;  // every draw of the run, in the order the phases make them
  const std::vector<NamedObject> objects_;
  std::vector<const sim::ObjectModel*> training_, novel_;
  const st::TrialOptions topt_;
  const Eigen::Vector3d at_;
  std::uniform_real_distribution<double> yaw_draw_;
  std::optional<gc::GravityModel> gravity_;
  std::optional<core::Progress> progress_;  // the trials'
  std::vector<GuidedLift> guided_ok_;       // successful guided lifts
  gc::HandleClassifier classifier_;
  gc::GraspLookupTable table_{gc::LookupKey::kAzimuth};
  std::vector<int> table_close_;               // each entry's close step
  std::vector<Eigen::Vector3d> table_centre_;  // each entry's perceived object centre
};

}  // namespace

bool ScaffoldingExperiment::run(const RunContext& ctx, Results& results) const {
  Protocol protocol(ctx, results_as<ScaffoldingResults>(results));
  protocol.gravity_scan();
  protocol.fit_gravity();
  protocol.guided_trials();
  protocol.train_classifier();
  protocol.score_objects();
  protocol.build_lookup_table();
  protocol.autonomous_lifts();
  return protocol.finish();
}

}  // namespace ontogeny::experiments
