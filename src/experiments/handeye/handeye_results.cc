#include "experiments/handeye/handeye_results.h"

#include <algorithm>

namespace ontogeny::experiments::handeye {

double ReachTest::success_rate() const {
  if (trials.empty()) return 0.0;
  const auto hits = std::count_if(trials.begin(), trials.end(), [](const auto& t) { return t.touched; });
  return static_cast<double>(hits) / static_cast<double>(trials.size());
}

std::optional<double> ReachTest::median_error_mm() const {
  std::vector<double> e;
  for (const ReachTrial& t : trials) {
    if (t.linked) e.push_back(t.error_mm);
  }
  if (e.empty()) return std::nullopt;
  std::sort(e.begin(), e.end());
  const std::size_t n = e.size();
  return n % 2 ? e[n / 2] : 0.5 * (e[n / 2 - 1] + e[n / 2]);
}

std::optional<double> ArmResult::success_at(int movement) const {
  std::optional<double> out;
  for (const ReachTest& t : tests) {
    if (t.movement <= movement) out = t.success_rate();
  }
  return out;
}

}  // namespace ontogeny::experiments::handeye
