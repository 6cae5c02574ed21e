#pragma once
// A small, cheap full-scene picture of one camera (CatchEnv's image
// observation): its own GL context and mjrContext made from a copy of the
// render model with an off-screen buffer of the picture's size and coarse
// tessellation, the camera drawn at 2S x 2S and box-filtered (geoms outside
// the view left out: RenderOptions::cull), and the sky painted on the CPU from the model's
// skybox texture where nothing was drawn (the picture's alpha) instead of
// texture-sampling the skybox over every pixel in GL. Pictures of the detector,
// the videos and render() do not go through it (their frames are unchanged).
#include <mujoco/mujoco.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "rmpcatch/render/renderer.hpp"

namespace rmpcatch::render {

struct SmallPictureParams {
  int size_px = 64;    ///< the picture's side, in [8, 256]
  bool sky = true;     ///< the CPU sky (false: black where nothing was drawn)
  /// Drawn at (size · supersample)² and box-filtered down (1: drawn directly), in [1, 4].
  int supersample = 2;
  /// Tessellation of the picture's mjrContext (<visual><quality>): spheres,
  /// capsules and cylinders with `slices` around and `stacks` along, boxes and
  /// planes with `quads` per side; the scene's own is 28/16/4.
  int slices = 8;
  int stacks = 4;
  int quads = 1;
};

/// A model's skybox texture (the first mjTEXTURE_SKYBOX) looked up on the CPU
/// as mjr_render's skybox does on the GPU: direction d (world) → cube-map
/// coordinates (d.x, d.z, -d.y), GL's face selection, bilinear within a face.
class SkyLookup {
 public:
  explicit SkyLookup(const mjModel* m);
  bool valid() const { return face_ > 0; }
  /// The sky's colour (0..255 per channel, not rounded) in world direction d.
  void colour(const double d[3], float out[3]) const;

 private:
  std::vector<std::uint8_t> rgb_;  // 6 faces of face_ x face_ RGB, GL's +X, -X, +Y, -Y, +Z, -Z order
  int face_ = 0;
};

class SmallPicture {
 public:
  /// The context is made at the first draw() (and again when the model changes).
  SmallPicture(const SmallPictureParams& params, Backend backend);
  ~SmallPicture();
  SmallPicture(const SmallPicture&) = delete;
  SmallPicture& operator=(const SmallPicture&) = delete;

  /// Draws camera `camera_id` of (m, d) (d: data of m) into `rgb`, size² · 3
  /// bytes, top row first. RenderError when the picture cannot be drawn.
  void draw(const mjModel* m, const mjData* d, int camera_id, std::vector<std::uint8_t>* rgb);
  /// Forget the model copy: the next draw() copies the model again (after the
  /// caller may have replaced the model at the same address).
  void invalidate() { source_ = nullptr; }
  const SmallPictureParams& params() const { return params_; }
  /// The renderer (made at the first draw(); null before).
  Renderer* renderer() { return renderer_.get(); }
  /// How many pictures were drawn.
  long pictures() const { return pictures_; }

 private:
  void prepare(const mjModel* m);
  /// Adds the sky behind each pixel of `rgb` with its weight (sky_weight_).
  void paintSky(std::vector<std::uint8_t>* rgb);
  SmallPictureParams params_;
  Backend backend_;
  const mjModel* source_ = nullptr;
  mjModel* copy_ = nullptr;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<SkyLookup> sky_;
  std::vector<std::uint8_t> rgba_;
  std::vector<float> alpha_weight_;
  std::vector<int> nodes_, node_index_;  // the CPU sky's grid (pixel centres along a side)
  std::vector<float> node_frac_, sky_grid_, sky_weight_;  // 256 entries: how much sky shows through a pixel of that alpha
  long pictures_ = 0;
};

}  // namespace rmpcatch::render
