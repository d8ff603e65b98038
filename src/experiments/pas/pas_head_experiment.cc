#include "experiments/pas/pas_head_experiment.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <random>

#include "body/motion.h"
#include "core/progress.h"
#include "experiments/pas/nao_world.h"
#include "learning/pas/exploration.h"
#include "learning/pas/feature_predictor.h"
#include "learning/pas/motion_lead.h"
#include "learning/pas/pas.h"
#include "perception/color_blobs.h"
#include "report/report.h"
#include "sim/nao_platform.h"
#include "sim/scripted_person.h"

namespace ontogeny::experiments {

namespace names = sim::nao_names;
using learning::pas::PredictiveActionSelector;

core::ConfigSchema PasHeadExperiment::schema() const {
  core::ConfigSchema s = common_schema();
  nao_world::add_platform_keys(s);
  s.add_double("exploration.amplitude", 0.2, 0.01, 0.5,
               "l: excursion of each DOF, radians (0.2 from held-out seeds 11-15: 0.1 "
               "tracked slower, with 2-5x the residual error)")
      .add_int("exploration.steps", 9, 2, 100, "samples per excursion after home (20 Hz)")
      .add_int("smp.epochs", 3000, 10, 100000, "SMP training epochs (Adam, full batch)")
      .add_double("smp.learning_rate", 0.02, 1e-5, 1.0, "SMP Adam learning rate")
      .add_int("trfp.trajectories", 6, 1, 100, "cup trajectories the TRFP learns from")
      .add_int("trfp.epochs", 3000, 10, 100000, "TRFP training epochs")
      .add_double("pas.kappa", 15.0, 0.5, 100.0,
                  "prediction length factor (paper: 15 for the head)")
      .add_double("tracking.seconds", 30.0, 2.0, 600.0, "length of the tracking phase, s")
      .add_double("evading.seconds", 8.0, 1.0, 600.0, "length of the evading phase, s")
      .add_double("tracking.lead_steps", 4.0, 0.0, 20.0,
                  "act on the cup where its own motion puts it this many 20 Hz cycles ahead "
                  "(0: the paper's PAS, which acts on where the cup is; 4 from held-out seeds "
                  "11-15: 5 and more trade the residual error for speed, 8 oscillates)")
      .add_double("tracking.settle_seconds", 0.5, 0.0, 5.0,
                  "a rest counts toward the residual error after this long, s");
  return s;
}

namespace {

using nao_world::platform_params;
using nao_world::seconds_since;

// v_f: the cup's centroid in the image, normalised to [0, 1] on both axes.
std::optional<Eigen::VectorXd> observe_cup(body::Body& body) {
  const body::ImageRGB img = body.capture_rgb(names::kTopCamera);
  const auto blobs = perception::find_color_blobs(img, nao_world::cup_colour(), 8);
  if (blobs.empty()) return std::nullopt;
  return nao_world::blob_feature(blobs.front(), img.width, img.height, /*with_size=*/false);
}

// Ground truth for scoring: where the cup's centre projects, normalised; nullopt if behind.
std::optional<Eigen::Vector2d> true_feature(const sim::MujocoBody& body, int w, int h) {
  const auto px = body.world().project_to_pixels(names::kTopCamera,
                                                 body.world().body_position(names::kCupBody));
  if (!px) return std::nullopt;
  return Eigen::Vector2d(px->x() / w, px->y() / h);
}

// The point of `box` that projects nearest the image centre (the experimenter puts the cup where
// the robot looks).
Eigen::Vector3d point_in_view_centre(const sim::MujocoBody& body, const sim::PositionBox& box,
                                     int w, int h) {
  Eigen::Vector3d best = box.lo;
  double best_d = INFINITY;
  for (int i = 0; i <= 10; ++i) {
    for (int j = 0; j <= 10; ++j) {
      for (int k = 0; k <= 4; ++k) {
        const Eigen::Vector3d p =
            box.lo + (box.hi - box.lo).cwiseProduct(Eigen::Vector3d(i / 10.0, j / 10.0, k / 4.0));
        const auto px = body.world().project_to_pixels(names::kTopCamera, p);
        if (!px) continue;
        const double d = (*px - Eigen::Vector2d(w / 2.0, h / 2.0)).norm();
        if (d < best_d) {
          best_d = d;
          best = p;
        }
      }
    }
  }
  return best;
}

}  // namespace

void PasHeadExperiment::validate(const core::Config& c) const {
  if (const std::string problem = platform_params(c).validate(); !problem.empty()) {
    throw core::ConfigError("robot." + problem);
  }
}

bool PasHeadExperiment::run(const LegacyRunContext& ctx) {
  const core::Config& c = ctx.config;
  const RunClock clock;
  require_plotting_library();  // fail before simulating, not after
  ctx.folder.remove_stale({"summary.json", "series.csv", "report.html"});
  std::mt19937_64 rng(static_cast<std::uint64_t>(c.get_int("seed")));
  auto body = sim::make_nao_platform(platform_params(c));
  const int w = 320, h = 240;
  const double dt = 0.05;  // 20 Hz: the paper's sampling and PAS update rate
  const std::string head = names::kHead;
  nlohmann::json summary;
  core::SeriesTable series({"t", "phase", "true_error", "observed_error", "seen", "resting",
                            "hidden_behind_occluder", "head_0", "head_1"});
  bool complete = true;

  // The scene: cup in front where the resting head looks; occluder out of the way for now.
  const sim::PositionBox front{{0.35, -0.35, 0.05}, {0.75, 0.25, 0.45}};
  const Eigen::Vector3d cup_home = point_in_view_centre(*body, front, w, h);
  body->world().set_mocap_position(names::kCupBody, cup_home);
  const Eigen::Vector3d occluder_away(3.0, 3.0, 0.3);
  body->world().set_mocap_position(names::kOccluderBody, occluder_away);
  body->world().set_mocap_position(names::kPersonMarkerBody, Eigen::Vector3d(3.0, -3.0, 0.3));
  const Eigen::VectorXd home = body->joint_positions(head);
  auto observe = [&] { return observe_cup(*body); };

  // 1. Constrained exploration and the SMP.
  learning::pas::ExplorationOptions explore;
  explore.amplitude = c.get_double("exploration.amplitude");
  explore.steps = static_cast<int>(c.get_int("exploration.steps"));
  const auto exploration = learning::pas::explore_constrained(*body, head, home, observe, explore);

  // Table I, SMP head: N_IO = 2 + N, 5, 5; tau 7, 20, 20.
  const auto smp_cfg = nao_world::table_one_network(2 + body->joint_group(head).size(), 5, 5);
  const auto smp_train = nao_world::training_options(c, "smp");
  const auto t_smp = std::chrono::steady_clock::now();
  learning::pas::PasOptions pas_options;
  pas_options.kappa = c.get_double("pas.kappa");
  PredictiveActionSelector pas(exploration, smp_cfg, smp_train, rng, pas_options);
  const double smp_seconds = seconds_since(t_smp);
  summary["exploration_samples"] = exploration.samples;
  summary["sequences"] = exploration.sequences.size();
  summary["exploration_feature_missing"] = exploration.feature_missing;
  summary["mtrnn_train_seconds"] = smp_seconds;
  summary["mtrnn_final_loss"] = pas.training().loss_per_epoch.back();
  summary["smp_recall_error"] = pas.recall_error();
  body::move_joints(*body, head, home);

  // 2. The TRFP learns how the cup moves, from passes watched with the head at rest.
  std::vector<learning::mtrnn::Sequence> trajectories;
  const int n_traj = static_cast<int>(c.get_int("trfp.trajectories"));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < n_traj; ++k) {
    const Eigen::Vector3d a = cup_home + Eigen::Vector3d(0.0, 0.12 * u(rng), 0.08 * u(rng));
    const Eigen::Vector3d b = cup_home + Eigen::Vector3d(0.0, 0.12 * u(rng), 0.08 * u(rng));
    const sim::ScriptedPerson pass(a, {{b, 1.0, 0.0}}, sim::Interpolation::kLinear);
    learning::mtrnn::Sequence seq;
    for (double t = 0.0; t <= pass.total_duration() + 1e-9; t += dt) {
      pass.apply(*body, names::kCupBody, t);
      body->advance(dt);
      if (const auto v = observe()) seq.push_back(*v);
    }
    if (seq.size() >= 5) trajectories.push_back(std::move(seq));
  }
  learning::mtrnn::MtrnnConfig trfp_cfg = smp_cfg;  // Table I, TRFP head: 2, 5, 5; tau 7, 20, 20
  trfp_cfg.io = 2;
  learning::mtrnn::TrainingOptions trfp_train = smp_train;
  trfp_train.epochs = static_cast<int>(c.get_int("trfp.epochs"));
  const learning::pas::FeaturePredictor trfp(trajectories, trfp_cfg, trfp_train, rng);
  summary["trfp_trajectories"] = trajectories.size();
  summary["trfp_final_loss"] = trfp.training().loss_per_epoch.back();

