#include "experiments/saccades/saccades_settings.h"

#include <fmt/format.h>

#include <sstream>
#include <stdexcept>

#include "experiments/experiment.h"

namespace ontogeny::experiments::saccades {
namespace {

// One column of the infant vision table, as config strings.
std::vector<std::string> infant_column(double perception::VisionStage::*column) {
  const perception::VisionTable table = perception::VisionTable::infant();
  std::vector<std::string> out;
  for (const auto& s : table.stages()) {
    out.push_back(fmt::format("{}", s.*column));
  }
  return out;
}

// The numbers of a per-stage key; throws core::ConfigError naming the key and the stage.
std::vector<double> stage_numbers(const std::string& key, const std::vector<std::string>& items) {
  if (items.size() != static_cast<std::size_t>(perception::kVisionStageCount)) {
    throw core::ConfigError(
        fmt::format("config key '{}': expected {} numbers (stages 1-10), got {}", key,
                    perception::kVisionStageCount, items.size()));
  }
  std::vector<double> v;
  for (std::size_t i = 0; i < items.size(); ++i) {
    std::istringstream in(items[i]);
    double x = 0.0;
    if (!(in >> x) || !(in >> std::ws).eof()) {
      throw core::ConfigError(fmt::format("config key '{}': stage {}: expected a number, got '{}'",
                                          key, i + 1, items[i]));
    }
    v.push_back(x);
  }
  return v;
}

}  // namespace

perception::FeatureOptions experiment_detector_options() {
  perception::FeatureOptions o;
  o.canny_low = 20.0;
  o.canny_high = 60.0;
  o.min_solidity = 0.6;
  o.edge_prune_px = 2;
  o.edge_gap_px = 2;
  return o;
}

SaccadesSettings::SaccadesSettings()
    : field_deg(infant_column(&perception::VisionStage::field_deg)),
      acuity_cpd(infant_column(&perception::VisionStage::acuity_cpd)) {
  // Nothing touches in this world (the arms hang, the toys are mocap): collision detection
  // changes nothing (seed 1's summary is identical) and costs a third of each physics step.
  robot.contacts = false;
}

void SaccadesSettings::bind(core::Keys& k) {
  bind_seed(k, seed);
  bind_icub_body(k, robot);
  k.number("robot.camera_fovy", robot.camera_fovy, 20.0, 100.0,
           "eye cameras' vertical field of view, degrees")
      .integer("robot.image_width", robot.image_width, 64, 1280, "eye camera width, pixels")
      .integer("robot.image_height", robot.image_height, 48, 960, "eye camera height, pixels")
      .choice("vision.scaling", vision_scaling, {"relative", "physical"},
              "infant degrees on the camera: relative (stage 10 = whole image and the "
              "camera's acuity, as paper 000 Fig. 2) or physical (the camera's own degrees)")
      .names("vision.field_deg", field_deg,
             "visual field per stage 1-10, degrees (10 numbers, never decreasing)")
      .names("vision.acuity_cpd", acuity_cpd,
             "grating acuity per stage 1-10, cycles/degree (10 numbers, never decreasing)")
      .integer("lcas.first_stage", first_stage, 1, 10, "first vision stage of the schedule")
      .integer("lcas.last_stage", last_stage, 1, 10, "last vision stage of the schedule")
      .integer("lcas.neck_free_stage", neck_free_stage, 1, 11,
               "the neck is locked (eyes only) before this stage; 11: locked throughout")
      .integer("lcas.window", saturation.window, 1, 100000,
               "progress reports without progress that mean saturation (one per fixation)")
      .number("lcas.threshold_px", saturation.threshold, 0.0, 100.0,
              "least fall of the progress measure over the window that counts as progress, px")
      .integer("lcas.max_fixations", max_fixations, 1, 1000000,
               "fixations per stage before LCAS is forced to lift the constraint")
      .integer("saccades.progress_window", learner.progress_window, 1, 10000,
               "fixations in the learner's rolling error (its progress measure)")
      .number("saccades.fovea_radius_px", learner.fovea_radius_px, 0.5, 50.0,
              "fovea radius: a target this near the centre is fixated, 320x240 px")
      .integer("saccades.max_saccades", learner.max_saccades, 1, 50,
               "movements before a fixation gives up")
      .number("saccades.neck_babble_share", learner.neck_babble_share, 0.0, 1.0,
              "share of babbling movements made by the neck")
      .names("stimuli.kinds", stimuli,
             "stimuli the experimenter shows, in turn: colour, bright, edge, motion")
      .number("stimuli.min_depth", world.min_depth, 0.2, 2.0, "nearest toy distance, m")
      .number("stimuli.max_depth", world.max_depth, 0.2, 2.0, "farthest toy distance, m")
      .number("stimuli.rim_margin_px", world.rim_margin_px, 0.0, 100.0,
              "toys are placed this far inside the field's rim, image px")
      .number("stimuli.motion_step_m", world.motion_step_m, 0.001, 0.1,
              "the shaken toy's displacement between two frames, m")
      .number("detectors.canny_low", detectors.canny_low, 1.0, 1000.0,
              "Canny hysteresis low threshold (edge shapes), 8-bit grey gradient")
      .number("detectors.canny_high", detectors.canny_high, 1.0, 1000.0,
              "Canny hysteresis high threshold (edge shapes), 8-bit grey gradient")
      .number("detectors.min_solidity", detectors.min_solidity, 0.0, 1.0,
              "enclosed area / hull area an edge outline needs to count as a shape")
      .integer("detectors.edge_prune_px", detectors.edge_prune_px, 0, 20,
               "0: edge shapes are closed outlines; N: the regions edges enclose, opened by a "
               "disc of radius N px (prunes lines touching a toy's outline)")
      .integer("detectors.edge_gap_px", detectors.edge_gap_px, 0, 10,
               "gaps in edge outlines closed by a square of 2N+1 px before shapes are traced")
      .integer("stimuli.look_around_every", look_around_every, 1, 100000,
               "every N fixations the robot looks elsewhere (a random posture)")
      .integer("test.stage_targets", stage_targets, 0, 100000,
               "held-out targets in the test at the end of each stage (learning frozen)")
      .integer("test.final_targets", final_targets, 1, 100000,
               "held-out targets in the final test after the last stage (learning frozen)")
      .number("test.scoring_radius_foveas", scoring_radius_foveas, 0.25, 10.0,
              "a fixation counts when the toy's true projection ends within this many fovea "
              "radii of the centre (1: the learner's fovea; summary also gives 2)")
      .number("camera.dropout_rate", world.dropout_rate, 0.0, 1.0,
              "chance per frame that the camera stops delivering frames for a while")
      .integer("camera.dropout_frames", world.dropout_frames, 1, 100000,
               "frames a camera outage lasts")
      .integer("camera.retry_frames", world.retry_frames, 0, 1000,
               "frames to wait for a frame before the target counts as not in view");
}

perception::VisionTable SaccadesSettings::vision_table() const {
  const std::vector<double> field = stage_numbers("vision.field_deg", field_deg);
  const std::vector<double> acuity = stage_numbers("vision.acuity_cpd", acuity_cpd);
  std::vector<perception::VisionStage> stages = perception::VisionTable::infant().stages();
  for (std::size_t i = 0; i < stages.size(); ++i) {
    stages[i].field_deg = field[i];
    stages[i].acuity_cpd = acuity[i];
  }
  if (const std::string problem = perception::VisionTable::validate(stages); !problem.empty()) {
    throw core::ConfigError("config keys 'vision.field_deg' / 'vision.acuity_cpd': " + problem);
  }
  return perception::VisionTable(stages);
}

std::vector<StimulusKind> SaccadesSettings::stimulus_kinds() const {
  std::vector<StimulusKind> kinds;
  for (const std::string& name : stimuli) {
    const std::optional<StimulusKind> kind = stimulus_from_name(name);
    if (!kind) {
      throw core::ConfigError(
          fmt::format("config key 'stimuli.kinds': unknown stimulus '{}'; stimuli: colour, bright, "
                      "edge, motion",
                      name));
    }
    kinds.push_back(*kind);
  }
  if (kinds.empty()) {
    throw core::ConfigError(
        "config key 'stimuli.kinds': expected at least one of colour, bright, edge, motion");
  }
  return kinds;
}

perception::DevelopingVisionOptions SaccadesSettings::vision_options() const {
  perception::DevelopingVisionOptions o;
  o.scaling = vision_scaling == "physical" ? perception::VisionScaling::kPhysical
                                           : perception::VisionScaling::kRelativeToMature;
  return o;
}

}  // namespace ontogeny::experiments::saccades
