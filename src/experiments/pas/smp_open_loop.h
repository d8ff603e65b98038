#pragma once
// An open-loop test of the SMP's m-step predictions (issue 15): from home, each exploration
// sequence's move of m steps (eq. 7-8, as the PAS commands it) is commanded in one cycle, and
// the feature the SMP predicted for it (eq. 9-10) is compared with the feature seen 0..max_lag
// cycles later, against a predictor that says the feature stays where it was.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "body/body.h"
#include "learning/pas/exploration.h"
#include "learning/pas/pas.h"

namespace ontogeny::experiments::pas {

// One commanded move: sequence `sequence` (moving `dof`) over m steps, and what followed.
struct OpenLoopMove {
  int sequence = 0;
  int dof = 0;
  int m = 0;
  // Per lag 0..max_lag: |v_0 + dv_s(c, m) - seen| and |v_0 - seen|; nullopt where not seen.
  std::vector<std::optional<double>> error = {};
  std::vector<std::optional<double>> no_change_error = {};
};

struct OpenLoopOptions {
  int max_m = 8;
  int max_lag = 8;
  double cycle_seconds = 0.05;
};

// Runs the test on `arm` from `home`; the body ends at home. Moves whose start the observer does
// not see are left out.
std::vector<OpenLoopMove> smp_open_loop(body::Body& body, const std::string& arm,
                                        const Eigen::VectorXd& home,
                                        const learning::pas::PredictiveActionSelector& pas,
                                        const learning::pas::ExplorationData& exploration,
                                        const learning::pas::FeatureObserver& observe,
                                        const OpenLoopOptions& options = {});

// Per m = 1..max_m (index m - 1): the median over moves of error[lag] (or no_change_error[lag]
// if `no_change`); nullopt where no move was seen then.
std::vector<std::optional<double>> median_by_m(const std::vector<OpenLoopMove>& moves, int lag,
                                               bool no_change, int max_m);
// Per m: the lag of smallest median error, -1 where none.
std::vector<int> best_lag_by_m(const std::vector<OpenLoopMove>& moves, int max_m, int max_lag);

}  // namespace ontogeny::experiments::pas
