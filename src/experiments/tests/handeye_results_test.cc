#include "experiments/handeye/handeye_results.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ontogeny::experiments::handeye {
namespace {

ReachTrial trial(bool linked, bool touched, double error_mm) {
  ReachTrial t;
  t.seen = true;
  t.linked = linked;
  t.touched = touched;
  t.error_mm = error_mm;
  return t;
}

TEST(ReachTest, RatesMediansAndHitsEnRoute) {
  ReachTest t;
  t.planned = 4;
  t.trials = {trial(true, true, 10), trial(true, true, 50), trial(true, false, 70),
              trial(false, false, 0)};
  EXPECT_TRUE(t.complete());
  EXPECT_DOUBLE_EQ(t.success_rate(), 0.5);
  EXPECT_EQ(t.linked(), 3);
  EXPECT_DOUBLE_EQ(*t.median_error_mm(), 50.0);  // over the three reaches made
  EXPECT_EQ(t.hits_en_route(37.0), 1);           // touched although the target missed
  ReachTest none;
  EXPECT_TRUE(std::isnan(none.success_rate()));
  EXPECT_FALSE(none.median_error_mm().has_value());
}

TEST(ArmResult, MaturityIsObservedOnlyBeforeTheLastMovement) {
  ArmResult a;
  for (int m = 0; m <= 10; ++m) a.rows.push_back({.movement = m});
  a.last_repeated_movement = 7;
  EXPECT_EQ(a.maturity_movement(), 7);
  a.last_repeated_movement = 10;  // still repeating at the end: not mature
  EXPECT_FALSE(a.maturity_movement().has_value());
  a.last_repeated_movement = 0;  // never repeated: the hand was never seen
  EXPECT_FALSE(a.maturity_movement().has_value());
}

TEST(ArmResult, SuccessAtUsesTheLastCompleteTestAtOrBefore) {
  ArmResult a;
  ReachTest t40{
      .movement = 40, .planned = 2, .trials = {trial(true, true, 5), trial(true, false, 60)}};
  ReachTest t80{
      .movement = 80, .planned = 2, .trials = {trial(true, true, 5), trial(true, true, 6)}};
  ReachTest t100{.movement = 100, .planned = 2, .trials = {trial(true, true, 5)}};  // stopped
  a.tests = {t40, t80, t100};
  EXPECT_DOUBLE_EQ(*a.success_at(79), 0.5);
  EXPECT_DOUBLE_EQ(*a.success_at(80), 1.0);
  EXPECT_DOUBLE_EQ(*a.success_at(200), 1.0);  // the partial test at 100 is not a result
  EXPECT_FALSE(a.success_at(39).has_value());
}

}  // namespace
}  // namespace ontogeny::experiments::handeye
