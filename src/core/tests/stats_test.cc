#include "core/stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/check.h"

namespace ontogeny::core {
namespace {

TEST(Stats, AnEmptySampleHasNoMedianMeanOrQuantile) {
  EXPECT_FALSE(median({}).has_value());
  EXPECT_FALSE(mean({}).has_value());
  EXPECT_FALSE(quantile({}, 0.5).has_value());
}

TEST(Stats, MedianOfOddAndEvenCounts) {
  EXPECT_EQ(*median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_EQ(*median({4.0, 1.0, 3.0, 2.0}), 2.5);
  EXPECT_EQ(*median({5.0}), 5.0);
}

TEST(Stats, MeanIsTheSumOverTheCount) { EXPECT_DOUBLE_EQ(*mean({1.0, 2.0, 6.0}), 3.0); }

// Closed form: {2, 4, 4, 4, 5, 5, 7, 9} has squared deviations summing to 32, so 32 / 7.
TEST(Stats, SampleStandardDeviationUsesNMinusOne) {
  EXPECT_DOUBLE_EQ(*sample_standard_deviation({2, 4, 4, 4, 5, 5, 7, 9}), std::sqrt(32.0 / 7.0));
  EXPECT_FALSE(sample_standard_deviation({1.0}).has_value());
  EXPECT_DOUBLE_EQ(*sample_standard_deviation({3.0, 3.0}), 0.0);
}

TEST(Stats, QuantileInterpolatesBetweenOrderStatistics) {
  const std::vector<double> v{10.0, 0.0, 30.0, 20.0};
  EXPECT_EQ(*quantile(v, 0.0), 0.0);
  EXPECT_EQ(*quantile(v, 1.0), 30.0);
  EXPECT_DOUBLE_EQ(*quantile(v, 0.5), *median(v));  // two implementations agree
  EXPECT_DOUBLE_EQ(*quantile(v, 0.25), 7.5);        // position 0.75 between 0 and 10
  EXPECT_THROW(quantile(v, 1.5), InternalError);
  // An infinity (a sweep's "never") ranks last and interpolates to itself, never to NaN.
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(*quantile({1.0, inf, inf}, 0.75), inf);
  EXPECT_EQ(*quantile({1.0, 2.0, inf}, 0.5), 2.0);
  EXPECT_EQ(*quantile({1.0, 2.0, inf}, 0.75), inf);
  EXPECT_EQ(*median({1.0, 2.0, inf, inf}), inf);
}

}  // namespace
}  // namespace ontogeny::core
