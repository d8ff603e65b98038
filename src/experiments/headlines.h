#pragma once
// Each experiment's headline metrics and the paper's value beside each: the one list of them,
// which the sweep's summary.csv and report.html show (sweep/sweep_summary.h). The README's table
// and the experiments' pages (docs/experiments/) quote the same values.

#include <string>
#include <vector>

namespace ontogeny::experiments {

// A headline metric: a numeric key of the experiment's summary.json and the paper's value for
// it as the paper gives it ("~0.70", "0.01-0.02"), or "" where the paper gives none.
struct Headline {
  std::string key;
  std::string paper;
};

// The named experiment's headline metrics, in the order to show them; empty for an experiment
// with none listed (reaching: its headlines are per-stage lists, which a sweep does not
// aggregate) or of an unknown name.
std::vector<Headline> headlines(const std::string& experiment);

}  // namespace ontogeny::experiments
