#pragma once
// A desktop window that shows frames and reports the keyboard and mouse: GLFW for the window and
// its events, Xlib to paint. The frames are rendered offscreen (sim/scene_view.h): MuJoCo binds
// one GL platform per process, and the robot's cameras render with OSMesa (or EGL), so the
// window holds no GL context of its own (GLFW_NO_API) and is painted with XPutImage.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "body/image.h"

namespace ontogeny::viewer {

// What the user did, as the viewer wants to hear it.
struct WindowEvents {
  std::function<void(char)> on_char;  // printable keys: ' ', '+', '-', '.'
  std::function<void()> on_escape;
  std::function<void()> on_right_arrow;
  // A drag of (dx, dy) pixels with the left (rotate) or right (pan) button, or a scroll.
  std::function<void(bool left_button, double dx, double dy)> on_drag;
  std::function<void(double dy)> on_scroll;
};

class Window {
 public:
  // Opens a width x height window titled `title` on $DISPLAY. Throws std::runtime_error naming
  // the problem (no display, no X11, a visual that is not true colour).
  Window(int width, int height, const std::string& title, WindowEvents events);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  int width() const;
  int height() const;
  // Paints an RGB frame (width x height, top row first).
  void show(const std::uint8_t* rgb);
  // What the window shows now, read back from the X server.
  body::ImageRGB grab();
  // Handles pending events; wait() blocks up to `seconds` for one.
  void poll();
  void wait(double seconds);
  // The window's close button was pressed.
  bool close_requested() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ontogeny::viewer
