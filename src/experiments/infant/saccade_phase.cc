#include "experiments/infant/saccade_phase.h"

#include <random>

#include "experiments/saccades/saccades_world.h"
#include "learning/saccades/saccade_learner.h"
#include "perception/developing_vision.h"
#include "sim/icub_platform.h"

namespace ontogeny::experiments::infant {

namespace n = sim::icub_names;
using learning::saccades::Fixation;
using learning::saccades::SaccadeLearner;

namespace {

constexpr std::uint64_t kPhaseStream = 0x5acc'ade5'0000'0000ULL;
constexpr std::uint64_t kTestStream = 0x7e57'5eed'0000'0000ULL;  // held-out targets: own stream

// The stage's constraints on the learner: its field of view, its locked joints.
void constrain(SaccadeLearner& learner, const perception::DevelopingVision& vision,
               const body::CameraIntrinsics& camera, const core::Constraints& k) {
  const Eigen::Vector2d fov = saccades::learner_field_of_view(
      vision.filter(k.vision_stage), camera.width, camera.height, learner.options());
  learner.set_field_of_view(fov.x(), fov.y());
  learner.set_locked_joints(k.locked_joints);
  learner.reset_measures();
}

}  // namespace

SaccadePhase::SaccadePhase(std::uint64_t seed, int test_targets)
    : seed_(seed), test_targets_(test_targets) {}

SaccadePhaseResult SaccadePhase::run(int stage, const core::Constraints& k,
                                     const std::function<bool()>& stop) {
  const std::uint64_t stream = seed_ ^ (kPhaseStream + static_cast<std::uint64_t>(stage));
  std::mt19937_64 rng(stream), test_rng(stream ^ kTestStream);
  auto body = sim::make_icub_platform(settings_.robot);
  const body::CameraIntrinsics camera = body->camera_intrinsics(n::kLeftCamera);
  const perception::DevelopingVision vision(settings_.vision_table(), camera,
                                            settings_.vision_options());
  saccades::SaccadeWorld world(*body, vision, settings_.detectors, settings_.world,
                               stream ^ 0xd809'0000ULL);
  SaccadeLearner learner(*body, settings_.learner);
  if (!maps_.is_null()) learner.restore_maps(maps_);
  sim::hang_icub_arms(*body);  // out of the toys' way, as in `saccades`
  learner.rest();
  world.set_stage(k.vision_stage);
  constrain(learner, vision, camera, k);
  const bool neck_free = !k.locked("neck_pitch") || !k.locked("neck_yaw");
  const auto kinds = settings_.stimulus_kinds();
  const double radius = world.field_radius_px();
  // LCAS's saturation rule for this one learner: the first of two like stages ends when it
  // saturates.
  core::StageController lcas({k, k});
  lcas.watch("saccades", settings_.saturation);

  SaccadePhaseResult out;
  for (int trial = 0; trial < settings_.max_fixations; ++trial) {
    if (stop()) return out;
    if (trial % settings_.look_around_every == 0) saccades::look_around(*body, neck_free, rng);
    if (!world.present(kinds[static_cast<std::size_t>(trial) % kinds.size()], radius, rng)) {
      continue;
    }
    learner.fixate(world.locator(), rng);
    ++out.fixations;
    if (learner.progress_ready() &&
        lcas.report("saccades", learner.progress_measure(), body->time(), trial)) {
      out.saturated = true;
      break;
    }
  }
  world.clear();

  // The test, scored as `saccades` scores its stage tests.
  learner.set_online_learning(false);
  const double fovea = learner.options().fovea_radius_px;
  for (int t = 0; t < test_targets_; ++t) {
    if (stop()) return out;
    saccades::look_around(*body, neck_free, test_rng);
    if (!world.present(kinds[static_cast<std::size_t>(t) % kinds.size()], radius, test_rng) ||
        !world.locate()) {
      continue;
    }
    ++out.targets;
    std::mt19937_64 babble(static_cast<std::uint64_t>(t));
    const Fixation f = learner.fixate(world.locator(), babble);
    const auto end = world.true_retina();
    if (f.fixated && f.saccades <= 2 && end &&
        end->norm() <= settings_.scoring_radius_foveas * fovea) {
      ++out.fixated_within_two;
    }
  }
  world.clear();
  maps_ = learner.maps_to_json();
  out.sim_seconds = body->time();
  return out;
}

}  // namespace ontogeny::experiments::infant
