#include "experiments/headlines.h"

#include <fmt/format.h>

#include "experiments/grasping/grasping_results.h"

namespace ontogeny::experiments {

std::vector<Headline> headlines(const std::string& experiment) {
  // Paper 001 (handeye: Fig. 9-16 and the text; the mean over arms, maturity the later arm's).
  if (experiment == "handeye") {
    return {{"reach_success_at_80", "~0.70"},
            {"reach_success_final", ""},
            {"reach_error_mm_final", ""},
            {"maturity_movement", "~110-125", true},
            {"last_repeated_movement", "110-125"},
            {"repeated_fraction_first_60", "> 0.90 (before ~80)"},
            {"links_new", "77"},
            {"links_multiple", "14"},
            {"repeated_movements_total", "~90"}};
  }
  // Paper 002 (pas-head, pas-arm).
  if (experiment == "pas-head") {
    return {{"tracking_residual_error", "0.01-0.02"},
            {"reacquire_seconds", ""},
            {"tracking_error_occluded", ""},
            {"evading_min_distance", ""},
            {"exploration_samples", "48"},
            {"sequences", "5"}};
  }
  if (experiment == "pas-arm") {
    return {{"reach_final_visual_error", "~0.2"}, {"reach_success_rate", ""},
            {"reach_success_rate_strict", ""},    {"tip_prediction_horizon_ms", "150"},
            {"exploration_samples", "126"},       {"sequences", "11"}};
  }
  // Paper 000 gives no saccade figures.
  if (experiment == "saccades") {
    return {{"fixation_success_rate_final", ""},
            {"saccade_error_px_final", ""},
            {"saccades_to_fixate_final", ""},
            {"detection_rate_final", ""}};
  }
  // Paper 000, Fig. 8: "every request successful after stage 6".
  if (experiment == "reaching") {
    return {{"reach_success_stages_7_to_10", "1"}, {"reaches_carried_out_stages_7_to_10", ""}};
  }
  // Paper 000, Table IV (kTableIV, which the grasping report also draws from); the whole study
  // adds its recognition ("recognising objects in most of the cases") before the closures.
  if (experiment == "grasping" || experiment == "infant") {
    std::vector<Headline> out;
    if (experiment == "infant") {
      out.push_back({"recognition_success_total", "most cases"});
      out.push_back({"proto_objects_total", ""});
      out.push_back({"reach_success_stages_7_to_10", "1"});
    }
    for (const char* toy : {"hammer", "ball", "cube"}) {
      for (const grasping::PaperClosure& p : grasping::kTableIV) {
        if (std::string(p.toy) != toy) continue;
        out.push_back({fmt::format("closure_percent_{}", toy), fmt::format("{:g}", p.mean)});
        out.push_back({fmt::format("closure_sd_{}", toy), fmt::format("{:g}", p.sd)});
      }
    }
    return out;
  }
  // Paper 003 gives no numbers for these.
  if (experiment == "scaffolding") {
    return {{"guided_lift_success_rate", ""}, {"unguided_lift_success_rate", ""},
            {"handle_precision_train", ""},   {"handle_recall_train", ""},
            {"handle_precision_novel", ""},   {"false_handle_fraction_no_handle", ""}};
  }
  return {};
}

}  // namespace ontogeny::experiments