  // 3 and 4. The person's script: random moves about the view, a pass behind the occluder, rests.
  sim::RandomScriptOptions script_options;
  // Random moves on the other side of the view from the occluder.
  const sim::PositionBox person_box{cup_home - Eigen::Vector3d(0.1, 0.02, 0.08),
                                    cup_home + Eigen::Vector3d(0.1, 0.15, 0.08)};
  sim::ScriptedPerson random =
      sim::ScriptedPerson::random_script(rng, person_box, 8, script_options);
  std::vector<sim::Waypoint> legs = random.waypoints();
  // The occluder stands to one side, between the robot and the cup's path there; the cup passes
  // behind it and comes back to rest where the robot first saw it.
  const Eigen::Vector3d camera = body->world().site_position(names::kTopCameraSite);
  const Eigen::Vector3d aside = cup_home + Eigen::Vector3d(0.0, -0.18, 0.0);
  const Eigen::Vector3d occluder = camera + 0.8 * (aside - camera);
  const auto pass = sim::ScriptedPerson::occluder_pass(camera, occluder, 0.1, 0.25, 1.5, 3.0, 1.0);
  legs.insert(legs.end(), pass.begin(), pass.end());
  legs.push_back({cup_home, 1.5, 3.0});
  const sim::ScriptedPerson script(random.start(), legs);

