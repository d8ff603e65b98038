#include "core/stats.h"

#include <gtest/gtest.h>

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

TEST(Stats, QuantileInterpolatesBetweenOrderStatistics) {
  const std::vector<double> v{10.0, 0.0, 30.0, 20.0};
  EXPECT_EQ(*quantile(v, 0.0), 0.0);
  EXPECT_EQ(*quantile(v, 1.0), 30.0);
  EXPECT_DOUBLE_EQ(*quantile(v, 0.5), *median(v));  // two implementations agree
  EXPECT_DOUBLE_EQ(*quantile(v, 0.25), 7.5);        // position 0.75 between 0 and 10
  EXPECT_THROW(quantile(v, 1.5), InternalError);
}

}  // namespace
}  // namespace ontogeny::core
