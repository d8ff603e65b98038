// Is it my hand: the pixel-to-gaze geometry in closed form (the inverse of a centring saccade),
// the predicted hand gaze from hand-regard links, and the match radius, inclusive.
#include "learning/recognition/hand_association.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ontogeny::learning::recognition {
namespace {

using reaching::Gaze;

const body::CameraIntrinsics kCamera{320, 240, 257.0, 257.0, 160.0, 120.0};

TEST(HandAssociation, PixelsToGazeByTheCamerasGeometry) {
  const Gaze fix{10.0, -20.0, 6.0};
  Gaze g = gaze_of_pixel(fix, {160.0, 120.0}, kCamera);  // the centre: the fixation itself
  EXPECT_DOUBLE_EQ(g.yaw_deg, 10.0);
  EXPECT_DOUBLE_EQ(g.pitch_deg, -20.0);
  EXPECT_DOUBLE_EQ(g.vergence_deg, 6.0);
  // f pixels right of and below the centre: atan(1) = 45 deg lower yaw and pitch.
  g = gaze_of_pixel(fix, {160.0 + 257.0, 120.0 + 257.0}, kCamera);
  EXPECT_NEAR(g.yaw_deg, 10.0 - 45.0, 1e-12);
  EXPECT_NEAR(g.pitch_deg, -20.0 - 45.0, 1e-12);
}

TEST(HandAssociation, TheHandIsWhereItsLinksPredictIt) {
  reaching::GazeReach arm;
  arm.learn({5.0, -30.0, 8.0}, Eigen::Vector3d(0.20, 0.10, 0.00), Eigen::VectorXd::Zero(6));
  arm.learn({-5.0, -25.0, 7.0}, Eigen::Vector3d(0.25, -0.05, 0.05), Eigen::VectorXd::Zero(6));
  // The hand 1 cm from the first link: its gaze. 10 cm from both: no prediction.
  const auto near = predicted_hand_gaze(arm, Eigen::Vector3d(0.21, 0.10, 0.00));
  ASSERT_TRUE(near.has_value());
  EXPECT_DOUBLE_EQ(near->yaw_deg, 5.0);
  EXPECT_DOUBLE_EQ(near->pitch_deg, -30.0);
  EXPECT_FALSE(predicted_hand_gaze(arm, Eigen::Vector3d(0.40, 0.30, 0.10)).has_value());
  // Seen exactly 3 deg from the prediction: the hand (inclusive); 3.1 deg away: not; with no
  // prediction for either arm: not.
  EXPECT_TRUE(is_hand({5.0, -27.0, 0.0}, {std::nullopt, near}));
  EXPECT_FALSE(is_hand({5.0 + 3.1, -30.0, 0.0}, {near}));
  EXPECT_FALSE(is_hand({5.0, -30.0, 0.0}, {std::nullopt, std::nullopt}));
  EXPECT_NEAR(gaze_distance_deg({0, 0, 0}, {3, 4, 9}), 5.0, 1e-12);
}

}  // namespace
}  // namespace ontogeny::learning::recognition
