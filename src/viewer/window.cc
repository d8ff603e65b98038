#include "viewer/window.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

// GLFW's X11 handles (glfw3native.h's, declared here: that header wants Xrandr's headers too).
extern "C" Display* glfwGetX11Display(void);
extern "C" ::Window glfwGetX11Window(GLFWwindow* window);

#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace ontogeny::viewer {
namespace {

// The shift of a true-colour channel's lowest bit.
int shift_of(unsigned long mask) { return mask ? __builtin_ctzl(mask) : 0; }

std::string glfw_error() {
  const char* text = nullptr;
  glfwGetError(&text);
  return text ? text : "unknown GLFW error";
}

}  // namespace

struct Window::Impl {
  int width, height;
  WindowEvents events;
  GLFWwindow* window = nullptr;
  Display* display = nullptr;
  ::Window xwindow = 0;
  GC gc = nullptr;
  XImage* image = nullptr;
  int rshift = 0, gshift = 0, bshift = 0;
  double last_x = 0, last_y = 0;

  static Impl& of(GLFWwindow* w) { return *static_cast<Impl*>(glfwGetWindowUserPointer(w)); }

  void install_callbacks() {
    glfwSetWindowUserPointer(window, this);
    glfwSetCharCallback(window, [](GLFWwindow* w, unsigned int c) {
      if (c < 128 && of(w).events.on_char) of(w).events.on_char(static_cast<char>(c));
    });
    glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int) {
      if (action == GLFW_RELEASE) return;
      Impl& s = of(w);
      if (key == GLFW_KEY_ESCAPE && s.events.on_escape) s.events.on_escape();
      if (key == GLFW_KEY_RIGHT && s.events.on_right_arrow) s.events.on_right_arrow();
    });
    glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) {
      Impl& s = of(w);
      const bool left = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
      const bool right = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
      if ((left || right) && s.events.on_drag) s.events.on_drag(left, x - s.last_x, y - s.last_y);
      s.last_x = x;
      s.last_y = y;
    });
    glfwSetScrollCallback(window, [](GLFWwindow* w, double, double dy) {
      if (of(w).events.on_scroll) of(w).events.on_scroll(dy);
    });
  }

  // An XImage in the window's own pixel format, to paint frames through.
  void make_image() {
    XWindowAttributes attributes;
    XGetWindowAttributes(display, xwindow, &attributes);
    Visual* visual = attributes.visual;
    if (visual->c_class != TrueColor) {
      throw std::runtime_error("the X display's visual is not true colour; cannot show frames");
    }
    rshift = shift_of(visual->red_mask);
    gshift = shift_of(visual->green_mask);
    bshift = shift_of(visual->blue_mask);
    char* data = static_cast<char*>(std::calloc(static_cast<std::size_t>(width) * height, 4));
    image = XCreateImage(display, visual, attributes.depth, ZPixmap, 0, data, width, height, 32, 0);
    if (!image) {
      std::free(data);
      throw std::runtime_error("Xlib cannot make an image for the window");
    }
    gc = XCreateGC(display, xwindow, 0, nullptr);
  }
};

Window::Window(int width, int height, const std::string& title, WindowEvents events)
    : impl_(std::make_unique<Impl>()) {
  Impl& w = *impl_;
  w.width = width;
  w.height = height;
  w.events = std::move(events);
  if (!glfwInit()) {
    throw std::runtime_error("cannot open a window (is DISPLAY set to a running X server?): " +
                             glfw_error());
  }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
  w.window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!w.window) {
    const std::string why = glfw_error();
    glfwTerminate();
    throw std::runtime_error("cannot open a window: " + why);
  }
  w.display = glfwGetX11Display();
  w.xwindow = glfwGetX11Window(w.window);
  w.install_callbacks();
  try {
    w.make_image();
  } catch (...) {
    glfwDestroyWindow(w.window);
    glfwTerminate();
    throw;
  }
  XSync(w.display, False);
  glfwPollEvents();
}

Window::~Window() {
  Impl& w = *impl_;
  if (w.image) XDestroyImage(w.image);  // frees its data too
  if (w.gc) XFreeGC(w.display, w.gc);
  glfwDestroyWindow(w.window);
  glfwTerminate();
}

int Window::width() const { return impl_->width; }
int Window::height() const { return impl_->height; }

void Window::show(const std::uint8_t* rgb) {
  Impl& w = *impl_;
  for (int y = 0; y < w.height; ++y) {
    for (int x = 0; x < w.width; ++x) {
      const std::uint8_t* p = rgb + (static_cast<std::size_t>(y) * w.width + x) * 3;
      XPutPixel(w.image, x, y,
                (static_cast<unsigned long>(p[0]) << w.rshift) |
                    (static_cast<unsigned long>(p[1]) << w.gshift) |
                    (static_cast<unsigned long>(p[2]) << w.bshift));
    }
  }
  XPutImage(w.display, w.xwindow, w.gc, w.image, 0, 0, 0, 0, w.width, w.height);
  XFlush(w.display);
}

body::ImageRGB Window::grab() {
  Impl& w = *impl_;
  XSync(w.display, False);
  body::ImageRGB out(w.width, w.height);
  XImage* shot = XGetImage(w.display, w.xwindow, 0, 0, w.width, w.height, AllPlanes, ZPixmap);
  if (!shot) throw std::runtime_error("cannot read the window's pixels back from the X server");
  for (int y = 0; y < w.height; ++y) {
    for (int x = 0; x < w.width; ++x) {
      const unsigned long v = XGetPixel(shot, x, y);
      std::uint8_t* p = out.pixels.data() + (static_cast<std::size_t>(y) * w.width + x) * 3;
      p[0] = static_cast<std::uint8_t>(v >> w.rshift);
      p[1] = static_cast<std::uint8_t>(v >> w.gshift);
      p[2] = static_cast<std::uint8_t>(v >> w.bshift);
    }
  }
  XDestroyImage(shot);
  return out;
}

void Window::poll() { glfwPollEvents(); }
void Window::wait(double seconds) { glfwWaitEventsTimeout(seconds); }
bool Window::close_requested() const { return glfwWindowShouldClose(impl_->window); }

}  // namespace ontogeny::viewer
