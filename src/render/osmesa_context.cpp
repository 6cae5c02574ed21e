// The OSMesa backend (llvmpipe, software): a compatibility-profile context
// bound to a tiny window-system buffer that nothing draws into (MuJoCo draws
// into its own off-screen framebuffer).
//
// libOSMesa is opened at run time (dlopen), when the first OSMesa context is
// made, never linked: linked, the dynamic loader would map and relocate it and
// its LLVM (libOSMesa + libLLVM-15: ~130 MB) at the start of every process,
// also of those that never render (an analytic campaign, its workers). It is opened
// RTLD_GLOBAL: MuJoCo 2.2.2's GL loader takes OSMesaGetProcAddress when it is
// visible in the process (gl_context.hpp). Without the library, making a
// context is a one-line RenderError naming it.
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "gl_backends.hpp"
#include "rmpcatch/render/renderer.hpp"

#ifndef RMPCATCH_OSMESA_SONAME
#define RMPCATCH_OSMESA_SONAME "libOSMesa.so.8"
#endif
#ifndef RMPCATCH_OSMESA_PATH
#define RMPCATCH_OSMESA_PATH ""
#endif

namespace rmpcatch::render::detail {

namespace {

constexpr int kWindowSize = 16;

// The process's libOSMesa and the entry points the context uses (opened once, never closed).
struct Osmesa {
  using CreateContextExt = OSMesaContext (*)(GLenum, GLint, GLint, GLint, OSMesaContext);
  using DestroyContext = void (*)(OSMesaContext);
  using MakeCurrent = GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
  using GetCurrentContext = OSMesaContext (*)();
  using GetProcAddress = OSMESAproc (*)(const char*);
  CreateContextExt createContextExt = nullptr;
  DestroyContext destroyContext = nullptr;
  MakeCurrent makeCurrent = nullptr;
  GetCurrentContext getCurrentContext = nullptr;
  GetProcAddress getProcAddress = nullptr;
  std::string why_not;  ///< empty when loaded

  template <class F>
  bool sym(void* lib, F* f, const char* name) {
    *f = reinterpret_cast<F>(dlsym(lib, name));
    return *f != nullptr;
  }

  void open() {
    void* lib = nullptr;
    std::string tried;
    for (const char* name : {RMPCATCH_OSMESA_SONAME, RMPCATCH_OSMESA_PATH}) {
      if (!*name) continue;
      lib = dlopen(name, RTLD_NOW | RTLD_GLOBAL);
      if (lib) break;
      const char* err = dlerror();
      tried += std::string(tried.empty() ? "" : "; ") + (err ? err : name);
    }
    if (!lib) {
      why_not = "render: cannot load libOSMesa (" + tried + "; apt-get install libosmesa6)";
      return;
    }
    if (!sym(lib, &createContextExt, "OSMesaCreateContextExt") || !sym(lib, &destroyContext, "OSMesaDestroyContext") ||
        !sym(lib, &makeCurrent, "OSMesaMakeCurrent") || !sym(lib, &getCurrentContext, "OSMesaGetCurrentContext") ||
        !sym(lib, &getProcAddress, "OSMesaGetProcAddress")) {
      why_not = std::string("render: ") + RMPCATCH_OSMESA_SONAME + " lacks the OSMesa entry points";
    }
  }
};

const Osmesa& osmesa() {
  static Osmesa o;
  static std::once_flag once;
  std::call_once(once, [] { o.open(); });
  if (!o.why_not.empty()) throw RenderError(o.why_not);
  return o;
}

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext() : os_(osmesa()) {
    // Compatibility profile (NOTES: a core profile lacks what MuJoCo 2.2.2 needs).
    ctx_ = os_.createContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (!ctx_) throw RenderError("render: OSMesaCreateContextExt failed (is libOSMesa installed?)");
    window_.assign(static_cast<std::size_t>(4 * kWindowSize * kWindowSize), 0);
    makeCurrent();
    using GetString = const GLubyte* (*)(GLenum);
    auto get = reinterpret_cast<GetString>(procAddress("glGetString"));
    const auto* renderer = get ? reinterpret_cast<const char*>(get(GL_RENDERER)) : nullptr;
    device_ = std::string(renderer ? renderer : "?") + " via OSMesa";
  }
  ~OsmesaContext() override { os_.destroyContext(ctx_); }
  Backend backend() const override { return Backend::kOsmesa; }
  void makeCurrent() override {
    if (os_.getCurrentContext() == ctx_) return;
    if (!os_.makeCurrent(ctx_, window_.data(), GL_UNSIGNED_BYTE, kWindowSize, kWindowSize)) {
      throw RenderError("render: OSMesaMakeCurrent failed");
    }
  }
  void* procAddress(const char* name) const override { return reinterpret_cast<void*>(os_.getProcAddress(name)); }

 private:
  const Osmesa& os_;
  OSMesaContext ctx_ = nullptr;
  std::vector<std::uint8_t> window_;
};

}  // namespace

std::unique_ptr<GlContext> makeOsmesaContext() { return std::make_unique<OsmesaContext>(); }

}  // namespace rmpcatch::render::detail
