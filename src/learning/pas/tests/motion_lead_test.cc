#include "learning/pas/motion_lead.h"

#include <gtest/gtest.h>

namespace ontogeny::learning::pas {
namespace {

Eigen::VectorXd v2(double x, double y) {
  Eigen::VectorXd v(2);
  v << x, y;
  return v;
}

TEST(MotionLead, AFeatureMovingAtConstantSpeedIsLedByItsOwnMotion) {
  // The head stands still and the SMP knows it (predicted = acted on minus the lead): the
  // innovation is the feature's own velocity u, and the smoothed estimate converges to it, so
  // the feature acted on tends to seen + lead_steps * u.
  MotionLeadOptions o;
  o.lead_steps = 4.0;
  MotionLead lead(o);
  const Eigen::VectorXd u = v2(0.01, -0.02);
  Eigen::VectorXd acted;
  for (int t = 0; t < 40; ++t) {
    const Eigen::VectorXd seen = v2(0.3, 0.6) + t * u;
    acted = lead.lead(seen);
    lead.predicted(seen, acted, acted);  // a still head: the SMP predicts no change
  }
  EXPECT_TRUE(lead.own_motion().isApprox(u, 1e-9));
  EXPECT_TRUE(acted.isApprox(v2(0.3, 0.6) + 39 * u + 4.0 * u, 1e-9));
}

TEST(MotionLead, ARestingFeatureOrAFreshSightingIsNotLed) {
  MotionLead lead;
  // Small prediction errors (below the dead zone) are not motion.
  Eigen::VectorXd seen = v2(0.5, 0.5);
  for (int t = 0; t < 10; ++t) {
    const Eigen::VectorXd acted = lead.lead(seen);
    EXPECT_TRUE(acted.isApprox(seen));
    lead.predicted(seen, acted, acted + v2(0.002, 0.0));
  }
  // After the feature was lost, its first sighting carries no motion, however far it jumped.
  lead.lost();
  const Eigen::VectorXd far = v2(0.9, 0.1);
  EXPECT_TRUE(lead.lead(far).isApprox(far));
  EXPECT_NEAR(lead.own_motion().norm(), 0.0, 1e-15);
}

TEST(MotionLead, WhileHiddenTheEstimateCoastsByItsOwnMotionAndTheHeadsPredictedEffect) {
  // The feature moves by u a cycle on its own, and each head move shifts it by d, which the SMP
  // predicts exactly. Once the own motion is learned, the feature hides for 10 cycles: the
  // coasting estimate (the SMP's prediction plus the kept own motion) is the true feature at
  // every one of them, and the next sighting carries on the same motion.
  MotionLeadOptions o;
  o.lead_steps = 0.0;
  MotionLead lead(o);
  const Eigen::VectorXd u = v2(0.01, -0.02), d = v2(-0.005, 0.004);
  Eigen::VectorXd truth = v2(0.3, 0.6), acted;
  EXPECT_FALSE(lead.coast(acted));  // nothing to coast from yet
  for (int t = 0; t < 60; ++t) {
    const bool hidden = t >= 40 && t < 50;
    if (hidden) {
      ASSERT_TRUE(lead.coast(acted));
      EXPECT_TRUE(acted.isApprox(truth, 1e-9)) << "cycle " << t;
    } else {
      acted = lead.lead(truth);
    }
    lead.predicted(acted, acted, acted + d);
    truth += u + d;
  }
  EXPECT_TRUE(lead.own_motion().isApprox(u, 1e-9));
}

}  // namespace
}  // namespace ontogeny::learning::pas
