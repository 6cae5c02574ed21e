// The EGL backend of a build without EGL (CMake found no EGL headers/library):
// render.backend: egl is then a one-line error and `auto` takes OSMesa.
#include "../gl_backends.hpp"

namespace rmpcatch::render::detail {

namespace {
constexpr const char* kNoEgl = "this build has no EGL backend (CMake found no EGL; apt-get install libegl-dev and rebuild)";
}

bool eglBuiltIn() { return false; }

bool probeEgl(std::string* why_not) {
  if (why_not) *why_not = kNoEgl;
  return false;
}

std::unique_ptr<GlContext> makeEglContext(std::string* why_not) {
  if (why_not) *why_not = kNoEgl;
  return nullptr;
}

}  // namespace rmpcatch::render::detail
