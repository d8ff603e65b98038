#pragma once
// Each experiment's headline metrics and the paper's value beside each: the one list of them,
// which the sweep's summary.csv and report.html show (sweep/sweep_summary.h). The README's table
// and the experiments' pages (docs/experiments/) quote the same values.

#include <string>
#include <vector>

namespace ontogeny::experiments {

// A headline metric: a numeric key of the experiment's summary.json and the paper's value for
// it as the paper gives it ("~0.70", "0.01-0.02"), or "" where the paper gives none. Where
// `null_means_never`, a null is an event that never came (a maturity not reached in the run):
// a sweep ranks it after every number instead of leaving the run out.
struct Headline {
  std::string key;
  std::string paper;
  bool null_means_never = false;
};

// The named experiment's headline metrics, in the order to show them; empty for an experiment
// with none listed or of an unknown name.
std::vector<Headline> headlines(const std::string& experiment);

}  // namespace ontogeny::experiments
