#include "learning/pas/pas.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "core/profile.h"

namespace ontogeny::learning::pas {

PredictiveActionSelector::PredictiveActionSelector(const ExplorationData& exploration,
                                                   const mtrnn::MtrnnConfig& smp_config,
                                                   const mtrnn::TrainingOptions& training,
                                                   std::mt19937_64& rng, PasOptions options)
    : options_(options), exploration_(exploration), smp_(smp_config, rng) {
  const core::ProfileScope scope(core::ProfileSection::kLearner);
  ONTOGENY_CHECK(!exploration.sequences.empty(), "PAS: no exploration sequences");
  const int dims = static_cast<int>(exploration.sequences.front().front().size());
  ONTOGENY_CHECK(smp_config.io == dims,
                 "PAS: SMP has {} input-output neurons, the patterns have {}", smp_config.io, dims);
  training_ = mtrnn::train(smp_, exploration.sequences, training);
  for (std::size_t c = 0; c < exploration.sequences.size(); ++c) {
    const mtrnn::Sequence& seq = exploration.sequences[c];
    mtrnn::Sequence recall{seq.front()};
    for (const auto& x : smp_.generate(seq.front(), training_.initial_contexts[c],
                                       static_cast<int>(seq.size()) - 1)) {
      recall.push_back(x);
    }
    recalled_.push_back(std::move(recall));
  }
}

double PredictiveActionSelector::recall_error() const {
  double sum = 0.0;
  int count = 0;
  for (std::size_t c = 0; c < recalled_.size(); ++c) {
    for (std::size_t t = 1; t < recalled_[c].size(); ++t) {
      sum += (recalled_[c][t] - exploration_.sequences[c][t]).squaredNorm();
      count += static_cast<int>(recalled_[c][t].size());
    }
  }
  return count ? sum / count : 0.0;
}

PasStep PredictiveActionSelector::select(const Eigen::VectorXd& v_g, const Eigen::VectorXd& v_f_in,
                                         const Eigen::VectorXd& p_in) const {
  const core::ProfileScope scope(core::ProfileSection::kLearner);
  const int k = exploration_.feature_dims;
  ONTOGENY_CHECK(v_g.size() == k && v_f_in.size() == k,
                 "PAS: visual patterns must have dimension {}, got {} and {}", k, v_g.size(),
                 v_f_in.size());
  const int dofs = static_cast<int>(p_in.size());
  PasStep out;
  out.p_out = p_in;
  Eigen::VectorXd v_f = v_f_in;
  out.visual_error = (v_g - v_f).norm();
  for (int d = 0; d < dofs; ++d) {
    const double e_v = (v_g - v_f).norm();  // (4)
    // Candidates: idle first, so a move is chosen only when strictly better than staying.
    std::vector<std::size_t> candidates;
    for (std::size_t c = 0; c < recalled_.size(); ++c) {
      if (exploration_.dof[c] == -1) candidates.insert(candidates.begin(), c);
      if (exploration_.dof[c] == d) candidates.push_back(c);
    }
    int best = -1;
    int best_m = 0;
    double best_value = INFINITY;
    for (std::size_t c : candidates) {
      const mtrnn::Sequence& seq = recalled_[c];
      const int len = static_cast<int>(seq.size());
      const int m = std::clamp(static_cast<int>(std::floor(options_.kappa * e_v)),  // (5)
                               std::min(options_.min_prediction_length, len - 1), len - 1);
      const Eigen::VectorXd dv = seq[static_cast<std::size_t>(m)].head(k) - seq[0].head(k);  // (3)
      const double value = (v_g + options_.a_f * v_f + options_.a_s * dv).norm();            // (2)
      // A move must beat staying (the idle candidate, tried first) by min_improvement.
      const bool best_is_idle = best >= 0 && exploration_.dof[static_cast<std::size_t>(best)] == -1;
      if (value < best_value - (best_is_idle ? options_.min_improvement : 0.0)) {  // (6)
        best_value = value;
        best = static_cast<int>(c);
        best_m = m;
      }
    }
    out.winners.push_back(best);
    out.lengths.push_back(best_m);
    if (best < 0) continue;
    const mtrnn::Sequence& w = recalled_[static_cast<std::size_t>(best)];
    if (exploration_.dof[static_cast<std::size_t>(best)] == d) {
      const auto m = static_cast<std::size_t>(best_m);
      out.p_out[d] += w[m][k + d] - w[0][k + d];  // (7), (8): this DOF only
      v_f += w[m].head(k) - w[0].head(k);         // (9), (10)
    }
  }
  out.v_f_predicted = v_f;
  return out;
}

}  // namespace ontogeny::learning::pas
