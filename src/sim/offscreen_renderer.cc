#include "sim/offscreen_renderer.h"

#include <EGL/egl.h>
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <mujoco/mujoco.h>

#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "core/check.h"
#include "core/profile.h"

namespace ontogeny::sim {

namespace {

std::string chosen_backend() {
  const char* env = std::getenv("ONTOGENY_GL");
  const std::string value = env ? env : "";
  if (value.empty() || value == "osmesa") return "osmesa";
  if (value == "egl") return "egl";
  throw std::runtime_error("ONTOGENY_GL='" + value +
                           "' is not a rendering backend; expected 'osmesa' (default) or 'egl'");
}

// libEGL is loaded at run time, only when asked for. MuJoCo's GL loader looks for
// eglGetProcAddress in the process before OSMesaGetProcAddress, so merely linking libEGL makes
// every OSMesa render fail ("gladLoadGL error"); loading it RTLD_GLOBAL on demand lets MuJoCo
// find it exactly when an EGL context is the current one.
struct EglApi {
  decltype(&eglGetDisplay) GetDisplay = nullptr;
  decltype(&eglInitialize) Initialize = nullptr;
  decltype(&eglChooseConfig) ChooseConfig = nullptr;
  decltype(&eglCreatePbufferSurface) CreatePbufferSurface = nullptr;
  decltype(&eglBindAPI) BindAPI = nullptr;
  decltype(&eglCreateContext) CreateContext = nullptr;
  decltype(&eglMakeCurrent) MakeCurrent = nullptr;
  decltype(&eglDestroyContext) DestroyContext = nullptr;
  decltype(&eglDestroySurface) DestroySurface = nullptr;
  decltype(&eglTerminate) Terminate = nullptr;
};

const EglApi& egl_api() {
  static const EglApi api = [] {
    EglApi a;
    void* lib = dlopen("libEGL.so.1", RTLD_NOW | RTLD_GLOBAL);
    if (!lib) {
      throw std::runtime_error(std::string("ONTOGENY_GL=egl: cannot load libEGL.so.1 (") +
                               dlerror() + "); unset ONTOGENY_GL to render with OSMesa");
    }
    auto get = [lib](auto& fn, const char* name) {
      fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(dlsym(lib, name));
      if (!fn) throw std::runtime_error(std::string("ONTOGENY_GL=egl: libEGL lacks ") + name);
    };
    get(a.GetDisplay, "eglGetDisplay");
    get(a.Initialize, "eglInitialize");
    get(a.ChooseConfig, "eglChooseConfig");
    get(a.CreatePbufferSurface, "eglCreatePbufferSurface");
    get(a.BindAPI, "eglBindAPI");
    get(a.CreateContext, "eglCreateContext");
    get(a.MakeCurrent, "eglMakeCurrent");
    get(a.DestroyContext, "eglDestroyContext");
    get(a.DestroySurface, "eglDestroySurface");
    get(a.Terminate, "eglTerminate");
    return a;
  }();
  return api;
}

}  // namespace

struct OffscreenGl::Impl {
  std::string backend;
  int buffer_width = 0;
  int buffer_height = 0;
  // OSMesa
  OSMesaContext osmesa = nullptr;
  std::vector<unsigned char> osmesa_buffer;
  // EGL
  EGLDisplay egl_display = EGL_NO_DISPLAY;
  EGLSurface egl_surface = EGL_NO_SURFACE;
  EGLContext egl_context = EGL_NO_CONTEXT;

  void make_osmesa() {
    // llvmpipe's rasteriser threads cost more than they give at 320x240 (a frame is ~20 of its
    // 64 px tiles): rasterising in the calling thread took the study's frame from 1.93 to
    // 1.69 ms, and a sweep's one run per core no longer fights its own helper threads. Read
    // when the first context is made; a user's LP_NUM_THREADS wins (docs/performance.md).
    ::setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
    osmesa = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
    if (!osmesa) throw std::runtime_error("OSMesa: cannot create a GL context");
    osmesa_buffer.assign(static_cast<std::size_t>(buffer_width) * buffer_height * 4, 0);
  }

