#include "experiments/experiment.h"

#include <fmt/format.h>

#include <cmath>

#include "body/body.h"
#include "sim/errors.h"
#include "sim/icub_platform.h"

namespace ontogeny::experiments {

bool StopRequest::requested() const {
  ++checks_;
  if (trigger_at_ > 0 && fail_ && checks_ == trigger_at_) {
    throw body::PhysicsError("injected physics failure (a test's fault injection)");
  }
  if (trigger_at_ > 0 && !fail_ && checks_ >= trigger_at_) return true;
  return flag_->load();
}

bool StopRequest::was_requested() const {
  return flag_->load() || (trigger_at_ > 0 && !fail_ && checks_ >= trigger_at_);
}

void require_model_builds(const std::function<void()>& build) {
  try {
    build();
  } catch (const sim::ModelError& e) {
    throw core::ConfigError(fmt::format("the model cannot be built: {}", e.what()));
  }
}

void bind_seed(core::Keys& keys, std::int64_t& seed) {
  keys.integer("seed", seed, 0, 2147483647, "random seed; same seed and config, same summary.json");
}

void bind_icub_body(core::Keys& keys, sim::IcubPlatformParams& robot) {
  keys.number("robot.upper_arm_length", robot.upper_arm_length, 0.05, 0.5,
              "both arms' shoulder-to-elbow length, m (the iCub's 0.152)")
      .number("robot.forearm_length", robot.forearm_length, 0.05, 0.5,
              "both arms' elbow-to-wrist length, m (the iCub's 0.137)")
      .number("robot.timestep", robot.timestep, 0.0001, 0.01,
              "physics step, s; the control period must be a multiple of it")
      .flag("robot.contacts", robot.contacts,
            "collision detection (false only where nothing touches: it changes nothing there)")
      .choice("robot.hand_cover", robot.hand_cover, {"plain", "bright"},
              "the hands' look: plain (skin grey) or bright (spec 4.1: a white emissive cover on "
              "the back of each hand and its thumb-side edge, visual only)");
}

SimTimeKeeper::SimTimeKeeper(double& total, const body::Body& body)
    : total_(total), body_(body), start_(body.time()) {}

SimTimeKeeper::~SimTimeKeeper() { total_ += body_.time() - start_; }

nlohmann::json number_or_null(std::optional<double> value) {
  if (!value || !std::isfinite(*value)) return nullptr;
  return *value;
}

}  // namespace ontogeny::experiments
