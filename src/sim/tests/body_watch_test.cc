// The hook that video and viewer share: observers after each control period of advance(), and
// the watch that gives them to every body made while it lives. A scene view of a watched body
// leaves the robot's own images and the physics as they were.

#include "sim/body_watch.h"

#include <gtest/gtest.h>

#include <vector>

#include "sim/scene_view.h"

namespace ontogeny::sim {
namespace {

// A hinge with a servo and a camera above a floor; 2 ms steps, 10 ms control periods.
const char* kModel = R"(
<mujoco>
  <option timestep="0.002"/>
  <worldbody>
    <light pos="0 0 2"/>
    <geom type="plane" size="1 1 0.1" rgba="0.8 0.8 0.8 1"/>
    <camera name="top" pos="0 0 1"/>
    <body pos="0 0 0.2">
      <joint name="hinge" type="hinge" axis="0 0 1" range="-1 1" limited="true" damping="1"/>
      <geom type="capsule" fromto="0 0 0 0.2 0 0" size="0.02" rgba="1 0 0 1"/>
    </body>
  </worldbody>
  <actuator><position joint="hinge" kp="4"/></actuator>
</mujoco>)";

std::unique_ptr<MujocoBody> make_body() {
  BodySpec spec;
  spec.groups = {{"arm", {"hinge"}}};
  spec.cameras = {{"top", 64, 48}};
  spec.control_period = 0.01;
  return MujocoBody::from_xml(kModel, spec);
}

// Records the body time at each call.
struct Recorder final : ControlObserver {
  explicit Recorder(std::vector<double>* times) : times_(times) {}
  void after_control_period(MujocoBody& body) override { times_->push_back(body.time()); }
  std::vector<double>* times_;
};

ObserverFactory recording(std::vector<double>* times) {
  return [times](MujocoBody&) { return std::make_unique<Recorder>(times); };
}

TEST(BodyWatch, ObserversRunAfterEachWholeControlPeriod) {
  std::vector<double> times;
  const ScopedBodyWatch watch(recording(&times));
  auto body = make_body();
  body->advance(0.035);  // 3 whole periods and a half
  body->advance(0.005);  // completes the fourth
  ASSERT_EQ(times.size(), 4u);
  for (std::size_t i = 0; i < times.size(); ++i) EXPECT_NEAR(times[i], 0.01 * (i + 1), 1e-12);
}

TEST(BodyWatch, OnlyBodiesMadeWhileTheWatchLivesAreWatched) {
  std::vector<double> outer, inner;
  auto before = make_body();
  {
    const ScopedBodyWatch a(recording(&outer));
    {
      const ScopedBodyWatch b(recording(&inner));
      make_body()->advance(0.01);
    }
    make_body()->advance(0.02);  // the outer watch is back
  }
  make_body()->advance(0.01);
  before->advance(0.01);
  EXPECT_EQ(inner.size(), 1u);
  EXPECT_EQ(outer.size(), 2u);
}

// A body drawn after every period moves and sees exactly as one that is not.
TEST(BodyWatch, DrawingTheSceneChangesNothing) {
  auto run = [](bool drawn) {
    std::unique_ptr<SceneView> view;
    struct Draw final : ControlObserver {
      std::unique_ptr<SceneView>* view;
      void after_control_period(MujocoBody& body) override {
        if (!*view) *view = std::make_unique<SceneView>(body, 160, 120);
        (*view)->begin_frame();
        (*view)->draw_scene({0, 0, 120, 120});
        (*view)->draw_camera("top", {120, 0, 40, 30});
        (*view)->draw_text({0, 0, 160, 120}, "caption");
        std::vector<std::uint8_t> rgb(160 * 120 * 3);
        (*view)->read_rgb({0, 0, 160, 120}, rgb.data());
      }
    };
    auto body = make_body();
    if (drawn) {
      auto d = std::make_unique<Draw>();
      d->view = &view;
      body->add_observer(std::move(d));
    }
    body->command_positions("arm", Eigen::VectorXd::Constant(1, 0.8));
    std::vector<std::uint8_t> seen;
    for (int i = 0; i < 5; ++i) {
      body->advance(0.02);
      const body::ImageRGB image = body->capture_rgb("top");
      seen.insert(seen.end(), image.pixels.begin(), image.pixels.end());
    }
    const Eigen::VectorXd q = body->joint_positions("arm");
    body.reset();  // the body (and its observer) before the view it draws with
    return std::make_pair(seen, q[0]);
  };
  const auto plain = run(false), drawn = run(true);
  EXPECT_EQ(plain.first, drawn.first);
  EXPECT_EQ(plain.second, drawn.second);
}

TEST(SceneView, DrawsTheSceneAndTheRobotCamera) {
  auto body = make_body();
  SceneView view(*body, 160, 120);
  view.begin_frame();
  view.draw_scene({0, 0, 160, 120});
  std::vector<std::uint8_t> rgb(160 * 120 * 3);
  view.read_rgb({0, 0, 160, 120}, rgb.data());
  int lit = 0;
  for (std::size_t i = 0; i < rgb.size(); i += 3) lit += rgb[i] + rgb[i + 1] + rgb[i + 2] > 60;
  EXPECT_GT(lit, 160 * 120 / 4);  // the floor fills much of the view
  EXPECT_THROW(view.draw_camera("nosuch", {0, 0, 10, 10}), body::UnknownNameError);
  EXPECT_DOUBLE_EQ(view.camera_aspect("top"), 64.0 / 48.0);
}

// Magenta pixels (no model here has that colour): where a marker is drawn.
int magenta(const std::vector<std::uint8_t>& rgb) {
  int n = 0;
  for (std::size_t i = 0; i < rgb.size(); i += 3) {
    n += rgb[i] > 150 && rgb[i + 1] < 90 && rgb[i + 2] > 150 ? 1 : 0;
  }
  return n;
}

TEST(SceneView, AMarkerIsDrawnWhereItIsAndOnlyThen) {
  auto body = make_body();
  SceneView view(*body, 160, 120);
  std::vector<std::uint8_t> rgb(160 * 120 * 3);
  auto frame = [&](const std::vector<SceneMarker>& markers) {
    view.begin_frame();
    view.draw_scene({0, 0, 160, 120}, markers);
    view.read_rgb({0, 0, 160, 120}, rgb.data());
    return magenta(rgb);
  };
  EXPECT_EQ(frame({}), 0);
  const int near = frame({{.position = Eigen::Vector3d(0.0, 0.0, 0.1), .radius = 0.1}});
  EXPECT_GT(near, 20) << "the free camera looks at the model's centre";
  // Far behind the camera: nothing of it shows.
  EXPECT_EQ(frame({{.position = Eigen::Vector3d(0.0, 0.0, 1e4), .radius = 0.1}}), 0);
}

// An image drawn into a rect fills it, scaled, the right way up: a 4 x 2 image, red on top and
// blue below with a green top-left pixel, into a 40 x 40 rect at (100, 60) of the frame.
TEST(SceneView, AnImageFillsItsRectTheRightWayUp) {
  auto body = make_body();
  SceneView view(*body, 160, 120);
  body::ImageRGB image(4, 2);
  for (int x = 0; x < 4; ++x) {
    image.at(x, 0)[0] = 255;  // red
    image.at(x, 1)[2] = 255;  // blue
  }
  image.at(0, 0)[0] = 0, image.at(0, 0)[1] = 255;  // green
  view.begin_frame();
  view.draw_image(image, {100, 60, 40, 40});
  std::vector<std::uint8_t> rgb(160 * 120 * 3);
  view.read_rgb({0, 0, 160, 120}, rgb.data());
  // read_rgb's rows come top first; the rect's origin is its bottom-left (GL's).
  auto pixel = [&](int x, int y_from_top) { return &rgb[3 * (y_from_top * 160 + x)]; };
  const auto is = [](const std::uint8_t* p, int r, int g, int b) {
    return p[0] == r && p[1] == g && p[2] == b;
  };
  EXPECT_TRUE(is(pixel(102, 22), 0, 255, 0)) << "the image's top-left pixel at the rect's";
  EXPECT_TRUE(is(pixel(135, 25), 255, 0, 0)) << "its top row in the rect's top half";
  EXPECT_TRUE(is(pixel(135, 55), 0, 0, 255)) << "its bottom row in the rect's bottom half";
  EXPECT_TRUE(is(pixel(95, 40), 0, 0, 0)) << "nothing outside the rect";
  EXPECT_TRUE(is(pixel(120, 62), 0, 0, 0)) << "nothing below it";
}

}  // namespace
}  // namespace ontogeny::sim
