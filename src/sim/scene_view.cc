#include "sim/scene_view.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "core/check.h"
#include "sim/offscreen_renderer.h"

namespace ontogeny::sim {

namespace {

mjrRect to_mjr(const ViewRect& r) { return {r.left, r.bottom, r.width, r.height}; }

// The heading of camera `id`'s optical axis (its -z) in the world's x-y plane, degrees, as
// MuJoCo's free-camera azimuth counts it.
double camera_heading_deg(const mjData* d, int id) {
  const mjtNum* R = d->cam_xmat + 9 * id;  // row-major; column 2 is the camera's z axis
  return std::atan2(-R[5], -R[2]) * 180.0 / M_PI;
}

}  // namespace

struct SceneView::Impl {
  MujocoBody& body;
  const mjModel* m;
  int width, height;
  OffscreenGl gl;
  mjrContext context;
  mjvScene scene;        // the free camera's, with shadows
  mjvScene robot_scene;  // as the body renders its cameras
  mjvOption option;
  mjvCamera free_camera;
  mjvCamera fixed_camera;
  std::vector<unsigned char> scratch;

  // Defaults first, so that freeing is safe whatever the constructor got to.
  Impl(MujocoBody& b, int w, int h) : body(b), m(b.mj_model()), width(w), height(h), gl(w, h) {
    mjr_defaultContext(&context);
    mjv_defaultScene(&scene);
    mjv_defaultScene(&robot_scene);
  }

  ~Impl() {
    mjv_freeScene(&robot_scene);
    mjv_freeScene(&scene);
    // MuJoCo frees GL objects in whatever context is current: make it ours, not the robot's.
    try {
      gl.make_current();
      mjr_freeContext(&context);
    } catch (...) {
      // Leak rather than free another context's objects; never throw here.
    }
  }

  void render(mjvCamera* camera, mjvScene* s, const ViewRect& rect,
              const std::vector<SceneMarker>& markers = {}) {
    mjv_updateScene(m, body.mj_data(), &option, nullptr, camera, mjCAT_ALL, s);
    for (const SceneMarker& marker : markers) add_marker(s, marker);
    mjr_render(to_mjr(rect), s, &context);
  }

