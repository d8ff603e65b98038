#pragma once
// Where a run's wall time goes: a per-thread section profiler for the profile benchmark
// (bench/bench_profile.cc, docs/performance.md). Off unless a thread turns it on, and then a
// scope costs two steady_clock reads; when off, one thread-local flag test.
//
// Sections are exclusive: a scope entered inside another pauses the outer one, so a learner that
// renders or steps the physics inside its own call is charged only for its own arithmetic, and
// the sections of a run add up to no more than its wall time (the rest is bookkeeping).
// Speed is measured, never asserted (docs/development.md): nothing reads this but benchmarks.

#include <array>
#include <cstdint>

namespace ontogeny::core {

enum class ProfileSection : int {
  kSceneUpdate = 0,   // mjv_updateScene: geoms and lights into the render scene
  kRasterise,         // mjr_render up to a finished frame (mjr_finish)
  kReadback,          // mjr_readPixels and turning the rows top first
  kImageConversion,   // colour spaces, infant vision's blur and contrast, depth to metres
  kDetectors,         // blobs, features, range-image segmentation
  kLearner,           // the papers' algorithms: maps, predictors, training, classifiers
  kPhysics,           // MuJoCo steps (mj_step2 + mj_step1) and their state checks
  kCount
};

// Name for tables: "scene update", "rasterise", ...
const char* profile_section_name(ProfileSection section);

struct ProfileTotals {
  std::array<double, static_cast<int>(ProfileSection::kCount)> seconds{};
  std::array<std::int64_t, static_cast<int>(ProfileSection::kCount)> calls{};
  double of(ProfileSection s) const { return seconds[static_cast<int>(s)]; }
  std::int64_t calls_of(ProfileSection s) const { return calls[static_cast<int>(s)]; }
};

// Turns this thread's profiling on (totals zeroed) or off.
void enable_profiling(bool on);
bool profiling_enabled();
// This thread's totals since profiling was last turned on.
ProfileTotals profile_totals();

// Charges the time until it is destroyed (less any nested scope's) to `section`.
class ProfileScope {
 public:
  explicit ProfileScope(ProfileSection section);
  ~ProfileScope();
  ProfileScope(const ProfileScope&) = delete;
  ProfileScope& operator=(const ProfileScope&) = delete;

 private:
  int parent_ = -1;  // the section paused by this one, -1 if none
  bool active_ = false;
};

}  // namespace ontogeny::core
