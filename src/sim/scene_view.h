#pragma once
// Drawing a MujocoBody's scene offscreen, for people rather than the robot: the video recorder and
// the viewer compose the same frame with it: the scene from a free camera, the robot's cameras as
// the robot sees them, and text. Owns its own GL context ($ONTOGENY_GL's backend, as the body's
// renderer), MuJoCo render context and scenes; it never touches the body's renderer, its cameras'
// state or the physics, so a body drawn is the same body as one not drawn.
//
// Rectangles are pixels of the frame, origin at the bottom left (OpenGL's). Draw a frame with
// begin_frame(), then draw_* calls, then read_rgb(). Not thread-safe.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "body/image.h"
#include "sim/mujoco_body.h"

namespace ontogeny::sim {

struct ViewRect {
  int left = 0, bottom = 0, width = 0, height = 0;
};

// Where the free scene camera looks from: MuJoCo's default free camera (at the model's centre,
// 1.5 extents away), turned to this azimuth and elevation, degrees. By default the azimuth is
// the robot's first camera's heading plus `azimuth`: a view over the robot's shoulder, the way
// it looks, whatever the platform (the azimuth alone for a model without cameras).
struct SceneCameraPose {
  double azimuth = 30.0;
  double elevation = -30.0;
  double distance_scale = 1.0;  // times MuJoCo's default distance
  bool from_robot_camera = true;
};

// A sphere drawn into the free camera's scene at a world point: the learner's current target.
struct SceneMarker {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double radius = 0.015;                                 // m
  std::array<float, 4> rgba = {1.0f, 0.0f, 1.0f, 0.9f};  // magenta: no model uses it
};

class SceneView {
 public:
  // A width x height frame of `body`'s model, which must outlive the view. Throws
  // std::runtime_error when no GL context or offscreen buffer can be made.
  SceneView(MujocoBody& body, int width, int height, const SceneCameraPose& pose = {});
  ~SceneView();
  SceneView(const SceneView&) = delete;
  SceneView& operator=(const SceneView&) = delete;

  // The body's cameras (its BodySpec's), and the width / height of each's image.
  std::vector<std::string> camera_names() const;
  double camera_aspect(std::string_view camera) const;

  // Moves the free camera as MuJoCo's viewer does for a mouse drag of (dx, dy), fractions of the
  // view's height: rotate, pan, or zoom (dy only).
  enum class Motion { kRotate, kPan, kZoom };
  void move_camera(Motion motion, double dx, double dy);

  // Makes the view's GL context current and clears the frame to black.
  void begin_frame();
  // The scene from the free camera, with shadows (as MuJoCo's viewer shows it).
  void draw_scene(const ViewRect& rect);
  // The same with `markers` added to the scene (as many as it has room for).
  void draw_scene(const ViewRect& rect, const std::vector<SceneMarker>& markers);
  // What body camera `camera` sees, rendered as the body renders it for the robot (no shadows,
  // reflections, skybox, fog or haze). Throws body::UnknownNameError for another camera.
  void draw_camera(std::string_view camera, const ViewRect& rect);
  // An RGB image (top row first) scaled to fill the rect, nearest pixel: what the learner saw.
  void draw_image(const body::ImageRGB& image, const ViewRect& rect);
  // Text in a corner of the rect (and a second column beside it) on a shaded box; lines split
  // at '\n'.
  enum class Corner { kTopLeft, kTopRight, kBottomLeft, kBottomRight };
  void draw_text(const ViewRect& rect, const std::string& left, const std::string& right = "",
                 Corner corner = Corner::kTopLeft);
  // Reads rect's pixels as RGB, top row first (3 * width * height bytes).
  void read_rgb(const ViewRect& rect, std::uint8_t* rgb);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ontogeny::sim
