#include "experiments/pas/nao_world.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/config.h"
#include "core/stats.h"

namespace ontogeny::experiments::nao_world {

perception::HsvRange cup_colour() { return {350.0, 40.0, 0.5, 1.0, 0.3, 1.0}; }
perception::HsvRange arm_tip_colour() { return {90.0, 150.0, 0.5, 1.0, 0.3, 1.0}; }
perception::HsvRange person_marker_colour() { return {200.0, 250.0, 0.5, 1.0, 0.3, 1.0}; }

Eigen::VectorXd blob_feature(const perception::Blob& b, int width, int height, bool with_size) {
  Eigen::VectorXd v(with_size ? 3 : 2);
  v[0] = (b.centroid.x() + 0.5) / width;
  v[1] = (b.centroid.y() + 0.5) / height;
  if (with_size) v[2] = std::max(b.width, b.height) / static_cast<double>(height);
  return v;
}

bool looks_whole(const perception::Blob& b, double fill) {
  const double d = std::max(b.width, b.height);
  return b.area >= fill * M_PI / 4.0 * d * d;
}

learning::mtrnn::MtrnnConfig table_one_network(int io, int fast_context, int slow_context) {
  learning::mtrnn::MtrnnConfig cfg;
  cfg.io = io;
  cfg.fast_context = fast_context;
  cfg.slow_context = slow_context;
  cfg.tau_io = 7;
  cfg.tau_fast = 20;
  cfg.tau_slow = 20;
  return cfg;
}

void require_a_free_joint(const std::vector<std::string>& locked,
                          std::span<const char* const> joints, const char* part,
                          const char* experiment) {
  const bool all_locked = std::all_of(joints.begin(), joints.end(), [&](const char* j) {
    return std::find(locked.begin(), locked.end(), j) != locked.end();
  });
  if (all_locked) {
    throw core::ConfigError(fmt::format(
        "robot.locked_joints: every {} joint is locked; {} needs one", part, experiment));
  }
}

SmpRecord smp_record(const learning::pas::ExplorationData& exploration,
                     const learning::pas::PredictiveActionSelector& pas,
                     std::chrono::steady_clock::time_point training_started) {
  SmpRecord r;
  r.train_wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - training_started).count();
  r.samples = exploration.samples;
  r.sequences = static_cast<int>(exploration.sequences.size());
  r.feature_missing = exploration.feature_missing;
  r.feature_ever_seen = exploration.feature_ever_seen;
  r.final_loss = pas.training().loss_per_epoch.back();
  r.recall_error = pas.recall_error();
  return r;
}

namespace {

std::optional<double> statistic(const std::vector<double>& values, bool median) {
  return median ? core::median(values) : core::mean(values);
}

// The first lag of smallest error (from lag 0 or 1); -1 if no lag has one.
int best_of(const std::vector<std::optional<double>>& error, bool lag_zero_counts) {
  int best = -1;
  for (std::size_t lag = lag_zero_counts ? 0 : 1; lag < error.size(); ++lag) {
    if (!error[lag]) continue;
    if (best < 0 || *error[lag] < *error[static_cast<std::size_t>(best)]) {
      best = static_cast<int>(lag);
    }
  }
  return best;
}

}  // namespace

PredictionLags prediction_lags(const std::vector<Eigen::VectorXd>& predicted,
                               const std::vector<bool>& counted,
                               const std::vector<std::optional<Eigen::VectorXd>>& seen,
                               const std::vector<int>& segment, const LagOptions& options) {
  const auto lags = static_cast<std::size_t>(options.max_lag) + 1;
  std::vector<std::vector<double>> error(lags), no_change(lags);
  const std::size_t n = std::min({predicted.size(), counted.size(), seen.size(), segment.size()});
  for (std::size_t i = 0; i < n; ++i) {
    if (!counted[i]) continue;
    for (std::size_t lag = 0; lag < lags && i + lag < n; ++lag) {
      const auto& later = seen[i + lag];
      if (!later || segment[i + lag] != segment[i]) continue;
      error[lag].push_back((predicted[i] - *later).norm());
      if (seen[i]) no_change[lag].push_back((*seen[i] - *later).norm());
    }
  }
  PredictionLags out;
  for (std::size_t lag = 0; lag < lags; ++lag) {
    out.error.push_back(statistic(error[lag], options.median));
    out.no_change_error.push_back(statistic(no_change[lag], options.median));
  }
  out.best_lag = best_of(out.error, options.lag_zero_counts);
  for (std::size_t lag = 1; lag < lags; ++lag) {
    const auto& e = out.error[lag];
    const auto& b = out.no_change_error[lag];
    if (e && b && *e < *b) out.beats_no_change_to = static_cast<int>(lag);
  }
  return out;
}

}  // namespace ontogeny::experiments::nao_world
