#include "core/stage_controller.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/check.h"

namespace ontogeny::core {
namespace {

constexpr int kVisionStages = 10;  // paper 000 Fig. 2

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

}  // namespace

const std::vector<ArmMovementMix>& paper000_arm_timeline() {
  // Paper 000 Table II: R reflex-only, E elbow locked, V visually elicited, percent of movements.
  static const std::vector<ArmMovementMix> table = {
      {"1-7 weeks", 100, 0, 0, "open"},
      {"8-9 weeks", 60, 30, 10, "open/closed/open"},
      {"10-11 weeks", 40, 50, 10, "open/closed/open"},
      {"12-13 weeks", 20, 60, 20, "open/closed/open"},
      {"14-15 weeks", 10, 30, 60, "open/closed/open"},
      {"16-17 weeks", 0, 0, 100, "open"},
      {"18+ weeks", 0, 0, 100, "open"},
  };
  return table;
}

bool Constraints::locked(const std::string& joint) const {
  return std::find(locked_joints.begin(), locked_joints.end(), joint) != locked_joints.end();
}

std::vector<Constraints> paper000_stages() {
  const int rows = static_cast<int>(paper000_arm_timeline().size());
  std::vector<Constraints> stages;
  for (int k = 1; k <= kVisionStages; ++k) stages.push_back({k, {}, std::min(k, rows)});
  return stages;
}

void lock_until(std::vector<Constraints>& stages, const std::vector<std::string>& joints,
                int first_free_stage) {
  const int n = static_cast<int>(stages.size());
  ONTOGENY_CHECK(first_free_stage >= 1 && first_free_stage <= n + 1,
                 "lock_until: first free stage must be in 1..{}, got {}", n + 1, first_free_stage);
  for (int k = 0; k < first_free_stage - 1; ++k) {
    auto& locked = stages[static_cast<std::size_t>(k)].locked_joints;
    for (const std::string& j : joints) {
      if (std::find(locked.begin(), locked.end(), j) == locked.end()) locked.push_back(j);
    }
  }
}

StageController::StageController(std::vector<Constraints> stages,
                                 std::vector<ArmMovementMix> arm_timeline)
    : stages_(std::move(stages)), arm_timeline_(std::move(arm_timeline)) {
  ONTOGENY_CHECK(!stages_.empty(), "StageController: the schedule has no stages");
  ONTOGENY_CHECK(!arm_timeline_.empty(), "StageController: the arm-movement timeline has no rows");
  const int rows = static_cast<int>(arm_timeline_.size());
  for (std::size_t i = 0; i < stages_.size(); ++i) {
    const Constraints& c = stages_[i];
    const std::size_t stage = i + 1;
    ONTOGENY_CHECK(c.vision_stage >= 1 && c.vision_stage <= kVisionStages,
                   "StageController: stage {} has vision stage {}, expected 1..{}", stage,
                   c.vision_stage, kVisionStages);
    ONTOGENY_CHECK(c.arm_stage >= 1 && c.arm_stage <= rows,
                   "StageController: stage {} has arm row {}, expected 1..{}", stage, c.arm_stage,
                   rows);
    if (i == 0) continue;
    // LCAS lifts constraints; it never imposes one again.
    const Constraints& p = stages_[i - 1];
    ONTOGENY_CHECK(c.vision_stage >= p.vision_stage,
                   "StageController: stage {} lowers the vision stage from {} to {}; a constraint "
                   "once lifted stays lifted",
                   stage, p.vision_stage, c.vision_stage);
    ONTOGENY_CHECK(c.arm_stage >= p.arm_stage,
                   "StageController: stage {} lowers the arm row from {} to {}", stage, p.arm_stage,
                   c.arm_stage);
    for (const std::string& j : c.locked_joints) {
      ONTOGENY_CHECK(p.locked(j),
                     "StageController: stage {} locks joint '{}', which stage {} left free", stage,
                     j, i);
    }
  }
}

void StageController::watch(const std::string& learner, const SaturationOptions& options) {
  ONTOGENY_CHECK(!learner.empty(), "StageController::watch: empty learner name");
  ONTOGENY_CHECK(watched_.count(learner) == 0,
                 "StageController::watch: learner '{}' is already watched", learner);
  ONTOGENY_CHECK(options.window > 0,
                 "StageController::watch('{}'): window must be > 0 reports, got {}", learner,
                 options.window);
  ONTOGENY_CHECK(std::isfinite(options.threshold) && options.threshold >= 0.0,
                 "StageController::watch('{}'): threshold must be a finite number >= 0, got {}",
                 learner, options.threshold);
  Watched w;
  w.state.name = learner;
  w.state.options = options;
  watched_.emplace(learner, std::move(w));
}

void StageController::unwatch(const std::string& learner) {
  const bool erased = watched_.erase(learner) != 0;
  ONTOGENY_CHECK(erased, "StageController::unwatch: unknown learner '{}'", learner);
}

const LearnerState& StageController::learner(const std::string& name) const {
  const auto it = watched_.find(name);
  ONTOGENY_CHECK(it != watched_.end(), "StageController: unknown learner '{}' (watched: {})", name,
                 join(learners()));
  return it->second.state;
}

std::vector<std::string> StageController::learners() const {
  std::vector<std::string> names;
  for (const auto& [name, w] : watched_) names.push_back(name);
  return names;
}

bool StageController::all_saturated() const {
  if (watched_.empty()) return false;
  return std::all_of(watched_.begin(), watched_.end(),
                     [](const auto& kv) { return kv.second.state.saturated; });
}

const ArmMovementMix& StageController::arm_movement() const {
  return arm_timeline_[static_cast<std::size_t>(constraints().arm_stage - 1)];
}

bool StageController::report(const std::string& learner, double measure, double time,
                             std::int64_t step) {
  const auto it = watched_.find(learner);
  ONTOGENY_CHECK(it != watched_.end(),
                 "StageController::report: unknown learner '{}' (watched: {})", learner,
                 join(learners()));
  ONTOGENY_CHECK(std::isfinite(measure),
                 "StageController::report('{}'): the measure must be finite, got {}", learner,
                 measure);
  Watched& w = it->second;
  LearnerState& s = w.state;
  const SaturationOptions& o = s.options;
  // Measures are compared as "lower is better" internally.
  const double value = o.higher_is_better ? -measure : measure;
  const double best = w.best_after.empty() ? value : std::min(value, w.best_after.back());
  w.best_after.push_back(best);
  ++s.reports;
  s.last = measure;
  s.best = o.higher_is_better ? -best : best;
  // Progress over the last `window` reports: how much the best value improved since then.
  if (s.reports > o.window) {
    const double then = w.best_after[static_cast<std::size_t>(s.reports - 1 - o.window)];
    s.improvement = then - best;
    s.saturated = s.improvement <= o.threshold;
  } else {
    s.improvement = 0.0;
    s.saturated = false;
  }
  if (!s.saturated || !all_saturated() || stage_ == stage_count()) return false;

  // Everyone has saturated: lift the next constraint, and say why.
  StageTransition t;
  t.time = time;
  t.step = step;
  t.learner = learner;
  t.measure = measure;
  for (const auto& [name, other] : watched_) {
    const LearnerState& ls = other.state;
    if (!t.reason.empty()) t.reason += "; ";
    t.reason += fmt::format("{} saturated at {:.4g} (improved {:.4g} <= {:.4g} over {} reports)",
                            name, ls.last, ls.improvement, ls.options.threshold, ls.options.window);
  }
  advance(std::move(t));
  return true;
}

bool StageController::force_advance(const std::string& reason, double time, std::int64_t step) {
  if (stage_ == stage_count()) return false;
  StageTransition t;
  t.time = time;
  t.step = step;
  t.reason = "forced: " + reason;
  advance(std::move(t));
  return true;
}

std::string StageController::describe_lift(int from, int to) const {
  const Constraints& a = stages_[static_cast<std::size_t>(from - 1)];
  const Constraints& b = stages_[static_cast<std::size_t>(to - 1)];
  std::vector<std::string> parts;
  if (b.vision_stage != a.vision_stage) {
    parts.push_back(fmt::format("vision stage {} -> {}", a.vision_stage, b.vision_stage));
  }
  for (const std::string& j : a.locked_joints) {
    if (!b.locked(j)) parts.push_back("unlocked " + j);
  }
  if (b.arm_stage != a.arm_stage) {
    parts.push_back(fmt::format("arm row {} -> {}", a.arm_stage, b.arm_stage));
  }
  if (parts.empty()) return "nothing (same constraints)";
  std::string out;
  for (const std::string& p : parts) {
    if (!out.empty()) out += "; ";
    out += p;
  }
  return out;
}

void StageController::advance(StageTransition transition) {
  transition.from = stage_;
  transition.to = stage_ + 1;
  transition.lifted = describe_lift(transition.from, transition.to);
  ++stage_;
  // A new stage: every learner starts a new baseline.
  for (auto& [name, w] : watched_) {
    w.best_after.clear();
    w.state.reports = 0;
    w.state.improvement = 0.0;
    w.state.saturated = false;
  }
  transitions_.push_back(transition);
  if (callback_) callback_(transitions_.back(), constraints());
}

}  // namespace ontogeny::core
