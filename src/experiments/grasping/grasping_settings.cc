#include "experiments/grasping/grasping_settings.h"

#include "experiments/experiment.h"

namespace ontogeny::experiments::grasping {

void GraspingSettings::bind(core::Keys& k) {
  bind_seed(k, seed);
  bind_icub_body(k, robot);
  k.choice("objects.dir", objects_dir, {},
           "folder of toy object files (sim/object_file.h format), each grasped in turn; "
           "empty: models/icub/toys (ball, cube, hammer)")
      .choice("objects.platform_toys", platform_toys, {"away", "table"},
              "the platform's four saccade toys: away (off the table; the only toys are those "
              "the experimenter gives) or table (ours before: standing in view on the table)")
      .choice("grasping.hand", hand, {"right", "left"}, "the hand the experimenter fills")
      .integer("grasping.grasps_per_toy", grasps_per_toy, 1, 1000,
               "grasps of each toy (ours; Table IV does not say how many)")
      .number("grasping.position_jitter", position_jitter, 0.0, 0.02,
              "the experimenter's placement error, up to this much along each palm axis, m "
              "(ours)")
      .number("grasping.rotation_jitter_deg", rotation_jitter_deg, 0.0, 90.0,
              "the experimenter turns the toy by up to this much about the palm normal, deg "
              "(ours)")
      .number("grasping.along_fingers", along_fingers, -0.03, 0.05,
              "the toy's centre is held this far from the palm's centre towards the fingers, m "
              "(ours; 0.03 is the fingers' base line)")
      .number("grasping.handle_angle_deg", handle_angle_deg, -90.0, 90.0,
              "a toy with a handle is held with it oblique across the palm, its thumb-side end "
              "turned this far towards the fingers, deg (ours; 0: straight across, as toys "
              "without a handle)")
      .number("grasping.settle_seconds", settle_seconds, 0.0, 10.0,
              "before each hold the toy is taken away and the arm settles this long, s (ours; "
              "0: the next hold starts where the last grasp left the arm)")
      .number("grasping.press", press, 0.0, 0.01,
              "the experimenter presses the toy this far into the palm, so that the palm feels "
              "it and the reflex starts, m (ours)")
      .number("grasp.period", grasp.period, 0.01, 1.0,
              "Alg. 2's loop period, s (ours; the paper gives none)")
      .number("grasp.gain", grasp.gain, 0.01, 10.0,
              "velocity per degree to the closed limit, 1/s (the paper's w * .5)")
      .number("grasp.j_thresh_deg", grasp.j_thresh_deg, 0.0, 5.0,
              "a joint that moved at most this much in a period has stalled against a surface, "
              "deg (ours)")
      .number("grasp.touch_threshold", grasp.touch_threshold, 0.0, 10.0,
              "a touch sensor above this is a touch, N (ours)")
      .number("grasp.max_seconds", grasp.max_seconds, 0.5, 60.0,
              "the grasp gives up after this long, s (ours)");
}

}  // namespace ontogeny::experiments::grasping
