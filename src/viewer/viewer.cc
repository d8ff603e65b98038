#include "viewer/viewer.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <thread>
#include <utility>

#include "body/body.h"
#include "core/config.h"
#include "experiments/experiment.h"
#include "experiments/registry.h"
#include "perception/image_io.h"
#include "sim/body_watch.h"
#include "sim/handeye_platform.h"
#include "sim/icub_platform.h"
#include "sim/model_template.h"
#include "sim/nao_platform.h"
#include "sim/scaffolding_platform.h"
#include "sim/scene_view.h"
#include "viewer/window.h"

namespace ontogeny::viewer {
namespace {

using Clock = std::chrono::steady_clock;

// Thrown from inside a body's advance() to end the view at once (Esc, the close button, the
// screenshot taken); not a std::exception, so that nothing on the way mistakes it for an error.
struct Quit {};

// The robot's cameras in the top-right corner, this size at most.
constexpr int kCameraWidth = 320;
constexpr int kCameraHeight = 240;
constexpr double kFrameInterval = 1.0 / 30.0;  // s of wall time between frames, when paced

// The user's controls and the pace: one per view, shared by the bodies it watches.
class Controls {
 public:
  explicit Controls(const ViewRequest& r, const std::atomic<bool>& stop)
      : paused_(r.paused && r.frames == 0), unpaced_(r.frames > 0), stop_(stop) {}

  WindowEvents events() {
    WindowEvents e;
    e.on_char = [this](char c) {
      if (c == ' ') toggle_pause();
      if (c == '.') step_ = true;
      if (c == '+' || c == '=') set_speed(speed_ * 2.0);
      if (c == '-') set_speed(speed_ / 2.0);
    };
    e.on_escape = [this] { quit_ = true; };
    e.on_right_arrow = [this] { step_ = true; };
    e.on_drag = [this](bool left, double dx, double dy) {
      drag_.push_back(
          {left ? sim::SceneView::Motion::kRotate : sim::SceneView::Motion::kPan, dx, dy});
    };
    e.on_scroll = [this](double dy) {
      drag_.push_back({sim::SceneView::Motion::kZoom, 0, -dy * 20});
    };
    return e;
  }

  bool quit() const { return quit_ || stop_.load(); }
  bool paused() const { return paused_; }
  bool unpaced() const { return unpaced_; }
  // A step was asked for while paused; it is used up by asking.
  bool take_step() { return std::exchange(step_, false); }

  // Camera moves since the last call, in pixels (the view turns them into fractions).
  struct Drag {
    sim::SceneView::Motion motion;
    double dx, dy;
  };
  std::vector<Drag> take_drags() { return std::exchange(drag_, {}); }

  // Sleeps so that body time runs at `speed` times wall time, given `period` more body time.
  void keep_pace(double period) {
    if (unpaced_) return;
    body_time_ += period;
    const double ahead = body_time_ / speed_ - seconds_since(start_);
    if (ahead > 0) std::this_thread::sleep_for(std::chrono::duration<double>(ahead));
    if (ahead < -0.25) restart_pace();  // slower than asked: never rush to catch up
  }
  // Whether a frame is due: every period when unpaced, else at most 30 a second of wall time.
  bool frame_due() {
    if (!unpaced_ && seconds_since(last_frame_) < kFrameInterval) return false;
    last_frame_ = Clock::now();
    return true;
  }

  std::string status() const {
    return fmt::format("{}   speed {}x", paused_ ? "paused" : "running", speed_);
  }

 private:
  static double seconds_since(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  }
  void restart_pace() {
    start_ = Clock::now();
    body_time_ = 0.0;
  }
  void toggle_pause() {
    paused_ = !paused_;
    restart_pace();
  }
  void set_speed(double s) {
    speed_ = std::clamp(s, 1.0 / 64, 1024.0);
    restart_pace();
  }

  bool paused_, unpaced_, step_ = false, quit_ = false;
  const std::atomic<bool>& stop_;
  double speed_ = 1.0;
  double body_time_ = 0.0;
  Clock::time_point start_ = Clock::now(), last_frame_{};
  std::vector<Drag> drag_;
};

// The view: the window, the controls, the caption, the frame count and the screenshot.
class Session {
 public:
  using Caption = std::function<std::string()>;
  using Targets = std::function<std::vector<Eigen::Vector3d>()>;
  using Views = const std::map<std::string, body::ImageRGB>*;  // what the learner saw, by camera
  Session(const ViewRequest& r, const std::atomic<bool>& stop, std::string title, Caption caption,
          Targets targets = nullptr, Views views = nullptr)
      : request_(r),
        controls_(r, stop),
        window_(r.width, r.height, "ontogeny view: " + title, controls_.events()),
        title_(std::move(title)),
        caption_(std::move(caption)),
        targets_(std::move(targets)),
        views_(views),
        rgb_(static_cast<std::size_t>(r.width) * r.height * 3) {}

  sim::ObserverFactory observer_factory();

