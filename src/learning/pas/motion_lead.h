#pragma once
// Leading a moving feature (our addition to paper 002's PAS; the paper notes the goal could be
// predicted). The PAS closes the visual error by m = floor(kappa e_v) exploration steps a cycle,
// so it lags a feature that moves on its own. The feature's own motion is what the camera sees
// minus what the SMP predicted the last move would make of it (eq. 9-10); acting on the feature
// `lead_steps` cycles along that motion takes the lag out. Below `dead_zone` per cycle the
// "motion" is the SMP's own prediction error (the feature rests) and is not led on.

#include <Eigen/Core>

namespace ontogeny::learning::pas {

struct MotionLeadOptions {
  double lead_steps = 4.0;   // cycles ahead; 0 is the paper's PAS
  double smoothing = 0.5;    // exponential smoothing of the own motion
  double dead_zone = 0.005;  // normalised image units per cycle
};

class MotionLead {
 public:
  explicit MotionLead(MotionLeadOptions options = {}) : options_(options) {}

  // The feature to act on, given the one seen this cycle.
  Eigen::VectorXd lead(const Eigen::VectorXd& seen);
  // After the PAS step: its predicted feature for the cycle (PasStep::v_f_predicted), made from
  // lead(seen) for the `seen` of this cycle.
  void predicted(const Eigen::VectorXd& seen, const Eigen::VectorXd& acted_on,
                 const Eigen::VectorXd& v_f_predicted);
  // The feature was not seen this cycle: the next sighting starts afresh.
  void lost() { have_prediction_ = false; }
  // The feature was not seen this cycle, and the estimate coasts instead (issue 15's reading of
  // eq. 9-10): where the SMP's prediction for the last move put it, moved on by its own motion,
  // which is kept. Call predicted(estimate, acted_on, ...) after the PAS step, as for a sighting.
  // False before any prediction (nothing to coast from).
  bool coast(Eigen::VectorXd& estimate) const;
  const Eigen::VectorXd& own_motion() const { return own_motion_; }

 private:
  MotionLeadOptions options_;
  bool have_prediction_ = false;
  Eigen::VectorXd last_prediction_;
  Eigen::VectorXd own_motion_;
};

}  // namespace ontogeny::learning::pas
