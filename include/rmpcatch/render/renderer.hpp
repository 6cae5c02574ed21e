#pragma once
// Off-screen MuJoCo rendering, headless: no display, no environment variables,
// in a GL context of render.backend (gl_context.hpp: OSMesa or surfaceless EGL).
// One Renderer per thread; it owns its GL context, the mjrContext and an mjvScene. Making one costs 0.2–0.5 s (mjr_makeContext),
// so keep it across flights and re-bind it to each new model with bind().
#include <mujoco/mujoco.h>

#include <array>
#include <functional>
#include <cstdint>
#include <memory>
#include <string>
#include <stdexcept>
#include <vector>

#include "rmpcatch/perception/blob_detector.hpp"
#include "rmpcatch/render/gl_context.hpp"

namespace rmpcatch::render {

/// Rendering failed or was asked for something the context cannot do. One line.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Packed RGB8 frame as read back from OpenGL (bottom_up = true) or flipped.
struct Image {
  int width = 0;
  int height = 0;
  bool bottom_up = true;
  std::vector<std::uint8_t> rgb;
  perception::ImageView view() const { return {rgb.data(), width, height, bottom_up}; }
  /// Reorders the rows top row first (no-op if already).
  void toTopDown();
};

/// Metric depth along the optical axis (m), same row order as the Image.
struct DepthImage {
  int width = 0;
  int height = 0;
  bool bottom_up = true;
  std::vector<float> z_m;
};

/// What is drawn. Geom groups follow models/: 0 terrain, 1 carrier, 2 target.
struct RenderOptions {
  std::array<bool, mjNGROUP> geom_groups{{true, true, true, false, false, false}};
  bool sites = false;        ///< site groups (rotor sites) are never wanted in a picture
  bool skybox = true;
  bool shadows = false;      ///< NOTES: shadows dominate llvmpipe cost
  bool reflections = false;
  /// Leave out the model geoms that cannot reach the picture (bounding sphere
  /// outside the view frustum; a plane that misses it): the same pixels bit for
  /// bit (none of their fragments would land; tested), less vertex work, which
  /// is most of a small full-scene picture's cost on llvmpipe. Ignored with
  /// shadows or reflections (an off-screen geom can show through them).
  bool cull = false;
  /// Called after mjv_updateScene, before drawing: adds decoration geoms (trails).
  std::function<void(mjvScene*)> decorate;
  /// Everything visible (the chase view / camera video).
  static RenderOptions full() { return {}; }
  /// Only the target group, no sky: the detector's picture when nothing can occlude.
  static RenderOptions targetOnly();
};

/// A sub-rectangle of a w x h image, top-left origin, in whole pixels.
struct Roi {
  int col0 = 0;
  int row0 = 0;
  int width = 0;
  int height = 0;
};

/// Wall time of render()'s stages, summed over the calls made while `enabled`.
/// Enabled, render() waits for the drawing to finish (glFinish) before reading
/// back, so that each stage is timed alone (llvmpipe draws on the flush);
/// for measurements only (bench/bench_render.cpp), off in flights.
struct RenderProfile {
  bool enabled = false;
  long frames = 0;
  double scene_s = 0.0;     ///< mjv_updateScene (+ window frustum)
  double draw_s = 0.0;      ///< mjr_render + glFinish (clear, rasterisation)
  double readback_s = 0.0;  ///< read-back (and, for windows, colour expansion)
  long fast_frames = 0;     ///< windows drawn into the small one-channel buffer
  long pixels = 0;          ///< pixels read back
  long culled_geoms = 0;    ///< geoms left out by RenderOptions::cull
};

mjvCamera fixedCamera(int camera_id);
mjvCamera trackingCamera(int body_id, double distance_m, double azimuth_deg, double elevation_deg);

class Renderer {
 public:
  /// Creates the GL context for `m`; the off-screen buffer is m's
  /// <visual><global offwidth offheight> (sim::WorldParams::offscreen_*_px),
  /// in a context of `backend` (makeGlContext: RenderError naming render.backend
  /// when it cannot be had).
  /// Textures (sky box, checkers) are uploaded at the first render that draws
  /// one (a textured geom, the sky box), not with the context: the detector's
  /// target-only pictures never do, and llvmpipe JIT-compiles shaders for their
  /// mipmaps (~0.15 s of a worker's first renderer). The pixels are the same
  /// either way (tested); TextureUpload::kAtOnce uploads them with the context.
  enum class TextureUpload { kOnFirstUse, kAtOnce };
  explicit Renderer(const mjModel* m, Backend backend = Backend::kOsmesa,
                    TextureUpload textures = TextureUpload::kOnFirstUse);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Points the renderer at another model (e.g. the next flight's World). When it
  /// has the same meshes and textures and fits the existing buffer, the GL context
  /// is kept and only height fields are re-uploaded (cheap); otherwise the
  /// mjrContext is made again (0.2–0.5 s). Returns true when the context was kept.
  bool bind(const mjModel* m);
  const mjModel* model() const { return m_; }
  int maxWidth() const { return con_.offWidth; }
  int maxHeight() const { return con_.offHeight; }
  /// The backend drawing (kOsmesa or kEgl) and its GL_RENDERER (GlContext::device).
  Backend backend() const { return gl_->backend(); }
  const std::string& device() const { return gl_->device(); }

  /// Renders `camera` of (m, d) at w x h and reads RGB and/or depth back; with
  /// `roi`, only that window of the w x h image, whose pixels are bit for bit
  /// the same crop of the full render (same viewport and projection; a target-only
  /// picture in one exact emissive colour is drawn into a small one-channel buffer,
  /// anything else is drawn whole and only the window read back). Output images
  /// are resized as needed and stay bottom-up.
  void render(const mjData* d, const mjvCamera& camera, int width, int height, const RenderOptions& options,
              Image* rgb, DepthImage* depth = nullptr, const Roi* roi = nullptr);

  /// Renders `camera` of (m, d) at w x h and reads RGBA back (bottom-up rows,
  /// 4 bytes a pixel): alpha 0 where nothing was drawn (mjr_render clears to
  /// 0, 0, 0, 0), 255 over opaque geoms. Needs a context without multisampling
  /// (<quality offsamples="0">; RenderError otherwise). SmallPicture's read.
  void renderRgba(const mjData* d, const mjvCamera& camera, int width, int height, const RenderOptions& options,
                  std::vector<std::uint8_t>* rgba);
  /// The scene of the last render (its cameras: the view's frustum).
  const mjvScene& scene() const { return scn_; }

  /// Reads depth (metric) of a sub-rectangle of the last render (bottom-up rows,
  /// rect in GL coordinates: left, bottom, width, height).
  void readDepth(int left, int bottom, int width, int height, DepthImage* depth);

  /// After changing a height field's data of the bound model.
  void uploadHeightFields();

  RenderProfile& profile() { return profile_; }
  /// Whether the model's textures are in the GL context yet (TextureUpload).
  bool texturesUploaded() const { return textures_uploaded_; }
  /// Whether the last render() took the small-buffer window path.
  bool lastWindowWasFast() const { return last_fast_; }
  /// How many geoms RenderOptions::cull left out of the last render().
  int lastCulledGeoms() const { return last_culled_; }

 private:
  /// depth_raw_ (window depth of a width x height read) → metres into `depth`.
  void toMetricDepth(int width, int height, DepthImage* depth) const;
  // render()'s steps.
  void checkRenderArgs(int width, int height, const Roi* roi) const;
  void updateScene(const mjData* d, const mjvCamera& camera, int width, int height, const RenderOptions& options);
  void drawWindowFast(int width, int height, int gl_left, int gl_bottom, int vw, int vh,
                      const std::array<std::uint8_t, 3>& flat, Image* rgb, double* drawn_s);
  void drawAndRead(int width, int height, int gl_left, int gl_bottom, int vw, int vh, Image* rgb, DepthImage* depth,
                   double* drawn_s);
  /// Reads a rectangle of framebuffer `fbo`'s colour attachment as `format`
  /// bytes, tightly packed, into `out`, then re-binds MuJoCo's buffer.
  void readColour(unsigned fbo, int left, int bottom, int width, int height, unsigned format, void* out);
  /// glFinish, then the time (profiling: the drawing is done).
  static double finishForProfile();
  void makeCurrent();
  void makeGlContext();
  void freeGlContext();
  /// Uploads the model's textures if the scene about to be drawn uses one.
  void uploadTexturesIfDrawn();
  void uploadTextures();
  std::uint64_t assetHash(const mjModel* m) const;

  struct WindowBuffer {
    int width = 0, height = 0;
    unsigned fbo = 0, colour = 0;  // GLuint
  };
  /// A one-channel framebuffer at least width x height (made on first use).
  WindowBuffer& windowBuffer(int width, int height);
  void freeWindowBuffers();

  std::unique_ptr<GlContext> gl_;
  struct GlFunctions;  // the renderer's own GL calls, from gl_->procAddress
  std::unique_ptr<GlFunctions> fn_;
  const mjModel* m_ = nullptr;
  std::uint64_t asset_hash_ = 0;
  mjrContext con_;
  mjvScene scn_;
  bool scene_made_ = false;
  TextureUpload texture_upload_ = TextureUpload::kOnFirstUse;
  bool textures_uploaded_ = false;
  std::vector<float> depth_raw_;
  RenderProfile profile_;
  std::vector<WindowBuffer> window_fbos_;
  std::vector<std::uint8_t> red_;
  bool last_fast_ = false;
  int last_culled_ = 0;
};

}  // namespace rmpcatch::render
