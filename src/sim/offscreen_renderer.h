#pragma once
// Offscreen rendering of a MuJoCo model (internal to sim/; other modules use MujocoBody).
//
// Backend from $ONTOGENY_GL: unset or "osmesa" -> OSMesa (software, always available);
// "egl" -> an EGL pbuffer context; anything else -> std::runtime_error naming the value.
// Each renderer owns its GL context and makes it current before every render, so several may
// live in one thread. Not thread-safe.

#include <cstdint>
#include <memory>
#include <string>

struct mjModel_;
struct mjData_;

namespace ontogeny::sim {

// An offscreen OpenGL context of the $ONTOGENY_GL backend with a width x height colour and depth
// buffer. Throws std::runtime_error if none can be made.
class OffscreenGl {
 public:
  OffscreenGl(int width, int height);
  ~OffscreenGl();
  OffscreenGl(const OffscreenGl&) = delete;
  OffscreenGl& operator=(const OffscreenGl&) = delete;
  // Makes this context the thread's current one; throws std::runtime_error if it cannot.
  void make_current();
  // "osmesa" or "egl".
  const std::string& backend() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class OffscreenRenderer {
 public:
  // Makes the GL and MuJoCo render contexts for `model`; the offscreen buffer is max_width x
  // max_height (the model's offwidth and offheight are ignored). Throws std::runtime_error if no GL context can be made.
  OffscreenRenderer(const mjModel_* model, int max_width, int max_height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Renders fixed camera `camera_id` at width x height into rgb (3 bytes a pixel) and, if not
  // null, the raw [0,1] depth buffer into depth; both top row first.
  void render(const mjModel_* model, mjData_* data, int camera_id, int width, int height,
              std::uint8_t* rgb, float* depth);

  // Near and far clip planes the renders use, metres.
  double znear() const;
  double zfar() const;
  // "osmesa" or "egl".
  const std::string& backend() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ontogeny::sim
