#include "sim/video_recorder.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/check.h"

namespace ontogeny::sim {

std::string VideoOptions::validate() const {
  if (!(period_s > 0) || !std::isfinite(period_s)) {
    return fmt::format("period_s must be positive, got {}", period_s);
  }
  if (max_frames < 1) return fmt::format("max_frames must be at least 1, got {}", max_frames);
  if (!(fps > 0) || !std::isfinite(fps)) return fmt::format("fps must be positive, got {}", fps);
  return "";
}

// One body's frames: its own scene view (and GL context), made at its first frame (a body that
// never reaches a frame costs nothing).
class VideoRecorder::BodyRecorder final : public ControlObserver {
 public:
  explicit BodyRecorder(VideoRecorder& video) : video_(video) {}
  void after_control_period(MujocoBody& body) override {
    if (!video_.frame_due(body.control_period())) return;
    try {
      draw(body);
    } catch (const std::runtime_error& e) {
      video_.fail(fmt::format("cannot render the video: {}", e.what()));
    }
  }

 private:
  void draw(MujocoBody& body) {
    if (!view_) view_ = std::make_unique<SceneView>(body, kWidth, kHeight, video_.options_.pose);
    view_->begin_frame();
    view_->draw_scene({0, 0, kSceneWidth, kHeight});
    draw_cameras();
    view_->draw_text({0, 0, kSceneWidth, kHeight}, caption(body));
    rgb_.resize(static_cast<std::size_t>(kWidth) * kHeight * 3);
    view_->read_rgb({0, 0, kWidth, kHeight}, rgb_.data());
    video_.add_frame(rgb_.data());
  }

  // The robot's cameras stacked in the right-hand column, top down, each at its own aspect.
  void draw_cameras() {
    const std::vector<std::string> cameras = view_->camera_names();
    if (cameras.empty()) return;
    const int slot = kHeight / static_cast<int>(cameras.size());
    int top = kHeight;
    for (const std::string& c : cameras) {
      const double aspect = view_->camera_aspect(c);
      const int w = std::min(kColumnWidth, static_cast<int>(slot * aspect));
      const int h = std::min(slot, static_cast<int>(w / aspect));
      const ViewRect rect{kSceneWidth + (kColumnWidth - w) / 2, top - h, w, h};
      view_->draw_camera(c, rect);
      view_->draw_text(rect, c);
      top -= slot;
    }
  }

  std::string caption(const MujocoBody& body) const {
    std::string text = video_.caption_ ? video_.caption_() : "";
    text += fmt::format("{}t = {:.1f} s", text.empty() ? "" : "\n", body.time());
    if (video_.time_lapse() > 1) text += fmt::format(", {}x faster", video_.time_lapse());
    return text;
  }

  VideoRecorder& video_;
  std::unique_ptr<SceneView> view_;
  std::vector<std::uint8_t> rgb_;
};

VideoRecorder::VideoRecorder(const std::filesystem::path& file, const VideoOptions& options,
                             Caption caption)
    : options_(options),
      caption_(std::move(caption)),
      encoder_(file, kWidth, kHeight, options.fps) {
  ONTOGENY_CHECK(options_.validate().empty(), "{}", options_.validate());
}

VideoRecorder::~VideoRecorder() = default;

ObserverFactory VideoRecorder::observer_factory() {
  return [this](MujocoBody&) { return std::make_unique<BodyRecorder>(*this); };
}

bool VideoRecorder::frame_due(double control_period) {
  if (failed_ || encoder_.frames() >= options_.max_frames) return false;
  covered_s_ += control_period;
  since_frame_s_ += control_period;
  const double spacing = options_.period_s * time_lapse();
  if (encoder_.frames() > 0 && since_frame_s_ < spacing - 1e-9) return false;
  since_frame_s_ = 0.0;
  // The spacing doubles after each tenth of the budget: the frames then reach 1023 times the
  // body time of the first tenth (at the defaults 120 frames, 12 s: 3.4 hours in all).
  const int per_level = std::max(1, options_.max_frames / kLevels);
  if ((encoder_.frames() + 1) % per_level == 0 && level_ < 30) ++level_;
  return true;
}

void VideoRecorder::add_frame(const std::uint8_t* rgb) {
  if (!encoder_.write_frame(rgb)) fail(encoder_.error());
}

void VideoRecorder::fail(const std::string& why) {
  if (failed_) return;
  failed_ = true;
  error_ = why;
}

std::string VideoRecorder::finish() {
  // ffmpeg's own account (its exit status and last words) says more than a broken pipe.
  const std::string encoder_error = encoder_.finish();
  if (!encoder_error.empty()) error_ = encoder_error;
  return error_;
}

}  // namespace ontogeny::sim