  const Eigen::Vector2d goal(0.5, 0.5);
  const double tracking_seconds =
      std::min(c.get_double("tracking.seconds"), script.total_duration());
  const double evading_seconds = c.get_double("evading.seconds");
  const double settle = c.get_double("tracking.settle_seconds");
  learning::pas::MotionLeadOptions lead_options;
  lead_options.lead_steps = c.get_double("tracking.lead_steps");
  learning::pas::MotionLead lead(lead_options);
  core::Progress progress("pas-head", static_cast<int>((tracking_seconds + evading_seconds) / dt),
                          ctx.show_progress);
  learning::mtrnn::Sequence history;
  int hidden_steps = 0;
  double rest_since = -1.0;
  std::vector<double> residual, occluded;
  std::vector<double> reacquire;
  double hidden_until = -1.0;
  bool waiting_reacquire = false;
  double evade_min = INFINITY;
  int step = 0;
  body->world().set_mocap_position(names::kOccluderBody, occluder);
  for (double t = 0.0; t < tracking_seconds + evading_seconds && !ctx.stop_requested;
       t += dt, ++step) {
    const bool evading = t >= tracking_seconds;
    if (evading) pas.set_alteration(+1.0, +1.0);
    const double ts = evading ? tracking_seconds : t;  // the cup rests during evading
    script.apply(*body, names::kCupBody, evading ? script.total_duration() : t);
    if (evading) {
      // While evading, the person brings the cup back toward where the robot looks.
      body->world().set_mocap_position(names::kCupBody, cup_home);
    }
    const bool moving =
        (script.position_at(ts) - script.position_at(std::max(0.0, ts - dt))).norm() > 1e-6;
    rest_since = moving ? -1.0 : (rest_since < 0 ? t : rest_since);
    const auto seen = observe();
    Eigen::Vector2d v_f;
    if (seen) {
      v_f = lead.lead(*seen);  // where its own motion puts it (learning/pas/motion_lead.h)
      history.push_back(*seen);
      if (history.size() > 10) history.erase(history.begin());
      if (hidden_steps > 0) {
        waiting_reacquire = true;
        hidden_until = t;
      }
      hidden_steps = 0;
    } else {
      ++hidden_steps;
      if (history.size() >= 2) {
        v_f = trfp.predict(history, hidden_steps).back();
      } else {
        v_f = goal;  // nothing to go on: hold still
      }
    }
    const auto truth = true_feature(*body, w, h);
    const double e_true = truth ? (*truth - goal).norm() : NAN;
    const double e_obs = seen ? (*seen - goal).norm() : NAN;
    const bool behind =
        !seen && truth && (truth->array() >= 0).all() && (truth->array() <= 1).all();
    if (!evading) {
      if (rest_since >= 0 && t - rest_since >= settle && seen) residual.push_back(e_true);
      if (behind) occluded.push_back(e_true);
      if (waiting_reacquire && seen && e_obs < 0.05) {
        reacquire.push_back(t - hidden_until);
        waiting_reacquire = false;
      }
    } else if (t - tracking_seconds > 1.0 && truth) {
      evade_min = std::min(evade_min, e_true);
    }
    series.add_row({t, evading ? 1.0 : 0.0, e_true, e_obs, seen ? 1.0 : 0.0, moving ? 0.0 : 1.0,
                    behind ? 1.0 : 0.0, body->joint_positions(head)[0],
                    body->joint_group(head).size() > 1 ? body->joint_positions(head)[1] : NAN});
    const auto& norm = exploration.normaliser;
    const auto decision = pas.select(goal, v_f, norm.normalise(body->joint_positions(head)));
    if (seen) {
      lead.predicted(*seen, v_f, decision.v_f_predicted);
    } else {
      lead.lost();
    }
    body->command_positions(head, norm.joints(decision.p_out));
    body->advance(dt);
    progress.update(step, fmt::format("t {:.1f}s error {:.3f}", t, e_true));
  }
  complete = !ctx.stop_requested;
  progress.finish(complete ? "done" : "stopped");

