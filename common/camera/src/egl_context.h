// One surfaceless EGL display and OpenGL context per process (Mesa's
// llvmpipe renders without a display or GPU), made current on the calling
// thread before each use. Private to flatslide_camera.
#pragma once

namespace flatslide::camera_detail {

// Makes the process's context current on this thread, creating it on first
// use. Throws std::runtime_error saying what EGL refused.
void make_gl_current();

}  // namespace flatslide::camera_detail
