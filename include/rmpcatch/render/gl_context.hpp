#pragma once
// The GL context a Renderer draws in: one interface, two implementations in
// their own files (src/render/osmesa_context.cpp; src/render/egl/egl_context.cpp,
// built when CMake finds EGL, else src/render/egl/no_egl.cpp). MuJoCo draws into
// its own off-screen framebuffer (mjr_setBuffer(mjFB_OFFSCREEN)) in either, so
// the context needs no window and no drawable of its own.
//
// One backend per process: MuJoCo 2.2.2 loads its GL entry points once per
// process, through the GetProcAddress of the platform library it finds at the
// first mjr_makeContext (EGL's if libEGL is global by then, else OSMesa's), so
// every context of a process must be of the backend the first one had. Asking
// for the other one later is a RenderError (`auto` then takes the process's).
#include <memory>
#include <string>
#include <vector>

namespace rmpcatch::render {

/// render.backend: osmesa | egl | auto (EGL when a context can be made, else OSMesa).
enum class Backend { kOsmesa, kEgl, kAuto };

/// "osmesa", "egl", "auto".
const char* backendName(Backend b);
/// The values of render.backend, in the order above.
std::vector<std::string> backendNames();
/// The backend named `name` (one of backendNames()); RenderError otherwise.
Backend backendFromName(const std::string& name);

/// A current-able GL context (compatibility profile) on the calling thread.
class GlContext {
 public:
  virtual ~GlContext() = default;
  /// kOsmesa or kEgl (never kAuto).
  virtual Backend backend() const = 0;
  /// Makes this context current on the calling thread (no-op when it is); RenderError on failure.
  virtual void makeCurrent() = 0;
  /// A GL entry point of this context's platform (OSMesaGetProcAddress / eglGetProcAddress).
  virtual void* procAddress(const char* name) const = 0;
  /// What draws: GL_RENDERER, and for EGL the display it came from
  /// ("llvmpipe (LLVM 15.0.6, 256 bits)", "... via EGL surfaceless").
  const std::string& device() const { return device_; }

 protected:
  std::string device_;
};

/// A context of `requested` on this thread, made current. `auto`: EGL when the
/// process has not rendered yet and an EGL context can be made, else the
/// process's backend / OSMesa. RenderError (one line, naming render.backend)
/// when `egl` cannot be made or the process already renders with the other backend.
std::unique_ptr<GlContext> makeGlContext(Backend requested);

/// Whether this build has the EGL backend (CMake found EGL).
bool eglBuilt();
/// Whether an EGL context can be made in this process, without making one
/// current (false with the reason in *why_not). Probing loads libEGL locally
/// (RTLD_LOCAL), which does not change what MuJoCo later loads.
bool eglAvailable(std::string* why_not = nullptr);
/// The backend the contexts of this process have (kAuto before the first one).
Backend processBackend();

}  // namespace rmpcatch::render
