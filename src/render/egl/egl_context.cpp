// The EGL backend: a surfaceless compatibility-profile context (desktop GL)
// on the first EGL display that gives one, in this order: a GPU's EGL device
// (EGL_EXT_platform_device, a device without EGL_MESA_device_software), Mesa's
// surfaceless platform (EGL_MESA_platform_surfaceless: llvmpipe on a machine
// without a GPU), any other (software) device. No window, no pbuffer: the
// context is made current with EGL_NO_SURFACE (EGL_KHR_surfaceless_context)
// and MuJoCo draws into its own off-screen framebuffer.
//
// libEGL is opened at run time, first locally (RTLD_LOCAL: probing it, `auto`
// falling back to OSMesa, leaves MuJoCo's GL loader looking at OSMesa), then,
// when the first context is made, globally: MuJoCo 2.2.2's loader takes
// eglGetProcAddress when it is visible in the process, and with it GL entry
// points that dispatch to whichever EGL vendor (Mesa, a GPU driver) owns the
// current context.
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>

#include <cstdio>
#include <cstring>
#include <mutex>
#include <string>
#include <vector>

#include "../gl_backends.hpp"
#include "rmpcatch/render/renderer.hpp"

namespace rmpcatch::render::detail {

namespace {

constexpr const char* kLibEgl = "libEGL.so.1";

bool hasExtension(const char* list, const char* name) {
  if (!list) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

// The process's EGL: the library, its entry points and the display chosen
// (initialised once, never terminated: every thread's context lives on it).
struct Egl {
  void* lib = nullptr;
  PFNEGLGETPROCADDRESSPROC getProcAddress = nullptr;
  PFNEGLGETERRORPROC getError = nullptr;
  PFNEGLQUERYSTRINGPROC queryString = nullptr;
  PFNEGLINITIALIZEPROC initialize = nullptr;
  PFNEGLTERMINATEPROC terminate = nullptr;
  PFNEGLCHOOSECONFIGPROC chooseConfig = nullptr;
  PFNEGLBINDAPIPROC bindApi = nullptr;
  PFNEGLCREATECONTEXTPROC createContext = nullptr;
  PFNEGLDESTROYCONTEXTPROC destroyContext = nullptr;
  PFNEGLMAKECURRENTPROC makeCurrent = nullptr;
  PFNEGLGETCURRENTCONTEXTPROC getCurrentContext = nullptr;
  PFNEGLGETPLATFORMDISPLAYEXTPROC getPlatformDisplay = nullptr;
  PFNEGLQUERYDEVICESEXTPROC queryDevices = nullptr;
  PFNEGLQUERYDEVICESTRINGEXTPROC queryDeviceString = nullptr;

  EGLDisplay display = EGL_NO_DISPLAY;
  EGLConfig config = nullptr;
  std::string display_kind;  // "EGL device (GPU)", "EGL surfaceless", "EGL device (software)"
  std::string why_not;       // empty when a display was found
  bool global = false;       // libEGL re-opened RTLD_GLOBAL

  template <class F>
  bool sym(F* f, const char* name) {
    *f = reinterpret_cast<F>(dlsym(lib, name));
    return *f != nullptr;
  }

  std::string errorText() const { return "EGL error 0x" + hex(getError ? getError() : 0); }
  static std::string hex(EGLint v) {
    char b[16];
    std::snprintf(b, sizeof b, "%04x", static_cast<unsigned>(v));
    return b;
  }

  // A compatibility-profile context can be made on `d` (initialised here); config chosen.
  bool tryDisplay(EGLDisplay d, const std::string& kind, std::string* why) {
    if (d == EGL_NO_DISPLAY) {
      *why = kind + ": no display";
      return false;
    }
    EGLint major = 0, minor = 0;
    if (!initialize(d, &major, &minor)) {
      *why = kind + ": eglInitialize failed (" + errorText() + ")";
      return false;
    }
    const char* ext = queryString(d, EGL_EXTENSIONS);
    if (!hasExtension(ext, "EGL_KHR_surfaceless_context")) {
      *why = kind + ": no EGL_KHR_surfaceless_context";
      terminate(d);
      return false;
    }
    if (!hasExtension(queryString(d, EGL_CLIENT_APIS), "OpenGL")) {
      *why = kind + ": no desktop OpenGL";
      terminate(d);
      return false;
    }
    const EGLint attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8,
                              EGL_BLUE_SIZE, 8, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
    EGLConfig cfg = nullptr;
    EGLint n = 0;
    if (!chooseConfig(d, attribs, &cfg, 1, &n) || n < 1) {
      *why = kind + ": no OpenGL config";
      terminate(d);
      return false;
    }
    bindApi(EGL_OPENGL_API);
    EGLContext probe = createContext(d, cfg, EGL_NO_CONTEXT, nullptr);
    if (probe == EGL_NO_CONTEXT) {
      *why = kind + ": eglCreateContext failed (" + errorText() + ")";
      terminate(d);
      return false;
    }
    destroyContext(d, probe);
    display = d;
    config = cfg;
    display_kind = kind;
    return true;
  }

  void open() {
    lib = dlopen(kLibEgl, RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
      why_not = std::string(kLibEgl) + " not found (apt-get install libegl1 libegl-mesa0)";
      return;
    }
    if (!sym(&getProcAddress, "eglGetProcAddress") || !sym(&getError, "eglGetError") ||
        !sym(&queryString, "eglQueryString") || !sym(&initialize, "eglInitialize") ||
        !sym(&terminate, "eglTerminate") || !sym(&chooseConfig, "eglChooseConfig") || !sym(&bindApi, "eglBindAPI") ||
        !sym(&createContext, "eglCreateContext") || !sym(&destroyContext, "eglDestroyContext") ||
        !sym(&makeCurrent, "eglMakeCurrent") || !sym(&getCurrentContext, "eglGetCurrentContext")) {
      why_not = std::string(kLibEgl) + " lacks EGL 1.4 entry points";
      return;
    }
    const char* client = queryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(getProcAddress("eglGetPlatformDisplayEXT"));
    if (!getPlatformDisplay || !hasExtension(client, "EGL_EXT_platform_base")) {
      why_not = "no EGL_EXT_platform_base";
      return;
    }
    std::vector<std::string> reasons;
    std::string why;
    // Devices: GPUs first, software devices last.
    std::vector<EGLDeviceEXT> software;
    if (hasExtension(client, "EGL_EXT_platform_device") &&
        (hasExtension(client, "EGL_EXT_device_enumeration") || hasExtension(client, "EGL_EXT_device_base"))) {
      queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(getProcAddress("eglQueryDevicesEXT"));
      queryDeviceString = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(getProcAddress("eglQueryDeviceStringEXT"));
      EGLint n = 0;
      if (queryDevices && queryDeviceString && queryDevices(0, nullptr, &n) && n > 0) {
        std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(n));
        queryDevices(n, devices.data(), &n);
        for (EGLint i = 0; i < n; ++i) {
          if (hasExtension(queryDeviceString(devices[i], EGL_EXTENSIONS), "EGL_MESA_device_software")) {
            software.push_back(devices[i]);
            continue;
          }
          if (tryDisplay(getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr),
                         "EGL device " + std::to_string(i) + " (GPU)", &why)) {
            return;
          }
          reasons.push_back(why);
        }
      }
    }
    if (hasExtension(client, "EGL_MESA_platform_surfaceless")) {
      if (tryDisplay(getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr), "EGL surfaceless",
                     &why)) {
        return;
      }
      reasons.push_back(why);
    }
    for (EGLDeviceEXT dev : software) {
      if (tryDisplay(getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, dev, nullptr), "EGL device (software)", &why)) return;
      reasons.push_back(why);
    }
    why_not = reasons.empty() ? "no EGL device and no surfaceless platform" : reasons.front();
    for (std::size_t i = 1; i < reasons.size(); ++i) why_not += "; " + reasons[i];
  }

  bool usable() const { return display != EGL_NO_DISPLAY; }

  // After the first context: libEGL global (see the top of the file).
  void makeGlobal() {
    if (global) return;
    global = dlopen(kLibEgl, RTLD_NOW | RTLD_GLOBAL | RTLD_NOLOAD) != nullptr;
  }
};

