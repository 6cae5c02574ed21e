// render::SmallPicture (CatchEnv's image observation): its own small context,
// coarse tessellation, the CPU sky. Compared with the full renderer's picture
// of the same pose (skybox in GL, the scene's tessellation, 2S x 2S box-filtered).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>

#include "render_fixture.hpp"
#include "rmpcatch/render/detector.hpp"
#include "rmpcatch/render/small_picture.hpp"

using namespace rmpcatch;
using namespace rmpcatch::render;

namespace {

constexpr int kSide = 64;

// The full renderer's picture of the upward camera at 2S x 2S, box-filtered to S x S, top row first.
std::vector<std::uint8_t> reference(Renderer& r, const mjData* d, int cam, const RenderOptions& o) {
  Image img;
  const int n = 2 * kSide;
  r.render(d, fixedCamera(cam), n, n, o, &img);
  img.toTopDown();
  std::vector<std::uint8_t> out(3 * kSide * kSide);
  for (int row = 0; row < kSide; ++row) {
    for (int col = 0; col < kSide; ++col) {
      for (int q = 0; q < 3; ++q) {
        int sum = 0;
        for (int dy = 0; dy < 2; ++dy)
          for (int dx = 0; dx < 2; ++dx) sum += img.rgb[3 * ((2 * row + dy) * n + 2 * col + dx) + q];
        out[3 * (row * kSide + col) + q] = static_cast<std::uint8_t>((sum + 2) / 4);
      }
    }
  }
  return out;
}

RenderOptions skyOnly() {
  RenderOptions o = RenderOptions::full();
  o.geom_groups.fill(false);
  return o;
}

}  // namespace

TEST(SmallPicture, CpuSkyMatchesTheSkyboxMjrRenderDraws) {
  // Tilted poses up to 80 deg, so the sky's gradient runs across the picture in
  // every direction and several cube-map faces show.
  sim::World w(test::worldParams("flat"));
  Renderer& r = test::sharedRenderer(w.renderModel());
  SmallPictureParams p;
  p.size_px = kSide;
  SmallPicture small(p, Backend::kOsmesa);
  KinematicsMirror mirror;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int compared = 0, worst = 0, spread = 0;
  for (int i = 0; i < 12; ++i) {
    const double tilt = 1.4 * (0.5 + 0.5 * u(rng));
    const Quat q = Quat(Eigen::AngleAxisd(3.0 * u(rng), Vec3::UnitZ())) *
                   Quat(Eigen::AngleAxisd(tilt, Vec3(u(rng), u(rng), 0.0).normalized()));
    const Vec3 pos(0.0, 0.0, 30.0);
    test::setPose(w, pos, q, pos + Vec3(300.0, 0.0, 0.0));  // the target far out of view
    const mjData* d = mirror.update(w);
    const auto whole = reference(r, d, w.upCameraId(), RenderOptions::full());
    const auto sky = reference(r, d, w.upCameraId(), skyOnly());
    std::vector<std::uint8_t> got;
    small.draw(w.renderModel(), d, w.upCameraId(), &got);
    ASSERT_EQ(got.size(), sky.size());
    int lo = 255, hi = 0;
    for (std::size_t k = 0; k < sky.size(); k += 3) {
      // Pixels where the full scene is sky alone (no carrier part, no ground).
      if (!std::equal(whole.begin() + k, whole.begin() + k + 3, sky.begin() + k)) continue;
      // ... and the small picture's coarser carrier parts do not reach either.
      bool near_geom = false;
      for (int q = 0; q < 3; ++q) near_geom |= std::abs(got[k + q] - sky[k + q]) > 12;
      if (near_geom) continue;
      ++compared;
      for (int q = 0; q < 3; ++q) worst = std::max(worst, std::abs(got[k + q] - sky[k + q]));
      lo = std::min<int>(lo, sky[k + 2]), hi = std::max<int>(hi, sky[k + 2]);
    }
    spread = std::max(spread, hi - lo);
  }
  EXPECT_GT(compared, 12 * kSide * kSide / 2);  // most of the pictures are sky
  EXPECT_GE(spread, 20);                        // the gradient shows: a wrong face or axis would not match
  EXPECT_LE(worst, 2);                          // measured 1 (GL's filtering, 8-bit rounding)
}

TEST(SmallPicture, TheTargetShowsWhereTheFullRendererDrawsIt) {
  sim::World w(test::worldParams("flat"));
  Renderer& r = test::sharedRenderer(w.renderModel());
  KinematicsMirror mirror;
  for (bool sky : {true, false}) {
    SmallPictureParams p;
    p.size_px = kSide;
    p.sky = sky;
    SmallPicture small(p, Backend::kOsmesa);
    const Vec3 pos(0.0, 0.0, 10.0);
    test::setPose(w, pos, Quat::Identity(), pos + Vec3(0.6, -0.4, 4.0));
    const mjData* d = mirror.update(w);
    RenderOptions o = RenderOptions::full();
    o.skybox = sky;
    const auto full = reference(r, d, w.upCameraId(), o);
    std::vector<std::uint8_t> got, away;
    small.draw(w.renderModel(), d, w.upCameraId(), &got);
    test::setPose(w, pos, Quat::Identity(), pos + Vec3(300.0, 0.0, 0.0));
    const auto full_away = reference(r, mirror.update(w), w.upCameraId(), o);
    small.draw(w.renderModel(), mirror.update(w), w.upCameraId(), &away);
    // The target's pixels: where moving it away changes the picture.
    int ref_px = 0, got_px = 0, both = 0;
    long diff = 0;
    for (std::size_t k = 0; k < got.size(); k += 3) {
      bool a = false, b = false;
      for (int q = 0; q < 3; ++q) {
        a |= std::abs(full[k + q] - full_away[k + q]) > 20;
        b |= std::abs(got[k + q] - away[k + q]) > 20;
        diff += std::abs(got[k + q] - full[k + q]);
      }
      ref_px += a, got_px += b, both += a && b;
    }
    EXPECT_GE(ref_px, 4) << "sky " << sky;
    EXPECT_GE(both, 0.7 * std::max(ref_px, got_px)) << "sky " << sky << ": " << ref_px << " vs " << got_px;
    // Mean |difference| per channel (measured 0.15 with the sky, 0.00 without).
    EXPECT_LT(static_cast<double>(diff) / static_cast<double>(got.size()), 1.0) << "sky " << sky;
    if (!sky) {
      // Black where nothing was drawn: a corner is sky in the full renderer's picture.
      EXPECT_EQ(got[0] + got[1] + got[2], 0);
    }
  }
}

TEST(SmallPicture, BadParametersAreClearErrors) {
  SmallPictureParams p;
  p.size_px = 4;
  EXPECT_THROW(SmallPicture(p, Backend::kOsmesa), RenderError);
  p.size_px = 64;
  p.supersample = 0;
  EXPECT_THROW(SmallPicture(p, Backend::kOsmesa), RenderError);
  p.supersample = 2;
  p.slices = 2;
  EXPECT_THROW(SmallPicture(p, Backend::kOsmesa), RenderError);
  p.slices = 8;
  SmallPicture ok(p, Backend::kOsmesa);
  sim::World w(test::worldParams("flat"));
  KinematicsMirror mirror;
  std::vector<std::uint8_t> rgb;
  EXPECT_THROW(ok.draw(w.renderModel(), mirror.update(w), w.renderModel()->ncam, &rgb), RenderError);
}
