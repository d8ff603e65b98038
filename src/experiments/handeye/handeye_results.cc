#include "experiments/handeye/handeye_results.h"

#include <algorithm>
#include <cmath>

namespace ontogeny::experiments::handeye {

double ReachTest::success_rate() const {
  if (trials.empty()) return NAN;
  const auto hits =
      std::count_if(trials.begin(), trials.end(), [](const auto& t) { return t.touched; });
  return static_cast<double>(hits) / static_cast<double>(trials.size());
}

int ReachTest::linked() const {
  return static_cast<int>(
      std::count_if(trials.begin(), trials.end(), [](const auto& t) { return t.linked; }));
}

int ReachTest::hits_en_route(double contact_distance_mm) const {
  return static_cast<int>(std::count_if(trials.begin(), trials.end(), [&](const auto& t) {
    return t.touched && t.linked && t.error_mm > contact_distance_mm;
  }));
}

std::optional<double> ReachTest::median_error_mm() const {
  std::vector<double> e;
  for (const ReachTrial& t : trials) {
    if (t.linked) e.push_back(t.error_mm);
  }
  if (e.empty()) return std::nullopt;
  return median(e);
}

std::optional<double> ArmResult::success_at(int movement) const {
  std::optional<double> out;
  for (const ReachTest& t : tests) {
    if (t.movement <= movement && t.complete()) out = t.success_rate();
  }
  return out;
}

std::optional<int> ArmResult::maturity_movement() const {
  const int last_movement = rows.empty() ? 0 : rows.back().movement;
  // Never repeated means the hand was never seen: nothing developed, so nothing matured.
  if (last_repeated_movement == 0 || last_repeated_movement >= last_movement) return std::nullopt;
  return last_repeated_movement;
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace ontogeny::experiments::handeye
