#include "learning/pas/motion_lead.h"

namespace ontogeny::learning::pas {

Eigen::VectorXd MotionLead::lead(const Eigen::VectorXd& seen) {
  if (have_prediction_ && last_prediction_.size() == seen.size()) {
    own_motion_ =
        (1.0 - options_.smoothing) * own_motion_ + options_.smoothing * (seen - last_prediction_);
  } else {
    own_motion_ = Eigen::VectorXd::Zero(seen.size());
  }
  if (own_motion_.norm() > options_.dead_zone) return seen + options_.lead_steps * own_motion_;
  return seen;
}

void MotionLead::predicted(const Eigen::VectorXd& seen, const Eigen::VectorXd& acted_on,
                           const Eigen::VectorXd& v_f_predicted) {
  // Where the SMP expects the feature itself, without the lead added to it.
  last_prediction_ = v_f_predicted - (acted_on - seen);
  have_prediction_ = true;
}

bool MotionLead::coast(Eigen::VectorXd& estimate) const {
  if (!have_prediction_) return false;
  estimate = last_prediction_;
  if (own_motion_.size() == estimate.size()) estimate += own_motion_;
  return true;
}

}  // namespace ontogeny::learning::pas