  void make_egl() {
    const EglApi& egl = egl_api();
    egl_display = egl.GetDisplay(EGL_DEFAULT_DISPLAY);
    if (egl_display == EGL_NO_DISPLAY || !egl_api().Initialize(egl_display, nullptr, nullptr)) {
      throw std::runtime_error(
          "ONTOGENY_GL=egl: no EGL display could be initialised (no GPU driver?); unset "
          "ONTOGENY_GL to render with OSMesa");
    }
    const EGLint config_attribs[] = {EGL_SURFACE_TYPE,
                                     EGL_PBUFFER_BIT,
                                     EGL_RENDERABLE_TYPE,
                                     EGL_OPENGL_BIT,
                                     EGL_RED_SIZE,
                                     8,
                                     EGL_GREEN_SIZE,
                                     8,
                                     EGL_BLUE_SIZE,
                                     8,
                                     EGL_ALPHA_SIZE,
                                     8,
                                     EGL_DEPTH_SIZE,
                                     24,
                                     EGL_STENCIL_SIZE,
                                     8,
                                     EGL_NONE};
    EGLConfig config;
    EGLint count = 0;
    if (!egl_api().ChooseConfig(egl_display, config_attribs, &config, 1, &count) || count < 1) {
      throw std::runtime_error("ONTOGENY_GL=egl: no EGL config with an OpenGL pbuffer");
    }
    const EGLint surface_attribs[] = {EGL_WIDTH, buffer_width, EGL_HEIGHT, buffer_height, EGL_NONE};
    egl_surface = egl_api().CreatePbufferSurface(egl_display, config, surface_attribs);
    if (egl_surface == EGL_NO_SURFACE) {
      throw std::runtime_error("ONTOGENY_GL=egl: cannot create a pbuffer surface");
    }
    if (!egl_api().BindAPI(EGL_OPENGL_API)) {
      throw std::runtime_error("ONTOGENY_GL=egl: the EGL driver does not offer desktop OpenGL");
    }
    egl_context = egl_api().CreateContext(egl_display, config, EGL_NO_CONTEXT, nullptr);
    if (egl_context == EGL_NO_CONTEXT) {
      throw std::runtime_error("ONTOGENY_GL=egl: cannot create an OpenGL context");
    }
  }

  void make_current() {
    if (backend == "osmesa") {
      if (!OSMesaMakeCurrent(osmesa, osmesa_buffer.data(), GL_UNSIGNED_BYTE, buffer_width,
                             buffer_height)) {
        throw std::runtime_error("OSMesa: cannot make the GL context current");
      }
    } else if (!egl_api().MakeCurrent(egl_display, egl_surface, egl_surface, egl_context)) {
      throw std::runtime_error("EGL: cannot make the GL context current");
    }
  }

  void destroy_gl() {
    if (osmesa) OSMesaDestroyContext(osmesa);
    osmesa = nullptr;
    if (egl_display != EGL_NO_DISPLAY) {
      egl_api().MakeCurrent(egl_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      if (egl_context != EGL_NO_CONTEXT) egl_api().DestroyContext(egl_display, egl_context);
      if (egl_surface != EGL_NO_SURFACE) egl_api().DestroySurface(egl_display, egl_surface);
      egl_api().Terminate(egl_display);
    }
    egl_display = EGL_NO_DISPLAY;
  }

  ~Impl() { destroy_gl(); }
};

OffscreenGl::OffscreenGl(int width, int height) : impl_(std::make_unique<Impl>()) {
  Impl& g = *impl_;
  g.backend = chosen_backend();
  g.buffer_width = width;
  g.buffer_height = height;
  if (g.backend == "osmesa") {
    g.make_osmesa();
  } else {
    g.make_egl();
  }
}

OffscreenGl::~OffscreenGl() = default;
void OffscreenGl::make_current() { impl_->make_current(); }
const std::string& OffscreenGl::backend() const { return impl_->backend; }

struct OffscreenRenderer::Impl {
  std::unique_ptr<OffscreenGl> gl;  // before the MuJoCo context, so destroyed after it
  // MuJoCo
  mjrContext context;
  mjvScene scene;
  mjvOption option;
  mjvCamera camera;
  bool mjr_made = false;
  bool scene_made = false;
  std::vector<unsigned char> rgb_scratch;
  std::vector<float> depth_scratch;
  int buffer_width = 0, buffer_height = 0;
  double znear = 0.0, zfar = 0.0;

