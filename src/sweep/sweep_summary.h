#pragma once
// The aggregate of a sweep's run folders (sweep.h): per condition and numeric headline key, the
// median, the quartiles and a bootstrap 95 % interval of the median.

#include <map>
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

// A run's values: `columns` one per key (sweep.csv's): each number of its summary.json, and each
// number in a list as `key[i]`, counting from 1 (a per-stage list's stage i; strings, booleans
// and nulls left out). `pooled` several per key: where the run names its arms (`arm_names`),
// each key every arm has as `<arm>_<key>`, the arms' values together as `<key>[arms]`. A null
// of a headline whose null means never (headlines.h) is +infinity, "never" in the outputs.
struct RunValues {
  std::map<std::string, double> columns;
  std::map<std::string, std::vector<double>> pooled;
};

// Key order with digit runs compared as numbers: `x[2]` before `x[10]`.
struct NaturalLess {
  bool operator()(const std::string& a, const std::string& b) const;
};

// Reads every complete run's summary.json (RunValues) and summarises each condition, keys in
// NaturalLess order; `experiment` names the headlines whose null means never.
std::vector<ConditionSummary> summarise(const std::vector<SweepRun>& runs,
                                        const std::string& experiment = "");

// DIR/sweep.csv (one row per run: its condition, seed, completeness, grid values and every
// numeric key), DIR/summary.csv (one row per condition and key) and DIR/report.html. Throws
// core::RunFolderError when they cannot be written.
void write_sweep_outputs(const SweepPlan& plan, const std::vector<SweepRun>& runs);

}  // namespace ontogeny::sweep
