#include "egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <string>

namespace flatslide::camera_detail {
namespace {

struct GlContext {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
};

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error("sim camera: " + what + " (EGL error 0x" +
                           [] {
                             char b[16];
                             std::snprintf(b, sizeof b, "%x", eglGetError());
                             return std::string(b);
                           }() +
                           "; headless rendering needs Mesa's EGL: libegl-mesa0, libgl1-mesa-dri)");
}

GlContext create() {
  GlContext g;
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_display) fail("no eglGetPlatformDisplayEXT");
  g.display = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint major = 0, minor = 0;
  if (g.display == EGL_NO_DISPLAY || !eglInitialize(g.display, &major, &minor)) {
    fail("no surfaceless EGL display");
  }
  const EGLint attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8,
                               EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, 24,
                               EGL_STENCIL_SIZE, 8, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config;
  EGLint configs = 0;
  if (!eglChooseConfig(g.display, attributes, &config, 1, &configs) || configs < 1) {
    fail("no EGL config with RGBA8, depth 24, stencil 8 and OpenGL");
  }
  if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(OpenGL) refused");
  g.context = eglCreateContext(g.display, config, EGL_NO_CONTEXT, nullptr);
  if (g.context == EGL_NO_CONTEXT) fail("no OpenGL context");
  return g;
}

}  // namespace

void make_gl_current() {
  static std::mutex mutex;
  static GlContext gl;
  std::lock_guard<std::mutex> lock(mutex);
  if (gl.context == EGL_NO_CONTEXT) gl = create();
  if (!eglMakeCurrent(gl.display, EGL_NO_SURFACE, EGL_NO_SURFACE, gl.context)) {
    fail("eglMakeCurrent refused");
  }
}

}  // namespace flatslide::camera_detail