std::mutex& eglMutex() {
  static std::mutex m;
  return m;
}

Egl& egl() {
  static Egl e;
  static std::once_flag once;
  std::call_once(once, [] { e.open(); });
  return e;
}

class EglContext final : public GlContext {
 public:
  explicit EglContext(Egl& e) : e_(e) {
    e_.bindApi(EGL_OPENGL_API);
    ctx_ = e_.createContext(e_.display, e_.config, EGL_NO_CONTEXT, nullptr);
    if (ctx_ == EGL_NO_CONTEXT) throw RenderError("render.backend: egl: eglCreateContext failed (" + e_.errorText() + ")");
    makeCurrent();
    using GetString = const unsigned char* (*)(unsigned);
    auto get = reinterpret_cast<GetString>(procAddress("glGetString"));
    const unsigned char* r = get ? get(0x1F01 /* GL_RENDERER */) : nullptr;
    device_ = std::string(r ? reinterpret_cast<const char*>(r) : "?") + " via " + e_.display_kind;
  }
  ~EglContext() override {
    if (e_.getCurrentContext() == ctx_) e_.makeCurrent(e_.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    e_.destroyContext(e_.display, ctx_);
  }
  Backend backend() const override { return Backend::kEgl; }
  void makeCurrent() override {
    if (e_.getCurrentContext() == ctx_) return;
    e_.bindApi(EGL_OPENGL_API);  // per thread
    if (!e_.makeCurrent(e_.display, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx_)) {
      throw RenderError("render.backend: egl: eglMakeCurrent failed (" + e_.errorText() + ")");
    }
  }
  void* procAddress(const char* name) const override { return reinterpret_cast<void*>(e_.getProcAddress(name)); }

 private:
  Egl& e_;
  EGLContext ctx_ = EGL_NO_CONTEXT;
};

}  // namespace

bool eglBuiltIn() { return true; }

bool probeEgl(std::string* why_not) {
  std::lock_guard<std::mutex> lock(eglMutex());
  Egl& e = egl();
  if (!e.usable() && why_not) *why_not = e.why_not;
  return e.usable();
}

std::unique_ptr<GlContext> makeEglContext(std::string* why_not) {
  std::lock_guard<std::mutex> lock(eglMutex());
  Egl& e = egl();
  if (!e.usable()) {
    if (why_not) *why_not = e.why_not;
    return nullptr;
  }
  e.makeGlobal();
  return std::make_unique<EglContext>(e);
}

}  // namespace rmpcatch::render::detail
