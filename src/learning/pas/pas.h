#pragma once
// The Predictive Action Selector of paper 002 (Sec. II-D): the self-motion predictor (SMP), an
// MTRNN trained on the constrained-exploration sequences, and predictive minimisation per DOF.
//
// For each DOF, in order (eq. 4-10):
//   e_v = |v_g - v_f|                               (4)
//   m   = floor(kappa * e_v)                        (5)  clamped to [min_prediction_length, len-1]
//   c_w = argmin_c |v_g + a_f v_f + a_s dv_s(c, m)| (2, 6), dv_s(c, m) = v_f(c, m) - v_f(c, 0) (3)
//   p_out = p_in + p(c_w, m) - p(c_w, 0)            (7, 8)
//   v_f  <- v_f + dv_s(c_w, m)                      (9, 10)
// Candidates for a DOF are its two exploration sequences and the idle one (whose dv_s and dp are
// ~0, so "stay" wins when any move would overshoot). The SMP's patterns v_f(c, .), p(c, .) are its
// closed-loop recall of sequence c from that sequence's learned initial context.
//
// Our choice where the paper is silent: eq. (5) gives m = 0 for e_v < 1/kappa (0.067 for the
// head), which would stop all motion there, yet the paper reports 1-2% residual error; so m is
// at least `min_prediction_length` (1), and the idle candidate decides when to stop.
// Alteration parameters: tracking a_f = a_s = -1 drives the predicted feature v_f + dv_s to v_g;
// evading a_f = a_s = +1 drives it toward -v_g, out of the view (with a_f = -1, a_s = +1 the
// centred object would be an equilibrium: no move lowers |v_g - v_f + dv_s| from there).

#include <Eigen/Core>
#include <random>
#include <vector>

#include "learning/mtrnn/mtrnn.h"
#include "learning/pas/exploration.h"

namespace ontogeny::learning::pas {

struct PasOptions {
  double kappa = 15.0;  // prediction length factor: 15 head, 8 arm (paper 002)
  double a_f = -1.0;
  double a_s = -1.0;  // a_f = a_s = -1 tracking / reaching; a_f = a_s = +1 evading
  int min_prediction_length = 1;
  // A move wins over staying only if it lowers V (eq. 2) by more than this. Without it, a DOF
  // whose recalled dv is all but zero (a feature the exploration never saw) would move on the
  // SMP's recall noise (~1e-6), which is no prediction at all.
  double min_improvement = 1e-4;
};

struct PasStep {
  Eigen::VectorXd p_out;          // normalised joint positions to command
  Eigen::VectorXd v_f_predicted;  // eq. (9) after the last DOF
  double visual_error = 0.0;      // eq. (4) before the step
  std::vector<int> winners;       // winner sequence per DOF
  std::vector<int> lengths;       // m per DOF
};

class PredictiveActionSelector {
 public:
  // Trains the SMP on the exploration's sequences.
  PredictiveActionSelector(const ExplorationData& exploration, const mtrnn::MtrnnConfig& smp_config,
                           const mtrnn::TrainingOptions& training, std::mt19937_64& rng,
                           PasOptions options);

  PasStep select(const Eigen::VectorXd& v_g, const Eigen::VectorXd& v_f,
                 const Eigen::VectorXd& p_in) const;

  void set_alteration(double a_f, double a_s) {
    options_.a_f = a_f;
    options_.a_s = a_s;
  }
  void set_kappa(double kappa) { options_.kappa = kappa; }
  const PasOptions& options() const { return options_; }
  const mtrnn::TrainingResult& training() const { return training_; }
  int sequences() const { return static_cast<int>(recalled_.size()); }
  // The SMP's recall of sequence c, pattern by pattern.
  const mtrnn::Sequence& recalled(int c) const { return recalled_.at(static_cast<std::size_t>(c)); }
  // Mean squared error of the recall against the recorded sequences.
  double recall_error() const;

 private:
  PasOptions options_;
  ExplorationData exploration_;
  mtrnn::Mtrnn smp_;
  mtrnn::TrainingResult training_;
  std::vector<mtrnn::Sequence> recalled_;
};

}  // namespace ontogeny::learning::pas
