// `ontogeny view` under a headless X server: a model file and a live handeye run each take a
// screenshot of the window after a few frames; the scene must be drawn (not one flat colour),
// the robot's camera in its corner too. Bad input is refused with exit code 2, a missing display
// with exit code 1, before any window.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/testing/run_program.h"
#include "perception/image_io.h"

extern char** environ;

namespace ontogeny::viewer {
namespace {

namespace fs = std::filesystem;

// A scene is drawn when the grey levels of the window's middle (clear of the text in the
// corners) spread this much (a blank frame has 0) and this share of its pixels differ from the
// background (the window's top-left pixel): a lone mug fills about a fifth of it.
constexpr double kMinGreyStddev = 8.0;
constexpr double kMinShareUnlikeBackground = 0.1;

using Result = core::testing::ProgramResult;

// `command` in a shell, its stdout and stderr together.
Result run(const std::string& command) { return core::testing::run_shell(command + " 2>&1"); }

bool on_path(const std::string& program) {
  return run("command -v " + program + " >/dev/null").exit_code == 0;
}

// Xvfb on a display it picks itself (-displayfd), 24-bit true colour, stopped by its pid.
class HeadlessDisplay {
 public:
  HeadlessDisplay() {
    int fds[2];
    if (pipe(fds) != 0) return;
    const std::string fd = std::to_string(fds[1]);
    std::vector<std::string> argv = {"Xvfb", "-displayfd",  fd,          "-screen",
                                     "0",    "1600x900x24", "-nolisten", "tcp"};
    std::vector<char*> args;
    for (auto& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    if (posix_spawnp(&pid_, "Xvfb", nullptr, nullptr, args.data(), environ) != 0) pid_ = -1;
    close(fds[1]);
    // It writes the display number once it accepts clients.
    pollfd p{fds[0], POLLIN, 0};
    std::string number;
    char c;
    while (pid_ > 0 && poll(&p, 1, 20000) > 0 && read(fds[0], &c, 1) == 1 && c != '\n') {
      number += c;
    }
    close(fds[0]);
    if (!number.empty()) display_ = ":" + number;
  }
  ~HeadlessDisplay() {
    if (pid_ <= 0) return;
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
  }
  const std::string& display() const { return display_; }

 private:
  pid_t pid_ = -1;
  std::string display_;
};

class ViewerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!ONTOGENY_HAVE_VIEWER) GTEST_SKIP() << "built without GLFW/X11: no viewer to test";
    if (!on_path("Xvfb")) GTEST_SKIP() << "Xvfb is not installed (Debian package xvfb)";
    xvfb_ = std::make_unique<HeadlessDisplay>();
    ASSERT_FALSE(xvfb_->display().empty()) << "Xvfb did not start";
    dir_ = fs::temp_directory_path() / ("ontogeny-viewer-" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
  }

  // Runs `ontogeny view ARGS` on the headless display, taking a screenshot at `frames`.
  Result view(const std::string& args, const fs::path& shot, int frames) {
    return run("cd " ONTOGENY_SOURCE_DIR " && DISPLAY=" + xvfb_->display() +
               " " ONTOGENY_BINARY " view " + args + " --frames " + std::to_string(frames) +
               " --screenshot " + shot.string());
  }

  static body::ImageRGB load(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                          std::istreambuf_iterator<char>());
    return perception::decode_png(bytes);
  }

  std::unique_ptr<HeadlessDisplay> xvfb_;
  fs::path dir_;
};

double grey(const std::uint8_t* p) { return (p[0] + p[1] + p[2]) / 3.0; }

// Grey-level standard deviation and the share of pixels unlike the image's top-left one, over
// the rectangle [x0, x1) x [y0, y1).
struct Spread {
  double stddev = 0.0, unlike_background = 0.0;
};
Spread spread(const body::ImageRGB& image, int x0, int y0, int x1, int y1) {
  double sum = 0, sum2 = 0;
  int unlike = 0;
  const std::uint8_t* corner = image.at(0, 0);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const std::uint8_t* p = image.at(x, y);
      const double g = grey(p);
      sum += g;
      sum2 += g * g;
      unlike += std::abs(g - grey(corner)) > 10.0;
    }
  }
  const double n = static_cast<double>(x1 - x0) * (y1 - y0);
  return {std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n))), unlike / n};
}

void expect_scene_drawn(const body::ImageRGB& image) {
  ASSERT_EQ(image.width, 1280);
  ASSERT_EQ(image.height, 720);
  const int w = image.width, h = image.height;
  const Spread s = spread(image, w / 4, h / 4, 3 * w / 4, 3 * h / 4);
  EXPECT_GT(s.stddev, kMinGreyStddev);
  EXPECT_GT(s.unlike_background, kMinShareUnlikeBackground);
}

TEST_F(ViewerTest, PlatformTemplateIsDrawn) {
  const fs::path shot = dir_ / "handeye_platform.png";
  const Result r = view("--model models/handeye/platform.xml", shot, 3);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_scene_drawn(load(shot));
}

TEST_F(ViewerTest, ObjectFileIsDrawn) {
  const fs::path shot = dir_ / "mug.png";
  const Result r = view("--model models/objects/mug_small.xml", shot, 3);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_scene_drawn(load(shot));
}

// A short handeye run, live: the screenshot comes mid-run, with the eye's view in the corner.
TEST_F(ViewerTest, HandeyeRunsLive) {
  const fs::path shot = dir_ / "handeye.png";
  const Result r = view(
      "handeye --set handeye.arms=left --set handeye.movements=2 --set handeye.test_every=2 "
      "--set handeye.test_positions=1 --set vm.babble_movements=5 --set vm.refinements=1",
      shot, 40);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const body::ImageRGB image = load(shot);
  expect_scene_drawn(image);
  // The eye camera's pane: the top-right 320x240.
  const Spread eye = spread(image, image.width - 320, 0, image.width, 240);
  EXPECT_GT(eye.stddev, kMinGreyStddev);
}

TEST_F(ViewerTest, BadInputIsRefused) {
  Result r = run(ONTOGENY_BINARY " view nosuch 2>&1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown experiment 'nosuch'"), std::string::npos) << r.output;
  r = run(ONTOGENY_BINARY " view --model /nonexistent/model.xml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/model.xml"), std::string::npos) << r.output;
  r = run(ONTOGENY_BINARY " view handeye --set handeye.movements=-1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("handeye.movements"), std::string::npos) << r.output;
}

TEST_F(ViewerTest, NoDisplayIsAClearError) {
  const Result r = run("env -u DISPLAY " ONTOGENY_BINARY " view --model " ONTOGENY_SOURCE_DIR
                       "/models/objects/mug_small.xml --frames 1");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("cannot open a window"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace ontogeny::viewer