  static void add_marker(mjvScene* s, const SceneMarker& marker) {
    if (s->ngeom >= s->maxgeom) return;
    const mjtNum size[3] = {marker.radius, marker.radius, marker.radius};
    const mjtNum pos[3] = {marker.position.x(), marker.position.y(), marker.position.z()};
    mjvGeom* g = s->geoms + s->ngeom++;
    mjv_initGeom(g, mjGEOM_SPHERE, size, pos, nullptr, marker.rgba.data());
    g->category = mjCAT_DECOR;
  }
};

SceneView::SceneView(MujocoBody& body, int width, int height, const SceneCameraPose& pose)
    : impl_(std::make_unique<Impl>(body, width, height)) {
  Impl& v = *impl_;
  v.gl.make_current();
  // The offscreen buffer's size comes from the model: set it on a private copy.
  mjModel* sized = mj_copyModel(nullptr, v.m);
  if (!sized) throw std::runtime_error("MuJoCo: cannot copy the model for the scene view");
  sized->vis.global.offwidth = width;
  sized->vis.global.offheight = height;
  try {
    mjr_makeContext(sized, &v.context, mjFONTSCALE_150);
  } catch (...) {
    mj_deleteModel(sized);
    throw;
  }
  mj_deleteModel(sized);
  mjr_setBuffer(mjFB_OFFSCREEN, &v.context);
  if (v.context.currentBuffer != mjFB_OFFSCREEN) {
    throw std::runtime_error(v.gl.backend() +
                             ": the scene view's offscreen buffer is not supported");
  }
  mjv_defaultOption(&v.option);
  mjv_makeScene(v.m, &v.scene, 4000);
  mjv_makeScene(v.m, &v.robot_scene, 2000);
  // The body's own renderer draws its cameras without these passes (offscreen_renderer.cc).
  for (int flag : {mjRND_SHADOW, mjRND_REFLECTION, mjRND_SKYBOX, mjRND_FOG, mjRND_HAZE}) {
    v.robot_scene.flags[flag] = 0;
  }
  mjv_defaultFreeCamera(v.m, &v.free_camera);
  v.free_camera.azimuth = pose.azimuth;
  const std::vector<std::string> cameras = body.camera_names();
  if (pose.from_robot_camera && !cameras.empty()) {
    const int id = mj_name2id(v.m, mjOBJ_CAMERA, cameras.front().c_str());
    v.free_camera.azimuth += camera_heading_deg(body.mj_data(), id);
  }
  v.free_camera.elevation = pose.elevation;
  v.free_camera.distance *= pose.distance_scale;
  mjv_defaultCamera(&v.fixed_camera);
  v.fixed_camera.type = mjCAMERA_FIXED;
}

SceneView::~SceneView() = default;

std::vector<std::string> SceneView::camera_names() const { return impl_->body.camera_names(); }

double SceneView::camera_aspect(std::string_view camera) const {
  const body::CameraIntrinsics k = impl_->body.camera_intrinsics(camera);
  return static_cast<double>(k.width) / k.height;
}

void SceneView::move_camera(Motion motion, double dx, double dy) {
  const int action = motion == Motion::kRotate ? mjMOUSE_ROTATE_V
                     : motion == Motion::kPan  ? mjMOUSE_MOVE_V
                                               : mjMOUSE_ZOOM;
  mjv_moveCamera(impl_->m, action, dx, dy, &impl_->scene, &impl_->free_camera);
}

void SceneView::begin_frame() {
  impl_->gl.make_current();
  mjr_setBuffer(mjFB_OFFSCREEN, &impl_->context);
  mjr_rectangle({0, 0, impl_->width, impl_->height}, 0.0f, 0.0f, 0.0f, 1.0f);
}

void SceneView::draw_scene(const ViewRect& rect) {
  impl_->render(&impl_->free_camera, &impl_->scene, rect);
}

void SceneView::draw_scene(const ViewRect& rect, const std::vector<SceneMarker>& markers) {
  impl_->render(&impl_->free_camera, &impl_->scene, rect, markers);
}

void SceneView::draw_camera(std::string_view camera, const ViewRect& rect) {
  impl_->body.camera_intrinsics(camera);  // throws UnknownNameError for a camera not the body's
  impl_->fixed_camera.fixedcamid = mj_name2id(impl_->m, mjOBJ_CAMERA, std::string(camera).c_str());
  impl_->render(&impl_->fixed_camera, &impl_->robot_scene, rect);
}

void SceneView::draw_image(const body::ImageRGB& image, const ViewRect& rect) {
  if (image.empty() || rect.width <= 0 || rect.height <= 0) return;
  const std::size_t row = static_cast<std::size_t>(rect.width) * 3;
  impl_->scratch.resize(row * rect.height);
  for (int y = 0; y < rect.height; ++y) {
    const int from_y = y * image.height / rect.height;
    // OpenGL rows go bottom first.
    std::uint8_t* out = impl_->scratch.data() + row * (rect.height - 1 - y);
    for (int x = 0; x < rect.width; ++x) {
      const int from_x = x * image.width / rect.width;
      std::memcpy(out + 3 * x, image.at(from_x, from_y), 3);
    }
  }
  mjr_drawPixels(impl_->scratch.data(), nullptr, to_mjr(rect), &impl_->context);
}

void SceneView::draw_text(const ViewRect& rect, const std::string& left, const std::string& right,
                          Corner corner) {
  const int grid = corner == Corner::kTopLeft      ? mjGRID_TOPLEFT
                   : corner == Corner::kTopRight   ? mjGRID_TOPRIGHT
                   : corner == Corner::kBottomLeft ? mjGRID_BOTTOMLEFT
                                                   : mjGRID_BOTTOMRIGHT;
  mjr_overlay(mjFONT_NORMAL, grid, to_mjr(rect), left.c_str(),
              right.empty() ? nullptr : right.c_str(), &impl_->context);
}

void SceneView::read_rgb(const ViewRect& rect, std::uint8_t* rgb) {
  const std::size_t row = static_cast<std::size_t>(rect.width) * 3;
  impl_->scratch.resize(row * rect.height);
  mjr_readPixels(impl_->scratch.data(), nullptr, to_mjr(rect), &impl_->context);
  // OpenGL rows come bottom first.
  for (int y = 0; y < rect.height; ++y) {
    std::memcpy(rgb + row * y, impl_->scratch.data() + row * (rect.height - 1 - y), row);
  }
}

}  // namespace ontogeny::sim
