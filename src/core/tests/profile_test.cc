#include "core/profile.h"

#include <gtest/gtest.h>

#include <chrono>

namespace ontogeny::core {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Keeps the thread busy for a moment, so that a section has time to charge.
void spin() {
  const auto start = Clock::now();
  while (seconds_since(start) < 1e-3) {
  }
}

TEST(Profile, OffByDefaultAndChargesNothing) {
  enable_profiling(false);
  {
    const ProfileScope scope(ProfileSection::kLearner);
    spin();
  }
  EXPECT_FALSE(profiling_enabled());
  EXPECT_EQ(profile_totals().calls_of(ProfileSection::kLearner), 0);
  EXPECT_EQ(profile_totals().of(ProfileSection::kLearner), 0.0);
}

TEST(Profile, NestedScopesAreExclusiveAndAddUpToNoMoreThanTheWallTime) {
  enable_profiling(true);
  const auto start = Clock::now();
  {
    const ProfileScope learner(ProfileSection::kLearner);
    spin();
    {
      const ProfileScope physics(ProfileSection::kPhysics);
      spin();
    }
    {
      const ProfileScope physics(ProfileSection::kPhysics);
      spin();
    }
  }
  const double wall = seconds_since(start);
  const ProfileTotals t = profile_totals();
  enable_profiling(false);
  EXPECT_EQ(t.calls_of(ProfileSection::kLearner), 1);
  EXPECT_EQ(t.calls_of(ProfileSection::kPhysics), 2);
  EXPECT_GT(t.of(ProfileSection::kLearner), 0.0);
  EXPECT_GT(t.of(ProfileSection::kPhysics), 0.0);
  EXPECT_LE(t.of(ProfileSection::kLearner) + t.of(ProfileSection::kPhysics), wall);
  EXPECT_EQ(t.of(ProfileSection::kRasterise), 0.0);
}

TEST(Profile, TurningItOnAgainStartsFromZero) {
  enable_profiling(true);
  { const ProfileScope scope(ProfileSection::kDetectors); }
  enable_profiling(true);
  EXPECT_EQ(profile_totals().calls_of(ProfileSection::kDetectors), 0);
  enable_profiling(false);
}

}  // namespace
}  // namespace ontogeny::core
