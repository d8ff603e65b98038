#pragma once
// `ontogeny view`: an experiment run live in a window, with its scripted actors, or a model file
// on its own. The scene from a free camera the mouse turns (left drag rotates, right drag pans,
// the wheel zooms), the robot's cameras in the top-right corner as the robot sees them, and the
// learner's phase and numbers (the experiment's caption) at the top left.
// Keys: space pauses, the right arrow or '.' steps one control period while paused, '+' and '-'
// double and halve the speed, Esc quits.
//
// It watches bodies through the same hook as the video (sim/body_watch.h): after each control
// period it draws, handles the window's events, keeps the pace and blocks while paused. The run
// itself is the same run: nothing is written, and nothing it measures changes.

#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

namespace ontogeny::viewer {

struct ViewRequest {
  std::string experiment;            // an experiment to run live, or
  std::filesystem::path model;       // a platform template or MJCF file (an object file) to show
  std::vector<std::string> sets;     // "key=value" for the experiment's config
  std::filesystem::path screenshot;  // with frames > 0: a PNG of the window, then quit
  int frames = 0;       // > 0: draw every control period, unpaced, and quit after this many frames
  bool paused = false;  // start paused (a model file always starts paused unless frames > 0)
  int width = 1280, height = 720;
};

struct ViewOutcome {
  int exit_code = 0;  // 0 closed or done; 1 no window could be opened; 2 bad input
  std::string message;
};

// Whether this build has a window (GLFW was found at configure time).
bool window_available();

// Runs the request until the user quits, the experiment ends or `stop` is set.
ViewOutcome view(const ViewRequest& request, const std::atomic<bool>& stop);

}  // namespace ontogeny::viewer