  const auto mean = nao_world::mean_or_null;
  nlohmann::json out = clock.summary_header("pas-head", c.get_int("seed"), complete, body->time());
  out.update(summary);
  out["tracking_residual_error"] = mean(residual);
  out["tracking_error_occluded"] = mean(occluded);
  out["occluded_steps"] = occluded.size();
  out["reacquire_seconds"] = mean(reacquire);
  out["reacquisitions"] = reacquire.size();
  out["evading_min_distance"] =
      std::isfinite(evade_min) ? nlohmann::json(evade_min) : nlohmann::json(nullptr);
  ctx.folder.write_json("summary.json", out);
  ctx.folder.write_text("series.csv", series.to_csv());

  report::Report r("Ontogeny: PAS head control (paper 002)");
  r.add_paragraph(fmt::format("Seed {}. {} exploration samples in {} sequences; SMP loss {:.2g}.",
                              c.get_int("seed"), exploration.samples, exploration.sequences.size(),
                              pas.training().loss_per_epoch.back()));
  r.add_line_chart(
      "Fig. 3: visual error while tracking, then evading", {.label = "time, s"},
      {.label = "normalised visual error", .min = 0.0, .max = 1.0},
      {{.label = "true error", .x = series.column("t"), .y = series.column("true_error")},
       {.label = "cup hidden behind the occluder",
        .x = series.column("t"),
        .y = series.column("hidden_behind_occluder"),
        .dashed = true},
       {.label = "cup resting",
        .x = series.column("t"),
        .y = series.column("resting"),
        .dashed = true}},
      fmt::format("Tracking until {:.0f} s, then evading. The axis stops at 1: beyond "
                  "about 0.71 the cup is outside the view. Paper: 1-2% residual error "
                  "once the cup rests; tracking survives an occlusion.",
                  tracking_seconds));
  r.write(ctx.folder.file("report.html"));
  return complete;
}

}  // namespace ontogeny::experiments