  // After each control period of a watched body: draw, handle events, keep pace, wait while
  // paused. Throws Quit when the view ends.
  void after_control_period(sim::SceneView& view, sim::MujocoBody& body) {
    window_.poll();
    check_quit();
    controls_.keep_pace(body.control_period());
    if (controls_.frame_due()) draw(view, body);
    while (controls_.paused() && !controls_.take_step()) {
      draw(view, body);
      window_.wait(0.05);
      check_quit();
    }
  }

  // The last frame on screen when the run ends by itself: the screenshot, if one was asked for.
  void finish() {
    if (!request_.screenshot.empty() && !screenshot_taken_) save_screenshot();
  }
  const std::string& screenshot_error() const { return screenshot_error_; }

 private:
  void check_quit() {
    if (controls_.quit() || window_.close_requested()) throw Quit{};
  }

  void draw(sim::SceneView& view, sim::MujocoBody& body) {
    for (const auto& d : controls_.take_drags()) {
      view.move_camera(d.motion, d.dx / request_.height, d.dy / request_.height);
    }
    const int w = request_.width, h = request_.height;
    view.begin_frame();
    std::vector<sim::SceneMarker> markers;
    if (targets_) {
      for (const Eigen::Vector3d& p : targets_()) markers.push_back({.position = p});
    }
    view.draw_scene({0, 0, w, h}, markers);
    draw_cameras(view, w, h);
    const std::string caption = caption_ ? caption_() : "";
    view.draw_text({0, 0, w, h}, fmt::format("{}{}{}\nt = {:.2f} s", title_,
                                             caption.empty() ? "" : "\n", caption, body.time()));
    view.draw_text({0, 0, w, h},
                   controls_.status() +
                       "\nspace pause, right arrow or . step, + - speed, Esc quit\nleft drag "
                       "rotate, right drag pan, wheel zoom",
                   "", sim::SceneView::Corner::kBottomLeft);
    view.read_rgb({0, 0, w, h}, rgb_.data());
    window_.show(rgb_.data());
    ++frames_;
    if (request_.frames > 0 && frames_ >= request_.frames) {
      if (!request_.screenshot.empty()) save_screenshot();
      throw Quit{};
    }
  }

  // The robot's cameras stacked down the top-right corner: what the learner last saw through
  // each, developed as it sees at its stage, where the experiment keeps it; else the render.
  void draw_cameras(sim::SceneView& view, int w, int h) const {
    int top = h;
    for (const std::string& c : view.camera_names()) {
      const double aspect = view.camera_aspect(c);
      const int cw = std::min(kCameraWidth, static_cast<int>(kCameraHeight * aspect));
      const int ch = static_cast<int>(cw / aspect);
      if (top - ch < 0) break;
      const sim::ViewRect rect{w - cw, top - ch, cw, ch};
      if (const body::ImageRGB* seen = learner_view(c)) {
        view.draw_image(*seen, rect);
        view.draw_text(rect, c + " (developed)");
      } else {
        view.draw_camera(c, rect);
        view.draw_text(rect, c);
      }
      top -= ch;
    }
  }

  const body::ImageRGB* learner_view(const std::string& camera) const {
    if (!views_) return nullptr;
    const auto it = views_->find(camera);
    return it == views_->end() || it->second.empty() ? nullptr : &it->second;
  }

  void save_screenshot() {
    screenshot_taken_ = true;
    const std::vector<std::uint8_t> png = perception::encode_png(window_.grab());
    std::ofstream out(request_.screenshot, std::ios::binary);
    out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
    if (!out) screenshot_error_ = fmt::format("cannot write '{}'", request_.screenshot.string());
  }

  const ViewRequest& request_;
  Controls controls_;
  Window window_;
  std::string title_;
  Caption caption_;
  Targets targets_;  // the learner's current targets, marked in the scene
  Views views_;
  std::vector<std::uint8_t> rgb_;
  int frames_ = 0;
  bool screenshot_taken_ = false;
  std::string screenshot_error_;
};

// One watched body: its scene view, made at its first control period.
class BodyView final : public sim::ControlObserver {
 public:
  explicit BodyView(Session& session) : session_(session) {}
  void after_control_period(sim::MujocoBody& body) override {
    if (!view_) {
      view_ = std::make_unique<sim::SceneView>(body, width_, height_);
    }
    session_.after_control_period(*view_, body);
  }
  void set_size(int w, int h) {
    width_ = w;
    height_ = h;
  }

