#include "experiments/handeye/handeye_settings.h"

#include "experiments/experiment.h"

namespace ontogeny::experiments::handeye {

void HandEyeSettings::bind(core::Keys& k) {
  bind_seed(k, seed);
  k.number("robot.upper_arm_length", robot.upper_arm_length, 0.1, 0.6, "upper arm, metres")
      .number("robot.forearm_length", robot.forearm_length, 0.1, 0.6, "forearm, metres")
      .number("robot.arm_separation", robot.arm_separation, 0.2, 1.2,
              "distance between the shoulders, metres")
      .number("robot.camera_height", robot.camera_height, 0.6, 3.0,
              "camera above the table, metres")
      .number("robot.camera_fovy", robot.camera_fovy, 20.0, 100.0,
              "camera vertical field of view, degrees")
      .integer("robot.image_width", robot.image_width, 64, 1280, "camera image width, pixels")
      .integer("robot.image_height", robot.image_height, 48, 960, "camera image height, pixels")
      .number("world.object_radius", robot.object_radius, 0.01, 0.06,
              "radius of the green objects, metres")
      .choice("handeye.arms", arms, {"left", "right", "both"},
              "which arms learn (each learns separately)")
      .integer("handeye.movements", movements, 1, 5000, "random hand movements per arm")
      .integer("handeye.test_every", test_every, 1, 5000, "a reaching test every N movements")
      .integer("handeye.test_positions", test_positions, 1, 100,
               "object positions per reaching test")
      .integer("vm.babble_movements", babble_movements, 0, 20000,
               "random saccades that learn the VM")
      .integer("vm.refinements", refinements, 0, 20000, "directed saccades that correct the VM")
      .integer("vm.toys", toys, 0, 3, "green toys on the table while the VM learns")
      .integer("maps.vmm_size", learner.vmm_size, 2, 100, "VMM fields per side (paper: 20)")
      .integer("maps.hsm_size", learner.hsm_size, 2, 100, "HSM fields per side (paper: 10)")
      .number("maps.vmm_radius", learner.vmm_radius_cells, 0.3, 5.0, "VMM field radius, in cells")
      .number("maps.hsm_radius", learner.hsm_radius_cells, 0.3, 5.0, "HSM field radius, in cells")
      .number("vision.fovea_radius_px", vision.fovea_radius_px, 0.5, 50.0, "fovea radius, pixels")
      .number("learning.repeat_amplitude", learner.repeat_amplitude, 0.02, 1.5,
              "largest joint change of repeat-movement step 2, radians")
      .choice("learning.targets", target_draw, {"hsm_tour", "uniform"},
              "random movement targets: each HSM field once per pass, reshuffled (hsm_tour), "
              "or uniform over the joint ranges")
      .number("learning.target_jitter", learner.target_jitter, 0.0, 1.0,
              "hsm_tour: a target lies within this many HSM cells of its field's centre, in total "
              "width")
      .number("learning.target_margin", learner.target_margin, 0.0, 0.4,
              "uniform: fraction of each joint range kept clear by random movements, at both ends")
      .flag("learning.rest_eye", learner.rest_eye_before_movement,
            "the eye turns back to rest (the whole workspace in view) before each random movement")
      .choice("learning.ignore_test", ignore_test, {"field_pair", "covering_pair", "radii"},
              "a movement is ignored if the stimulus's VMM field links to the hand's HSM field "
              "(field_pair, paper 001), or any VMM field of its PVS area to any HSM field whose "
              "radius covers the hand (radii)")
      .choice("learning.reach_merge", reach_merge, {"linked_readings", "hsm_fields"},
              "eq. 13: merge the links' confirmed joint readings to first order "
              "(linked_readings), or the linked HSM fields' motor values (hsm_fields, paper 001)")
      .flag("learning.link_second_position", learner.link_second_position,
            "also link repeat-movement position P2 once step 3 confirms the hand");
}

learning::handeye::HandEyeOptions HandEyeSettings::learner_options() const {
  using learning::handeye::IgnoreTest;
  using learning::handeye::ReachMerge;
  using learning::handeye::TargetDraw;
  learning::handeye::HandEyeOptions o = learner;
  o.target_draw = target_draw == "uniform" ? TargetDraw::kUniform : TargetDraw::kFieldTour;
  o.ignore_test = ignore_test == "radii"           ? IgnoreTest::kRadii
                  : ignore_test == "covering_pair" ? IgnoreTest::kCoveringPair
                                                   : IgnoreTest::kFieldPair;
  o.reach_merge =
      reach_merge == "hsm_fields" ? ReachMerge::kHsmFields : ReachMerge::kLinkedReadings;
  return o;
}

std::vector<std::string> HandEyeSettings::sides() const {
  std::vector<std::string> out;
  if (arms == "left" || arms == "both") out.push_back("left");
  if (arms == "right" || arms == "both") out.push_back("right");
  return out;
}

}  // namespace ontogeny::experiments::handeye