  ~Impl() {
    if (scene_made) mjv_freeScene(&scene);
    if (mjr_made) {
      try {
        gl->make_current();
      } catch (...) {
        // Freeing without a current context leaks GL objects at worst; never throw here.
      }
      mjr_freeContext(&context);
    }
  }
};

OffscreenRenderer::OffscreenRenderer(const mjModel_* model_in, int max_width, int max_height)
    : impl_(std::make_unique<Impl>()) {
  Impl& r = *impl_;
  // mjr_makeContext sizes the offscreen buffer from the model; size it to the largest camera on
  // a private copy of the visual settings rather than asking every model to get it right. No
  // larger: the models' 640x480 behind 320x240 cameras cost pas-head about 5% more CPU time under
  // llvmpipe, for the same images (docs/performance.md).
  mjModel* model = mj_copyModel(nullptr, model_in);
  if (!model) throw std::runtime_error("MuJoCo: cannot copy the model for rendering");
  model->vis.global.offwidth = max_width;
  model->vis.global.offheight = max_height;
  r.buffer_width = model->vis.global.offwidth;
  r.buffer_height = model->vis.global.offheight;
  r.znear = model->vis.map.znear * model->stat.extent;
  r.zfar = model->vis.map.zfar * model->stat.extent;
  try {
    r.gl = std::make_unique<OffscreenGl>(r.buffer_width, r.buffer_height);
    r.gl->make_current();
    mjr_defaultContext(&r.context);
    mjr_makeContext(model, &r.context, mjFONTSCALE_100);
    r.mjr_made = true;
    mjr_setBuffer(mjFB_OFFSCREEN, &r.context);
    if (r.context.currentBuffer != mjFB_OFFSCREEN) {
      throw std::runtime_error(r.gl->backend() + ": the offscreen framebuffer is not supported");
    }
  } catch (...) {
    mj_deleteModel(model);
    throw;
  }
  mj_deleteModel(model);

  mjv_defaultScene(&r.scene);
  mjv_makeScene(model_in, &r.scene, 2000);
  r.scene_made = true;
  mjv_defaultOption(&r.option);
  mjv_defaultCamera(&r.camera);
  r.camera.type = mjCAMERA_FIXED;
  // Robot cameras need no eye candy; these are the expensive passes.
  r.scene.flags[mjRND_SHADOW] = 0;
  r.scene.flags[mjRND_REFLECTION] = 0;
  r.scene.flags[mjRND_SKYBOX] = 0;
  r.scene.flags[mjRND_FOG] = 0;
  r.scene.flags[mjRND_HAZE] = 0;
}

OffscreenRenderer::~OffscreenRenderer() = default;

void OffscreenRenderer::render(const mjModel_* model, mjData_* data, int camera_id, int width,
                               int height, std::uint8_t* rgb, float* depth) {
  Impl& r = *impl_;
  ONTOGENY_CHECK(width <= r.buffer_width && height <= r.buffer_height,
                 "OffscreenRenderer: image larger than the offscreen buffer ({}x{}, buffer {}x{})",
                 width, height, r.buffer_width, r.buffer_height);
  r.gl->make_current();
  mjr_setBuffer(mjFB_OFFSCREEN, &r.context);
  r.camera.fixedcamid = camera_id;
  {
    const core::ProfileScope scope(core::ProfileSection::kSceneUpdate);
    mjv_updateScene(model, data, &r.option, nullptr, &r.camera, mjCAT_ALL, &r.scene);
  }
  const mjrRect viewport = {0, 0, width, height};
  {
    const core::ProfileScope scope(core::ProfileSection::kRasterise);
    mjr_render(viewport, &r.scene, &r.context);
    // The GL queues the frame; only a profile waits for it here, so that the wait is charged to
    // rasterisation rather than to the readback that would wait for it anyway.
    if (core::profiling_enabled()) mjr_finish();
  }

  // OpenGL rows come bottom first; the Body interface wants the top row first.
  const core::ProfileScope scope(core::ProfileSection::kReadback);
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  r.rgb_scratch.resize(row * height);
  if (depth) r.depth_scratch.resize(static_cast<std::size_t>(width) * height);
  mjr_readPixels(r.rgb_scratch.data(), depth ? r.depth_scratch.data() : nullptr, viewport,
                 &r.context);
  for (int y = 0; y < height; ++y) {
    std::memcpy(rgb + row * y, r.rgb_scratch.data() + row * (height - 1 - y), row);
    if (depth) {
      std::memcpy(depth + static_cast<std::size_t>(width) * y,
                  r.depth_scratch.data() + static_cast<std::size_t>(width) * (height - 1 - y),
                  sizeof(float) * width);
    }
  }
}

double OffscreenRenderer::znear() const { return impl_->znear; }
double OffscreenRenderer::zfar() const { return impl_->zfar; }
const std::string& OffscreenRenderer::backend() const { return impl_->gl->backend(); }

}  // namespace ontogeny::sim