 private:
  Session& session_;
  std::unique_ptr<sim::SceneView> view_;
  int width_ = 0, height_ = 0;
};

sim::ObserverFactory Session::observer_factory() {
  return [this](sim::MujocoBody&) {
    auto v = std::make_unique<BodyView>(*this);
    v->set_size(request_.width, request_.height);
    return v;
  };
}

// A platform template of this repository, built with its defaults; nullptr for another file.
std::unique_ptr<sim::MujocoBody> make_known_platform(const std::filesystem::path& file) {
  std::error_code ec;
  auto same = [&](const char* rel) {
    return std::filesystem::equivalent(file, sim::models_dir() / rel, ec);
  };
  if (same("handeye/platform.xml")) return sim::make_handeye_platform();
  if (same("icub/icub_platform.xml")) return sim::make_icub_platform();
  if (same("nao/nao_platform.xml")) return sim::make_nao_platform();
  if (same("scaffolding/scaffolding_platform.xml")) return sim::make_scaffolding_platform();
  return nullptr;
}

// The control period for a model file: its timestep (MuJoCo's default 2 ms when it names none)
// times the whole number of steps nearest 10 ms.
double model_period(const std::string& text) {
  static const std::regex kTimestep(R"re(<option[^>]*\btimestep\s*=\s*"([^"]+)")re");
  double timestep = 0.002;
  std::smatch m;
  if (std::regex_search(text, m, kTimestep)) {
    try {
      timestep = std::stod(m[1].str());
    } catch (const std::exception&) {
      // MuJoCo's own message about the attribute is clearer: let it refuse the file.
    }
  }
  return timestep > 0 ? timestep * std::max(1.0, std::round(0.01 / timestep)) : 0.01;
}

// An MJCF file as a body: a platform template with its defaults, or any file MuJoCo loads
// alone (an object file, a model of one's own). Throws sim::ModelError naming the file.
std::unique_ptr<sim::MujocoBody> load_model(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) {
    throw sim::ModelError(fmt::format("--model '{}': no such file", file.string()));
  }
  if (auto platform = make_known_platform(file)) return platform;
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.find("${") != std::string::npos) {
    throw sim::ModelError(fmt::format(
        "--model '{}': a template with ${{placeholders}}; only the repository's platform templates "
        "(models/*/) can be shown with their defaults",
        file.string()));
  }
  try {
    // The model's own timestep as the control period: any file's timestep divides it.
    sim::BodySpec spec;
    spec.control_period = model_period(text);
    return sim::MujocoBody::from_xml(text, spec);
  } catch (const sim::ModelError& e) {
    throw sim::ModelError(fmt::format("--model '{}': {}", file.string(), e.what()));
  }
}

ViewOutcome refused(std::string message) { return {2, std::move(message)}; }

// Shows a model file until the user quits: physics runs unless paused (it starts paused).
ViewOutcome view_model(const ViewRequest& request, const std::atomic<bool>& stop) {
  ViewRequest r = request;
  if (r.frames == 0) r.paused = true;
  std::unique_ptr<sim::MujocoBody> body;
  try {
    body = load_model(r.model);
  } catch (const sim::ModelError& e) {
    return refused(e.what());
  }
  Session session(r, stop, r.model.filename().string(), nullptr);
  body->add_observer(session.observer_factory()(*body));
  try {
    for (;;) body->advance(body->control_period());
  } catch (const Quit&) {
  } catch (const body::PhysicsError& e) {
    return {0, fmt::format("the simulation failed: {}", e.what())};
  }
  return {session.screenshot_error().empty() ? 0 : 1, session.screenshot_error()};
}

// Runs an experiment live until it ends or the user quits; nothing is written.
ViewOutcome view_experiment(const ViewRequest& r, const std::atomic<bool>& stop) {
  const std::unique_ptr<experiments::Experiment> experiment =
      experiments::find_experiment(r.experiment);
  if (!experiment) {
    return refused(fmt::format("unknown experiment '{}'; experiments: {}", r.experiment,
                               experiments::experiment_names()));
  }
  std::optional<core::Config> config;
  try {
    config = core::Config::resolve(experiment->schema(), std::nullopt, r.sets);
    experiment->validate(*config);
  } catch (const core::ConfigError& e) {
    return refused(e.what());
  }
  const std::unique_ptr<experiments::Results> results = experiment->make_results(*config);
  results->keep_views = true;
  const std::string title = fmt::format("{}, seed {}", experiment->name(), config->get_int("seed"));
  Session session(
      r, stop, title, [&results] { return results->caption(); },
      [&results] { return results->targets(); }, &results->views);
  const experiments::StopRequest stop_request(stop);
  std::string message = "the experiment ran to its end";
  try {
    const sim::ScopedBodyWatch watch(session.observer_factory());
    experiment->run(experiments::RunContext{*config, stop_request, false}, *results);
    session.finish();
  } catch (const Quit&) {
    message = "";
  } catch (const body::PhysicsError& e) {
    message = fmt::format("the simulation failed: {}", e.what());
  }
  if (!session.screenshot_error().empty()) return {1, session.screenshot_error()};
  return {0, message};
}

}  // namespace

bool window_available() { return true; }

ViewOutcome view(const ViewRequest& request, const std::atomic<bool>& stop) {
  if (request.experiment.empty() == request.model.empty()) {
    return refused("view: name an experiment or --model FILE (one of them)");
  }
  if (request.frames < 0) return refused("--frames must be at least 1");
  if (!request.screenshot.empty() && request.frames == 0) {
    return refused("--screenshot needs --frames N (the frame to take it at)");
  }
  try {
    return request.model.empty() ? view_experiment(request, stop) : view_model(request, stop);
  } catch (const std::runtime_error& e) {
    return {1, e.what()};
  }
}

}  // namespace ontogeny::viewer
