#include "rmpcatch/render/gl_context.hpp"

#include <mutex>

#include "gl_backends.hpp"
#include "rmpcatch/render/renderer.hpp"

namespace rmpcatch::render {

namespace {

std::mutex& latchMutex() {
  static std::mutex m;
  return m;
}
// The backend of the first context this process made (kAuto: none yet).
Backend& latched() {
  static Backend b = Backend::kAuto;
  return b;
}

}  // namespace

const char* backendName(Backend b) {
  switch (b) {
    case Backend::kOsmesa: return "osmesa";
    case Backend::kEgl: return "egl";
    case Backend::kAuto: return "auto";
  }
  return "?";
}

std::vector<std::string> backendNames() { return {"osmesa", "egl", "auto"}; }

Backend backendFromName(const std::string& name) {
  for (Backend b : {Backend::kOsmesa, Backend::kEgl, Backend::kAuto}) {
    if (name == backendName(b)) return b;
  }
  throw RenderError("render.backend: must be one of osmesa, egl, auto, got '" + name + "'");
}

bool eglBuilt() { return detail::eglBuiltIn(); }

bool eglAvailable(std::string* why_not) { return detail::probeEgl(why_not); }

Backend processBackend() {
  std::lock_guard<std::mutex> lock(latchMutex());
  return latched();
}

std::unique_ptr<GlContext> makeGlContext(Backend requested) {
  std::lock_guard<std::mutex> lock(latchMutex());
  Backend& process = latched();
  if (requested == Backend::kAuto && process != Backend::kAuto) requested = process;
  if (process != Backend::kAuto && requested != process) {
    throw RenderError(std::string("render.backend: ") + backendName(requested) + " requested, but this process already renders with " +
                      backendName(process) + " (MuJoCo loads GL once per process: one backend per process)");
  }
  std::unique_ptr<GlContext> ctx;
  if (requested == Backend::kOsmesa) {
    ctx = detail::makeOsmesaContext();
  } else {
    std::string why;
    ctx = detail::makeEglContext(&why);
    if (!ctx && requested == Backend::kEgl) {
      throw RenderError("render.backend: egl: no EGL context (" + why + "); use render.backend: osmesa or auto");
    }
    if (!ctx) ctx = detail::makeOsmesaContext();  // auto
  }
  process = ctx->backend();
  return ctx;
}

}  // namespace rmpcatch::render
