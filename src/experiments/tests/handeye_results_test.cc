#include "experiments/handeye/handeye_results.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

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

// The definition read literally: try every M and every complete window after it.
std::optional<int> windowed_maturity_by_brute_force(const std::vector<int>& events, int last,
                                                    int window, int allowed) {
  if (events.empty()) return std::nullopt;
  for (int m = 0; m + window <= last; ++m) {
    bool every_window_holds = true;
    for (int start = m + 1; start + window - 1 <= last; ++start) {
      const auto n = std::count_if(events.begin(), events.end(),
                                   [&](int e) { return e >= start && e < start + window; });
      every_window_holds = every_window_holds && n <= allowed;
    }
    if (every_window_holds) return m;
  }
  return std::nullopt;
}

TEST(WindowedMaturity, ClosedFormCases) {
  // Repeats at 1..10 and a stray one at 150: mature after movement 9 (the last close pair's
  // first), although the last repeat is at 150.
  std::vector<int> events;
  for (int m = 1; m <= 10; ++m) events.push_back(m);
  events.push_back(150);
  EXPECT_EQ(windowed_maturity(events, 200, 25, 1), 9);
  // Two repeats 24 apart share a window; 25 apart do not.
  EXPECT_EQ(windowed_maturity({100, 124}, 200, 25, 1), 100);
  EXPECT_EQ(windowed_maturity({100, 125}, 200, 25, 1), 0);
  // Still repeating at the end: no complete window after the last close pair.
  EXPECT_FALSE(windowed_maturity({190, 195}, 200, 25, 1).has_value());
  EXPECT_EQ(windowed_maturity({175, 176}, 200, 25, 1), 175);
  // Never repeated means the hand was never seen: nothing developed, so nothing matured.
  EXPECT_FALSE(windowed_maturity({}, 200, 25, 1).has_value());
}

TEST(WindowedMaturity, AgreesWithTheDefinitionReadLiterally) {
  std::mt19937_64 rng(15);
  std::uniform_int_distribution<int> last_of(30, 120), allowed_of(0, 2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const int last = last_of(rng);
    const double rate = u(rng) * 0.5;
    std::vector<int> events;
    for (int m = 1; m <= last; ++m) {
      // Repeats thin out with the movement index, as in development.
      if (u(rng) < rate * (1.0 - static_cast<double>(m) / last)) events.push_back(m);
    }
    const int allowed = allowed_of(rng);
    EXPECT_EQ(windowed_maturity(events, last, 10, allowed),
              windowed_maturity_by_brute_force(events, last, 10, allowed))
        << "trial " << trial;
  }
}

TEST(ArmResult, MaturityCountsOnlyRepeatsThatMadeALink) {
  ArmResult a;
  for (int m = 0; m <= 100; ++m) a.rows.push_back({.movement = m, .kind = 1});
  for (int m : {5, 10, 60}) {
    a.rows[static_cast<std::size_t>(m)].kind = 0;
    a.rows[static_cast<std::size_t>(m)].links_made = 1;
  }
  a.rows[70].kind = 0;  // a repeat that found its link already there
  EXPECT_EQ(a.maturity_movement(), 5);
  a.rows[70].links_made = 2;  // now 60 and 70 share a window
  EXPECT_EQ(a.maturity_movement(), 60);
}

TEST(ArmResult, RepeatedFractionFirstCountsEveryMovement) {
  ArmResult a;
  for (int m = 0; m <= 10; ++m) a.rows.push_back({.movement = m, .kind = m % 2 ? 0 : 2});
  EXPECT_DOUBLE_EQ(*a.repeated_fraction_first(4), 0.5);  // 1 and 3 of 1..4; row 0 is no movement
  EXPECT_DOUBLE_EQ(*a.repeated_fraction_first(10), 0.5);
  EXPECT_FALSE(a.repeated_fraction_first(11).has_value());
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
