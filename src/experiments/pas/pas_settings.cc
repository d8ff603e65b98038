#include "experiments/pas/pas_settings.h"

#include "experiments/experiment.h"

namespace ontogeny::experiments::pas {

void bind_platform(core::Keys& k, sim::NaoPlatformParams& robot) {
  k.number("robot.arm_link_scale", robot.arm_link_scale, 0.5, 1.5, "scales upper arm and forearm")
      .names("robot.locked_joints", robot.locked_joints,
             "joints held fixed, unavailable to the learner");
}

void bind_smp_training(core::Keys& k, learning::mtrnn::TrainingOptions& smp) {
  k.integer("smp.epochs", smp.epochs, 10, 100000, "SMP training epochs (Adam, full batch)")
      .number("smp.learning_rate", smp.learning_rate, 1e-5, 1.0, "SMP Adam learning rate");
}

void PasHeadSettings::bind(core::Keys& k) {
  bind_seed(k, seed);
  bind_platform(k, robot);
  k.number("exploration.amplitude", exploration.amplitude, 0.01, 0.5,
           "l: excursion of each DOF, radians (0.2 from held-out seeds 11-15: 0.1 "
           "tracked slower, with 2-5x the residual error)")
      .integer("exploration.steps", exploration.steps, 2, 100,
               "samples per excursion after home (20 Hz)");
  bind_smp_training(k, smp);
  k.integer("trfp.trajectories", trfp_trajectories, 1, 100, "cup trajectories the TRFP learns from")
      .integer("trfp.epochs", trfp_epochs, 10, 100000, "TRFP training epochs")
      .number("pas.kappa", pas.kappa, 0.5, 100.0,
              "prediction length factor (paper: 15 for the head)")
      .number("tracking.seconds", tracking_seconds, 2.0, 600.0,
              "length of the tracking phase, s (at most the person's script)")
      .number("evading.seconds", evading_seconds, 1.0, 600.0, "length of the evading phase, s")
      .number("tracking.lead_steps", lead.lead_steps, 0.0, 20.0,
              "act on the cup where its own motion puts it this many 20 Hz cycles ahead "
              "(0: the paper's PAS, which acts on where the cup is; 4 from held-out seeds "
              "11-15: 5 and more trade the residual error for speed, 8 oscillates)")
      .choice("tracking.hidden_estimate", hidden_estimate, {"trfp", "coast"},
              "the cup while hidden: the TRFP's prediction from the last sightings (paper), or "
              "coasting on the SMP's predicted effect of each head move plus the cup's own "
              "kept motion (eq. 9-10)")
      .number("tracking.settle_seconds", settle_seconds, 0.0, 5.0,
              "a rest counts toward the residual error after this long, s");
}

learning::mtrnn::TrainingOptions PasHeadSettings::trfp_training() const {
  learning::mtrnn::TrainingOptions t = smp;
  t.epochs = trfp_epochs;
  return t;
}

void PasArmSettings::bind(core::Keys& k) {
  bind_seed(k, seed);
  bind_platform(k, robot);
  k.number("exploration.amplitude", exploration.amplitude, 0.01, 0.5,
           "l: excursion of each DOF, radians")
      .integer("exploration.steps", exploration.steps, 2, 100,
               "samples per excursion after home (20 Hz)");
  bind_smp_training(k, smp);
  k.number("pas.kappa", pas.kappa, 0.5, 100.0, "prediction length factor (paper: 8 for the arm)")
      .integer("reaching.trials", trials, 1, 1000, "places the person holds the marker at")
      .number("reaching.trial_seconds", trial_seconds, 1.0, 120.0,
              "time the arm has to reach each place, s (the first is the marker's move)")
      .number("reaching.move_seconds", move_seconds, 0.0, 10.0,
              "how long the person takes to move the marker to the next place, s")
      .number("reaching.target_spread", target_spread, 0.0, 1.5,
              "the person's places are arm-tip positions of postures within this many "
              "radians of home on each free joint (within reach, at varied distances)")
      .number("reaching.min_initial_error", min_initial_error, 0.0, 1.0,
              "a place is used only if the marker there is at least this far (normalised "
              "visual error) from the resting arm tip")
      .integer("reaching.wide_trials", wide_trials, 0, 1000,
               "places of the wide set, reached after the near ones (0: none)")
      .number("reaching.wide_spread", wide_spread, 0.0, 1.5,
              "the wide set's places: postures within this many radians of home per joint")
      .number("reaching.wide_min_initial_error", wide_min_initial_error, 0.0, 1.0,
              "a wide place is used only if the marker there is at least this far from the "
              "resting arm tip")
      .flag("reaching.rest_between", rest_between,
            "the arm goes back to its resting (home) posture before each reach")
      .flag("world.arm_tip_marker", robot.arm_tip_marker_visible,
            "false paints the green arm-tip marker over: the tip is never seen, and the PAS "
            "acts on its predictions alone")
      .flag("world.person_marker", show_person_marker,
            "false: the person never shows the blue marker (no goal is ever seen)")
      .number("reaching.success_error", success_error, 0.01, 1.0,
              "a trial succeeds when its final normalised visual error is at most this "
              "(paper: about 0.2 when the markers are next to each other); scored only "
              "for reaches that start at least twice as far")
      .number("reaching.strict_error", strict_error, 0.01, 1.0,
              "the strict threshold (reach_success_rate_strict), scored only for reaches "
              "that start at least twice as far")
      .flag("test.open_loop", open_loop_test,
            "after reaching, each exploration move of m = 1..8 steps is commanded from home and "
            "the SMP's predicted feature compared with the one seen (smp_open_loop_*)");
}

}  // namespace ontogeny::experiments::pas
