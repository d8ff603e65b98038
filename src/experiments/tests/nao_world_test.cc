#include "experiments/pas/nao_world.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/stats.h"
#include "experiments/experiment.h"

namespace ontogeny::experiments::nao_world {
namespace {

// A blob as color_blobs would report a disc of radius r at (cx, cy), with a strip of `cut`
// pixels' width removed through its middle (an arm link across the marker).
perception::Blob disc(double cx, double cy, double r, double cut = 0.0) {
  perception::Blob b;
  b.centroid = {cx, cy};
  b.area = M_PI * r * r - 2.0 * r * cut;
  b.x = static_cast<int>(cx - r);
  b.y = static_cast<int>(cy - r);
  b.width = b.height = static_cast<int>(2 * r);
  return b;
}

TEST(NaoWorld, MarkerFeatureIsTheNormalisedCentroidAndExtent) {
  const Eigen::VectorXd f = blob_feature(disc(159.5, 119.5, 30), 320, 240, true);
  ASSERT_EQ(f.size(), 3);
  EXPECT_DOUBLE_EQ(f[0], 0.5);
  EXPECT_DOUBLE_EQ(f[1], 0.5);
  EXPECT_DOUBLE_EQ(f[2], 60.0 / 240.0);  // the diameter over the image height
  EXPECT_EQ(blob_feature(disc(10, 10, 5), 320, 240, false).size(), 2);
}

TEST(NaoWorld, AStripCutThroughTheMarkerLeavesItsSizeButNotItsWholeness) {
  // The extent ignores a link crossing the marker; the area test notices a bite out of it.
  const auto whole = disc(100, 100, 20), crossed = disc(100, 100, 20, 8.0);
  EXPECT_DOUBLE_EQ(blob_feature(whole, 320, 240, true)[2],
                   blob_feature(crossed, 320, 240, true)[2]);
  EXPECT_TRUE(looks_whole(whole));
  // pi r^2 - 2 r w over pi r^2 = 1 - 2w/(pi r) = 0.75 < 0.8 for w = 8, r = 20.
  EXPECT_FALSE(looks_whole(crossed));
  EXPECT_TRUE(looks_whole(crossed, 0.7));
}

TEST(NaoWorld, MedianAndMeanOfNothingAreNull) {
  // The summaries' statistics: core::stats, written by number_or_null.
  EXPECT_TRUE(number_or_null(core::median({})).is_null());
  EXPECT_TRUE(number_or_null(core::mean({})).is_null());
  EXPECT_DOUBLE_EQ(number_or_null(core::median({3.0, 1.0, 2.0})).get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(number_or_null(core::median({4.0, 1.0, 3.0, 2.0})).get<double>(), 2.5);
  EXPECT_DOUBLE_EQ(number_or_null(core::mean({1.0, 2.0, 6.0})).get<double>(), 3.0);
}

}  // namespace
}  // namespace ontogeny::experiments::nao_world

namespace ontogeny::experiments::nao_world {
namespace {

// The feature follows a sine; each prediction is where it will be `shift` steps later.
struct SineTrack {
  std::vector<Eigen::VectorXd> predicted;
  std::vector<bool> counted;
  std::vector<std::optional<Eigen::VectorXd>> seen;
  std::vector<int> segment;
};

Eigen::VectorXd sine_at(int t) {
  Eigen::VectorXd v(2);
  v << std::sin(0.1 * t), std::cos(0.07 * t);
  return v;
}

SineTrack sine_track(int n, int shift) {
  SineTrack s;
  for (int t = 0; t < n; ++t) {
    s.predicted.push_back(sine_at(t + shift));
    s.counted.push_back(t % 5 != 0);
    s.seen.push_back(t % 7 == 0 ? std::nullopt : std::optional<Eigen::VectorXd>(sine_at(t)));
    s.segment.push_back(0);
  }
  return s;
}

TEST(NaoWorld, PredictionLagsFindTheShiftBetweenPredictionAndSighting) {
  // Lag 3 must match exactly and be the best, by median and by mean; steps not counted, and
  // frames that saw nothing, are skipped.
  const int shift = 3;
  const SineTrack s = sine_track(200, shift);
  for (const bool median : {true, false}) {
    const PredictionLags lags =
        prediction_lags(s.predicted, s.counted, s.seen, s.segment, {.max_lag = 6, .median = median});
    ASSERT_EQ(lags.error.size(), 7u);
    EXPECT_EQ(lags.best_lag, shift);
    EXPECT_NEAR(*lags.error[shift], 0.0, 1e-12);
    EXPECT_GT(*lags.error[0], *lags.error[1]);
    EXPECT_GT(*lags.error[6], *lags.error[5]);
    // Out to the longest lag the 3-ahead predictor beats no change (exact only at lag 0); at
    // lag 1 no change is nearer.
    EXPECT_GT(*lags.error[1], *lags.no_change_error[1]);
    EXPECT_EQ(*lags.no_change_error[0], 0.0);
    EXPECT_EQ(lags.beats_no_change_to, 6);
  }
  // Nothing seen: no lag is best.
  const PredictionLags blind = prediction_lags(
      s.predicted, s.counted, std::vector<std::optional<Eigen::VectorXd>>(200), s.segment, {});
  EXPECT_EQ(blind.best_lag, -1);
  EXPECT_FALSE(blind.error[1].has_value());
}

TEST(NaoWorld, PredictionLagsCountLagZeroOnlyWhenAsked) {
  // A prediction that is the feature itself (no look ahead) is best at lag 0, unless lag 0 is
  // left out (the old metric), when lag 1 is the nearest.
  const SineTrack s = sine_track(200, 0);
  EXPECT_EQ(prediction_lags(s.predicted, s.counted, s.seen, s.segment, {}).best_lag, 0);
  EXPECT_EQ(prediction_lags(s.predicted, s.counted, s.seen, s.segment, {.lag_zero_counts = false})
                .best_lag,
            1);
}

TEST(NaoWorld, PredictionLagsNeverCrossASegmentAndGiveTheNoChangeErrorOfARamp) {
  // A ramp rising 0.01 per step in segments of 10 steps, each restarting at 0: no change is off
  // by exactly 0.01 * lag within a segment, and a lag past a segment's end compares nothing.
  SineTrack s;
  for (int t = 0; t < 40; ++t) {
    Eigen::VectorXd v(1);
    v << 0.01 * (t % 10);
    s.predicted.push_back(v);
    s.counted.push_back(true);
    s.seen.emplace_back(v);
    s.segment.push_back(t / 10);
  }
  const PredictionLags lags = prediction_lags(s.predicted, s.counted, s.seen, s.segment, {});
  for (int lag = 0; lag <= 8; ++lag) {
    EXPECT_NEAR(*lags.no_change_error[static_cast<std::size_t>(lag)], 0.01 * lag, 1e-12) << lag;
  }
  // The median is not pulled by outliers as the mean is: one wild sighting.
  s.seen[5]->operator[](0) = 100.0;
  const PredictionLags median = prediction_lags(s.predicted, s.counted, s.seen, s.segment, {});
  const PredictionLags mean =
      prediction_lags(s.predicted, s.counted, s.seen, s.segment, {.median = false});
  EXPECT_NEAR(*median.error[1], 0.01, 1e-12);
  EXPECT_GT(*mean.error[1], 1.0);
}

}  // namespace
}  // namespace ontogeny::experiments::nao_world
