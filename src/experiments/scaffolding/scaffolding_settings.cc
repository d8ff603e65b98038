#include "experiments/scaffolding/scaffolding_settings.h"

#include "experiments/experiment.h"

namespace ontogeny::experiments::scaffolding {

namespace {

// gravity.*: the scan and Table I's cross-validation.
void bind_gravity(core::Keys& k, ScaffoldingSettings& s) {
  k.number("gravity.step_deg", s.scan.step_deg, 1.0, 60.0,
           "grid step of the scan over q5, q6 (+-60 deg) and q7 (+-180 deg) (paper: 10)")
      .number("gravity.settle_seconds", s.settle_seconds, 0.002, 1.0,
              "time the arm rests at each scan posture before the reading, s")
      .number("gravity.force_noise", s.force_noise, 0.0, 5.0,
              "standard deviation of the noise added to each force reading, N (ours: a "
              "Nitta sensor's resolution is of this order)")
      .number("gravity.moment_noise", s.moment_noise, 0.0, 0.5,
              "standard deviation of the noise added to each moment reading, N m")
      .integer("gravity.repeats", s.cv.repeats, 1, 5000,
               "random halvings of the two-fold cross-validation (paper: 500)")
      .flag("gravity.offset", s.cv.fit.offset,
            "fit a constant sensor offset too (a tenth input fixed at 1); eq. 1 has none");
  sim::ScaffoldingPlatformParams& p = s.trial.platform;
  k.number("robot.cable_stiffness", p.cable_stiffness, 0.0, 1000.0,
           "the hand cables' tension: a spring from the mount to the cable exit, N/m; its pull "
           "depends on the hand's place, which eq. 1 cannot learn (0: the constant cable "
           "alone, which eq. 1 fits exactly)")
      .number("robot.cable_rest_length", p.cable_rest_length, 0.0, 5.0,
              "the cable spring's slack length, m")
      .number("robot.ft_drift_force", p.ft_drift_force_per_hour, 0.0, 100.0,
              "the force sensor's zero drift, N per hour of simulated time (0: none)")
      .number("robot.ft_drift_moment", p.ft_drift_moment_per_hour, 0.0, 10.0,
              "the moment sensor's zero drift, N m per hour of simulated time (0: none)");
}

// objects.*, perception.*: what is perceived, where, and the range segmentation's filters.
void bind_objects(core::Keys& k, ScaffoldingSettings& s) {
  k.names("objects.training", s.training,
          "training mugs (guided trials, in turn); the first is the training mug of "
          "the lookup table and the autonomous lifts")
      .names("objects.novel", s.novel, "novel objects: object files in models/objects, by name")
      .choice("objects.extra_dir", s.extra_dir, {},
              "a folder whose *.xml object files join the novel objects")
      .number("objects.x", s.object_x, -2.0, 2.0,
              "where each object stands for perception, robot frame x, m")
      .number("objects.y", s.object_y, -2.0, 2.0,
              "where each object stands for perception, robot frame y, m")
      .number("perception.min_confidence", s.min_confidence, 0.0, 1.0,
              "range pixels below this confidence are dropped (paper: empirical)")
      .number("perception.edge_depth", s.trial.segmentation.edge_depth, 0.001, 10.0,
              "the depth filters average only pixels within this depth of the window's "
              "centre, m (ours; 10: the paper's plain 5x5 windows)");
}

// guided.*, robot.*, guidance.*, caregiver.*: the trials.
void bind_trials(core::Keys& k, ScaffoldingSettings& s) {
  // The robot's own reach controller (learning/scaffolding/reach_controller.h).
  auto& reach = s.trial.reach;
  k.integer("guided.trials", s.guided_trials, 0, 1000,
            "guided reach-grasp-lift trials (and as many unguided)")
      .number("guided.yaw_min", s.yaw_min, -180.0, 180.0,
              "the mugs' orientations are drawn in [yaw_min, yaw_max], degrees (-90: the "
              "handle towards the robot's right, the hand's side)")
      .number("guided.yaw_max", s.yaw_max, -180.0, 180.0, "see guided.yaw_min")
      .number("guided.reach_seconds", s.trial.reach_seconds, 0.5, 60.0,
              "a reach closes the hand after this, s")
      .flag("robot.tare_before_reach", reach.tare_at_start,
            "zero the gravity-compensated wrist reading at each reach's start, the hand still "
            "and untouched (the paper does not say; false: as compensated)")
      .flag("robot.yield_to_guidance", reach.yield_to_guidance,
            "the robot's own path to the object waits while the wrist feels a push")
      .number("robot.carry_back", s.trial.carry_back, 0.0, 0.4,
              "after the lift the hand carries the object this far back towards the body "
              "before the robot looks at the table, m")
      .number("guidance.k_p", reach.gains.k_p, 0.0, 0.01,
              "force-guided motion: m of hand displacement per N per control period")
      .number("guidance.k_theta", reach.gains.k_theta, 0.0, 1.0,
              "force-guided motion: rad of hand rotation per N m per control period")
      .number("guidance.force_deadband", reach.force_deadband, 0.0, 20.0,
              "compensated forces below this are not a push, N");
  CaregiverOptions& care = s.trial.caregiver;
  k.number("caregiver.help_probability", care.help_probability, 0.0, 1.0,
           "partial guidance: the chance that the caregiver pushes in each 0.2 s window")
      .number("caregiver.aim_noise", care.aim_noise, 0.0, 0.1,
              "the caregiver's aim error per axis, m (drawn once per trial)")
      .number("caregiver.max_force", care.max_force, 0.0, 500.0,
              "the caregiver's strongest push, N")
      .number("caregiver.force_gain", care.force_gain, 0.0, 100000.0,
              "the caregiver's push per m of the palm's distance from its target, N/m")
      .number("caregiver.grasp_out", care.grasp_out, -0.1, 0.2,
              "the caregiver's handle grasp: the palm this far outside the handle's bar, m")
      .number("caregiver.grasp_back", care.grasp_back, -0.1, 0.3,
              "the caregiver's handle grasp: the palm this far back from the bar along the "
              "fingers, m")
      .number("caregiver.grasp_height", care.grasp_height, -0.1, 0.1,
              "the caregiver's handle grasp: the palm this far above the handle's middle, m")
      .number("caregiver.hold_radius", care.hold_radius, 0.0, 0.1,
              "once the palm is this near its grasp the caregiver holds the wrist: it pushes "
              "at every moment for the rest of the reach, m (0: never holds)")
      .number("caregiver.hold_press", care.hold_press, 0.0, 0.05,
              "while holding, the caregiver aims this much nearer the object, so that the "
              "hand rests against the handle, m")
      .number("robot.safety_force", reach.safety_force, 1.0, 1000.0,
              "a compensated sensor force beyond this stops the arm; the trial is aborted, N");
}

// classifier.*, autonomous.*: the handle classifier, the lookup table and the autonomous lifts.
void bind_classifier(core::Keys& k, ScaffoldingSettings& s) {
  k.number("classifier.voxel", s.voxel, 0.001, 0.05,
           "voxel size, m: the cubes that are scored, and grouped into regions for the "
           "lookup table")
      .flag("classifier.on_points", s.on_points,
            "the classifier's voxels are the perceived range points themselves (the paper: "
            "\"three dimensional points (i.e. voxels)\"); a cube of classifier.voxel is then "
            "called handle when one of its points is. false: the cubes' centres, each "
            "labelled handle when one of its points was touched first")
      .number("classifier.delta", s.classifier.delta, 0.002, 0.2,
              "neighbourhood radius delta of the distance histograms, m (not in the paper)")
      .number("classifier.pool_radius", s.classifier.pool_radius, 0.0, 0.2,
              "each voxel's distance counts are pooled with those of the voxels within this "
              "radius before the test, m (ours; 0: the paper's per-voxel histogram)")
      .choice("classifier.occlusion", s.occlusion, {"occluders", "occluders_and_cuts", "none"},
              "ours: a point whose delta-neighbourhood the view cuts off joins neither p_H nor "
              "p_B and is called body. occluders: cut off by a nearer surface's occluding edge; "
              "occluders_and_cuts: also by readings the segmentation removed within delta (the "
              "table cut, grazing pixels, a touching object); none: the paper's classifier")
      .number("classifier.occluder_jump", s.trial.truncation.occluder_jump, 0.002, 0.2,
              "the least depth step of an occluding edge, and how much nearer than a point it "
              "must be to cut its neighbourhood off, m")
      .flag("classifier.diagnostic_true_labels", s.diagnostic_true_labels,
            "DIAGNOSTIC, not the robot: train on the true handle labels of the perceived "
            "views instead of the first-touch labels, to measure the feature's ceiling; "
            "summary.json says classifier_labels = true_handle_diagnostic");
  k.integer("autonomous.trials", s.autonomous_trials, 0, 100,
            "autonomous lifts of the training mug in new orientations (paper: 5)")
      .choice("autonomous.table_key", s.table_key, {"first_touch", "classifier"},
              "what keys a guided lift in the lookup table: its largest first-touch region "
              "(paper) or, ours, the largest region the trained classifier calls handle in "
              "its view, so every lift of the training mug is an entry, touched or not, and "
              "entries and new views are described by the same function")
      .flag("autonomous.measured_replay", s.measured_replay,
            "ours: the chosen lift's reach is replayed as the arm was measured to move "
            "during it (its joint positions, plus the servos' sag there measured on an empty "
            "platform), not as it was told to (the set-points, from which the caregiver's "
            "push had deflected it); it blends into the set-points over the last 0.2 s "
            "before the close, where the arm was when the caregiver let go")
      .flag("autonomous.turn_replay", s.turn_replay,
            "ours (the paper replays the chosen trajectory as recorded): the chosen "
            "trajectory's palm path is turned about the object's vertical axis by the "
            "azimuth from the entry's key to the new view's largest handle region, and "
            "moved from the entry's perceived centre to the new one, then solved back to "
            "joint set-points");
}

}  // namespace

void ScaffoldingSettings::bind(core::Keys& k) {
  bind_seed(k, seed);
  bind_gravity(k, *this);
  bind_objects(k, *this);
  bind_trials(k, *this);
  bind_classifier(k, *this);
}

TrialOptions ScaffoldingSettings::trial_options() const {
  TrialOptions o = trial;
  o.segmentation.min_confidence = static_cast<float>(min_confidence);
  o.truncation.radius = classifier.delta;
  return o;
}

learning::scaffolding::CrossValidationOptions ScaffoldingSettings::cross_validation() const {
  learning::scaffolding::CrossValidationOptions o = cv;
  o.seed = static_cast<std::uint64_t>(seed);
  return o;
}

Eigen::Vector3d ScaffoldingSettings::object_position() const {
  return {object_x, object_y, sim::kTableTop};
}

}  // namespace ontogeny::experiments::scaffolding
