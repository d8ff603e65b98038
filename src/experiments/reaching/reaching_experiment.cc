#include "experiments/reaching/reaching_experiment.h"

#include <fmt/format.h>

#include <random>

#include "core/progress.h"
#include "core/stage_controller.h"
#include "experiments/icub_toys.h"
#include "experiments/reaching/icub_eyes.h"
#include "experiments/reaching/reaching_results.h"
#include "experiments/reaching/reaching_session.h"
#include "experiments/reaching/reaching_settings.h"
#include "sim/icub_platform.h"

namespace ontogeny::experiments {

using reaching::ReachingResults;
using reaching::ReachingSettings;

namespace {

class Protocol {
 public:
  Protocol(const RunContext& ctx, ReachingResults& out, std::vector<sim::ObjectModel> toys)
      : ctx_(ctx),
        out_(out),
        s_(out.settings),
        toys_(std::move(toys)),
        params_(reaching::icub_platform(s_, toys_)),
        body_(sim::make_icub_platform(params_)),
        eyes_(*body_, perception::FeatureOptions{}, s_.eyes),
        lcas_(core::paper000_stages()),
        rng_(static_cast<std::uint64_t>(s_.seed)),
        session_(s_, params_, toys_, lcas_, rng_, {out_.movements, out_.requests, out_.target}) {
    if (s_.platform_toys == "away") clear_platform_toys(*body_);
    session_.attach(*body_, eyes_);
    if (out_.keep_views) eyes_.keep_views(&out_.views);
    for (const auto& t : toys_) out_.toys.push_back(t.name);
    while (lcas_.stage() < s_.first_stage) lcas_.force_advance("lcas.first_stage", 0.0, 0);
  }

  bool run() {
    const SimTimeKeeper time(out_.sim_seconds, *body_);
    const int stages = s_.last_stage - s_.first_stage + 1;
    core::Progress progress("reaching", stages, ctx_.show_progress);
    for (int stage = s_.first_stage; stage <= s_.last_stage; ++stage) {
      if (!run_stage(stage)) return false;
      progress.update(stage - s_.first_stage + 1, fmt::format("stage {}", stage));
      if (stage < s_.last_stage) advance(stage);
    }
    progress.finish("done");
    return true;
  }

 private:
  bool run_stage(int stage) {
    eyes_.set_stage(lcas_.constraints().vision_stage);
    reaching::StageRecord record;
    record.stage = stage;
    const std::optional<double> hand_regard =
        session_.hand_regard_phase(stage, ctx_.stop_requested);
    if (!hand_regard) return false;
    record.hand_regard_s = *hand_regard;
    auto& arms = session_.arms();
    for (int t = 0; t < static_cast<int>(toys_.size()); ++t) {
      for (int r = 0; r < s_.requests_per_toy; ++r) {
        if (ctx_.stop_requested) return false;
        session_.request(stage, t, arms[static_cast<std::size_t>(r % 2)]);
      }
    }
    const reaching::Arm &l = arms[0], &rt = arms[1];
    record.k_left = l.reach.k_pop(), record.k_right = rt.reach.k_pop();
    record.m_left = l.reach.m_map().size(), record.m_right = rt.reach.m_map().size();
    record.v_left = l.gaze.v_pop(), record.v_right = rt.gaze.v_pop();
    record.saturated_left = session_.saturated(l), record.saturated_right = session_.saturated(rt);
    out_.stages.push_back(record);
    return true;
  }

  // A stage's end: LCAS lifts to the next row, and says why.
  void advance(int stage) {
    const std::string reason = session_.stage_end_reason();
    lcas_.force_advance(reason, body_->time(), 0);
    out_.transitions.push_back(
        {{"from", stage}, {"to", stage + 1}, {"time", body_->time()}, {"reason", reason}});
  }

  const RunContext& ctx_;
  ReachingResults& out_;
  const ReachingSettings& s_;
  std::vector<sim::ObjectModel> toys_;
  sim::IcubPlatformParams params_;
  std::unique_ptr<sim::MujocoBody> body_;
  reaching::IcubEyes eyes_;
  core::StageController lcas_;
  std::mt19937_64 rng_;
  reaching::ReachingSession session_;
};

}  // namespace

core::ConfigSchema ReachingExperiment::schema() const {
  return core::declare_keys<ReachingSettings>();
}

void ReachingExperiment::validate(const core::Config& c) const {
  const ReachingSettings s = core::read_keys<ReachingSettings>(c);
  core::require_valid(s.robot, "robot.");
  core::require_valid(s.reach, "reach.");
  core::require_valid(s.gaze, "gaze.");
  core::require_valid(s.reflexes, "reflexes.");
  if (s.first_stage > s.last_stage) {
    throw core::ConfigError(fmt::format(
        "config keys 'lcas.first_stage' and 'lcas.last_stage': the first stage ({}) is after the "
        "last ({})",
        s.first_stage, s.last_stage));
  }
  const std::vector<sim::ObjectModel> toys = load_icub_toys(s.objects_dir);
  require_model_builds([&] { sim::make_icub_platform(reaching::icub_platform(s, toys)); });
}

std::unique_ptr<Results> ReachingExperiment::make_results(const core::Config& c) const {
  return std::make_unique<ReachingResults>(core::read_keys<ReachingSettings>(c));
}

bool ReachingExperiment::run(const RunContext& ctx, Results& results) const {
  auto& out = results_as<ReachingResults>(results);
  Protocol protocol(ctx, out, load_icub_toys(out.settings.objects_dir));
  return protocol.run();
}

}  // namespace ontogeny::experiments
