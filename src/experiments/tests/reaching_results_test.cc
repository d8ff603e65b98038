#include "experiments/reaching/reaching_results.h"

#include <gtest/gtest.h>

namespace ontogeny::experiments::reaching {
namespace {

RequestRecord request(int stage, bool carried_out, bool success) {
  RequestRecord r;
  r.stage = stage;
  r.carried_out = carried_out;
  r.success = success;
  return r;
}

// The later stages' success pools their reaches (not a mean of the stages' rates): stage 7's one
// reach succeeds, stage 9's two of three, stage 3's success and a request not carried out do not
// count; the oracle is the per-stage lists' counts, summed by hand.
TEST(ReachingSummary, TheLaterStagesSuccessPoolsTheirReaches) {
  ReachingResults r{ReachingSettings{}};
  for (int stage : {3, 7, 9}) r.stages.push_back({.stage = stage});
  r.requests = {request(3, true, true), request(7, true, true),  request(7, false, false),
                request(9, true, true), request(9, true, false), request(9, true, true)};
  const nlohmann::json s = r.summary();
  EXPECT_EQ(s["reaches_carried_out_stages_7_to_10"], 4);
  EXPECT_DOUBLE_EQ(s["reach_success_stages_7_to_10"].get<double>(), 3.0 / 4.0);
  EXPECT_DOUBLE_EQ(s["reach_success_per_stage"][6].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(s["reach_success_per_stage"][8].get<double>(), 2.0 / 3.0);
  EXPECT_NE(s["reach_success_stages_7_to_10"], (1.0 + 2.0 / 3.0) / 2.0);  // not the rates' mean

  ReachingResults none{ReachingSettings{}};
  none.requests = {request(8, false, false)};
  EXPECT_TRUE(none.summary()["reach_success_stages_7_to_10"].is_null());  // nothing carried out
}

// Spec O2's hand-regard reach error is the median over the stage's visually elicited movements
// of hand regard only: a reach request's movement and an elbow-locked one do not count.
TEST(ReachingSummary, TheHandRegardReachErrorIsTheStagesVisualMovementsMedian) {
  ReachingResults r{ReachingSettings{}};
  r.stages.push_back({.stage = 6});
  auto movement = [](int kind, bool request, double error) {
    MovementRecord m;
    m.stage = 6, m.kind = kind, m.request = request, m.target_error_m = error;
    return m;
  };
  r.movements = {movement(2, false, 0.01), movement(2, false, 0.03), movement(2, false, 0.02),
                 movement(2, true, 0.5), movement(1, false, 0.4)};
  const nlohmann::json s = r.summary();
  EXPECT_DOUBLE_EQ(s["hand_regard_reach_error_m_per_stage"][5].get<double>(), 0.02);
  EXPECT_TRUE(s["hand_regard_reach_error_m_per_stage"][4].is_null());
}

}  // namespace
}  // namespace ontogeny::experiments::reaching
