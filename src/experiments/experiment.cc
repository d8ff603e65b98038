#include "experiments/experiment.h"

#include <fmt/format.h>

#include <cmath>

#include "body/body.h"
#include "sim/errors.h"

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

SimTimeKeeper::SimTimeKeeper(double& total, const body::Body& body)
    : total_(total), body_(body), start_(body.time()) {}

SimTimeKeeper::~SimTimeKeeper() { total_ += body_.time() - start_; }

nlohmann::json number_or_null(std::optional<double> value) {
  if (!value || !std::isfinite(*value)) return nullptr;
  return *value;
}

}  // namespace ontogeny::experiments
