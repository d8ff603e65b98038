#pragma once
// The aggregate of a sweep's run folders (sweep.h): per condition and numeric headline key, the
// median, the quartiles and a bootstrap 95 % interval of the median.

#include <string>
#include <vector>

#include "sweep/sweep.h"

namespace ontogeny::sweep {

struct MetricSummary {
  std::string key;
  int n = 0;  // runs with a number for the key
  double median = 0.0, q1 = 0.0, q3 = 0.0;
  double ci_low = 0.0, ci_high = 0.0;  // bootstrap percentile interval of the median
};

struct ConditionSummary {
  int condition = 0;
  std::string label;
  int runs = 0, complete = 0;
  std::vector<MetricSummary> metrics;  // by key
};

// The median's bootstrap 95 % percentile interval: `resamples` resamples with replacement, drawn
// from a generator seeded with `seed` (so a sweep's summary is reproducible). Empty values are a
// failed check (core::InternalError).
std::pair<double, double> bootstrap_median_interval(const std::vector<double>& values,
                                                    int resamples = 2000, std::uint64_t seed = 1);

// Reads every run's summary.json (complete runs only; numbers only, booleans and lists left out)
// and summarises each condition.
std::vector<ConditionSummary> summarise(const std::vector<SweepRun>& runs);

// DIR/sweep.csv (one row per run: its condition, seed, completeness, grid values and every
// numeric key), DIR/summary.csv (one row per condition and key) and DIR/report.html. Throws
// core::RunFolderError when they cannot be written.
void write_sweep_outputs(const SweepPlan& plan, const std::vector<SweepRun>& runs);

}  // namespace ontogeny::sweep
