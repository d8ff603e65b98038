#pragma once
// A run's video: the scene from a free camera beside what the robot's cameras see, with the
// run's caption (its phase and key numbers) on top, one MP4 for every body the run makes.
//
// Bounded, whatever the run's length: frames come `period_s` of body time apart for the first
// tenth of `max_frames`, then twice as far apart for the next tenth, and so on: the budget covers
// 1023 times the first tenth's body time (3.4 hours at the defaults), the start plays at
// `fps * period_s` times real time and later parts faster (the caption says how much); a longer
// run's video ends with the budget. Rendered with its own
// offscreen GL context per body (sim/scene_view.h): the robot's images, its renderer and the
// physics are untouched, so a run with video measures what a run without does.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/video_encoder.h"
#include "sim/body_watch.h"
#include "sim/scene_view.h"

namespace ontogeny::sim {

struct VideoOptions {
  double period_s = 0.1;  // body seconds between frames at the start
  int max_frames = 1200;  // the budget: 2 minutes at 10 fps
  double fps = 10.0;      // playback; 1 / period_s plays the start in real time
  SceneCameraPose pose;
  // "" when usable, else one sentence naming the field.
  std::string validate() const;
};

class VideoRecorder {
 public:
  // The run's caption at the moment of a frame: lines separated by '\n'.
  using Caption = std::function<std::string()>;
  // Starts the encoder on `file` (core::VideoEncoder; throws std::runtime_error if ffmpeg cannot
  // be started).
  VideoRecorder(const std::filesystem::path& file, const VideoOptions& options, Caption caption);
  ~VideoRecorder();
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  // Observers for a ScopedBodyWatch: each body made while it lives is recorded. The recorder
  // must outlive the bodies.
  ObserverFactory observer_factory();
  // Ends the file. "" when it was written, else why not (the run's results stand either way).
  std::string finish();
  int frames() const { return encoder_.frames(); }
  // Body seconds the video covers (summed over bodies), and the spacing reached, in period_s.
  double covered_seconds() const { return covered_s_; }
  int time_lapse() const { return 1 << level_; }

  // The frame's size: the scene, and a column for the robot's cameras.
  static constexpr int kSceneWidth = 640;
  static constexpr int kHeight = 480;
  static constexpr int kColumnWidth = 320;
  static constexpr int kWidth = kSceneWidth + kColumnWidth;
  // The budget is spent in this many parts, each at twice the previous part's frame spacing.
  static constexpr int kLevels = 10;

 private:
  class BodyRecorder;
  // Called by each body's observer after a control period: whether to draw a frame now.
  bool frame_due(double control_period);
  void add_frame(const std::uint8_t* rgb);
  void fail(const std::string& why);

  VideoOptions options_;
  Caption caption_;
  core::VideoEncoder encoder_;
  double since_frame_s_ = 0.0;
  double covered_s_ = 0.0;
  int level_ = 0;
  bool failed_ = false;
  std::string error_;
};

}  // namespace ontogeny::sim
