#include "core/profile.h"

#include <chrono>

namespace ontogeny::core {

namespace {

using Clock = std::chrono::steady_clock;

struct ThreadProfile {
  bool enabled = false;
  int current = -1;  // the section being charged, -1 for none (bookkeeping)
  Clock::time_point since;
  ProfileTotals totals;

  // Charges the time since the last switch to the current section, and restarts the clock.
  void charge(Clock::time_point now) {
    if (current >= 0) totals.seconds[current] += std::chrono::duration<double>(now - since).count();
    since = now;
  }
};

thread_local ThreadProfile t_profile;

}  // namespace

const char* profile_section_name(ProfileSection section) {
  switch (section) {
    case ProfileSection::kSceneUpdate: return "scene update";
    case ProfileSection::kRasterise: return "rasterise";
    case ProfileSection::kReadback: return "readback";
    case ProfileSection::kImageConversion: return "image conversion";
    case ProfileSection::kDetectors: return "detectors";
    case ProfileSection::kLearner: return "learner";
    case ProfileSection::kPhysics: return "physics";
    case ProfileSection::kCount: break;
  }
  return "?";
}

void enable_profiling(bool on) {
  t_profile = ThreadProfile{};
  t_profile.enabled = on;
}

bool profiling_enabled() { return t_profile.enabled; }

ProfileTotals profile_totals() {
  ThreadProfile& p = t_profile;
  if (p.enabled) p.charge(Clock::now());  // include the section running now
  return p.totals;
}

ProfileScope::ProfileScope(ProfileSection section) {
  ThreadProfile& p = t_profile;
  if (!p.enabled) return;
  active_ = true;
  p.charge(Clock::now());
  parent_ = p.current;
  p.current = static_cast<int>(section);
  ++p.totals.calls[p.current];
}

ProfileScope::~ProfileScope() {
  ThreadProfile& p = t_profile;
  // Profiling turned off (or restarted) inside the scope: its totals are gone, charge nothing.
  if (!active_ || !p.enabled) return;
  p.charge(Clock::now());
  p.current = parent_;
}

}  // namespace ontogeny::core
