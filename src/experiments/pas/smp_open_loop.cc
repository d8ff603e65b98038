#include "experiments/pas/smp_open_loop.h"

#include "body/motion.h"
#include "core/stats.h"

namespace ontogeny::experiments::pas {

namespace {

// The move of sequence c over m steps from the normalised posture p_home (eq. 7-8), and the
// feature change the SMP predicts for it (eq. 3).
struct Prediction {
  Eigen::VectorXd p_out;
  Eigen::VectorXd dv;
};

Prediction predict(const learning::pas::PredictiveActionSelector& pas, int c, int m, int k,
                   const Eigen::VectorXd& p_home) {
  const auto& recalled = pas.recalled(c);
  const auto last = static_cast<int>(recalled.size()) - 1;
  const auto step = static_cast<std::size_t>(std::min(m, last));
  const Eigen::VectorXd& x0 = recalled.front();
  const Eigen::VectorXd& xm = recalled[step];
  const auto joints = x0.size() - k;
  return {p_home + xm.tail(joints) - x0.tail(joints), xm.head(k) - x0.head(k)};
}

}  // namespace

std::vector<OpenLoopMove> smp_open_loop(body::Body& body, const std::string& arm,
                                        const Eigen::VectorXd& home,
                                        const learning::pas::PredictiveActionSelector& pas,
                                        const learning::pas::ExplorationData& exploration,
                                        const learning::pas::FeatureObserver& observe,
                                        const OpenLoopOptions& options) {
  const int k = exploration.feature_dims;
  const Eigen::VectorXd p_home = exploration.normaliser.normalise(home);
  const auto& group = body.joint_group(arm);
  std::vector<OpenLoopMove> moves;
  for (int c = 0; c < pas.sequences(); ++c) {
    const int dof = exploration.dof[static_cast<std::size_t>(c)];
    if (dof < 0) continue;  // the idle sequence predicts no move
    for (int m = 1; m <= options.max_m; ++m) {
      body::move_joints(body, arm, home);
      const std::optional<Eigen::VectorXd> v0 = observe();
      if (!v0) continue;
      const Prediction p = predict(pas, c, m, k, p_home);
      body.command_positions(
          arm, exploration.normaliser.joints(p.p_out).cwiseMax(group.lower).cwiseMin(group.upper));
      OpenLoopMove move{.sequence = c, .dof = dof, .m = m};
      for (int lag = 0; lag <= options.max_lag; ++lag) {
        if (lag > 0) body.advance(options.cycle_seconds);
        const auto seen = lag == 0 ? v0 : observe();
        move.error.push_back(seen ? std::optional<double>((*v0 + p.dv - *seen).norm())
                                  : std::nullopt);
        move.no_change_error.push_back(seen ? std::optional<double>((*v0 - *seen).norm())
                                            : std::nullopt);
      }
      moves.push_back(move);
    }
  }
  body::move_joints(body, arm, home);
  return moves;
}

std::vector<std::optional<double>> median_by_m(const std::vector<OpenLoopMove>& moves, int lag,
                                               bool no_change, int max_m) {
  std::vector<std::optional<double>> out;
  for (int m = 1; m <= max_m; ++m) {
    std::vector<double> values;
    for (const OpenLoopMove& move : moves) {
      const auto& by_lag = no_change ? move.no_change_error : move.error;
      const auto l = static_cast<std::size_t>(lag);
      if (move.m == m && l < by_lag.size() && by_lag[l]) values.push_back(*by_lag[l]);
    }
    out.push_back(core::median(values));
  }
  return out;
}

std::vector<int> best_lag_by_m(const std::vector<OpenLoopMove>& moves, int max_m, int max_lag) {
  std::vector<int> best(static_cast<std::size_t>(max_m), -1);
  std::vector<std::optional<double>> least(static_cast<std::size_t>(max_m));
  for (int lag = 0; lag <= max_lag; ++lag) {
    const auto medians = median_by_m(moves, lag, false, max_m);
    for (std::size_t i = 0; i < medians.size(); ++i) {
      if (medians[i] && (!least[i] || *medians[i] < *least[i])) {
        least[i] = medians[i];
        best[i] = lag;
      }
    }
  }
  return best;
}

}  // namespace ontogeny::experiments::pas
