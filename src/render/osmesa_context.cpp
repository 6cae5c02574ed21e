// The OSMesa backend (llvmpipe, software): a compatibility-profile context
// bound to a tiny window-system buffer that nothing draws into (MuJoCo draws
// into its own off-screen framebuffer).
#include <GL/osmesa.h>

#include <cstdint>
#include <vector>

#include "gl_backends.hpp"
#include "rmpcatch/render/renderer.hpp"

namespace rmpcatch::render::detail {

namespace {

constexpr int kWindowSize = 16;

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext() {
    // Compatibility profile (NOTES: a core profile lacks what MuJoCo 2.2.2 needs).
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (!ctx_) throw RenderError("render: OSMesaCreateContextExt failed (is libOSMesa installed?)");
    window_.assign(static_cast<std::size_t>(4 * kWindowSize * kWindowSize), 0);
    makeCurrent();
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    device_ = std::string(renderer ? renderer : "?") + " via OSMesa";
  }
  ~OsmesaContext() override { OSMesaDestroyContext(ctx_); }
  Backend backend() const override { return Backend::kOsmesa; }
  void makeCurrent() override {
    if (OSMesaGetCurrentContext() == ctx_) return;
    if (!OSMesaMakeCurrent(ctx_, window_.data(), GL_UNSIGNED_BYTE, kWindowSize, kWindowSize)) {
      throw RenderError("render: OSMesaMakeCurrent failed");
    }
  }
  void* procAddress(const char* name) const override {
    return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
  }

 private:
  OSMesaContext ctx_ = nullptr;
  std::vector<std::uint8_t> window_;
};

}  // namespace

std::unique_ptr<GlContext> makeOsmesaContext() { return std::make_unique<OsmesaContext>(); }

}  // namespace rmpcatch::render::detail
