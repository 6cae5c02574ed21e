#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "render_fixture.hpp"
#include "rmpcatch/render/detector.hpp"

using namespace rmpcatch;
using namespace rmpcatch::render;

TEST(Renderer, MetricDepthOfTheTargetStraightAbove) {
  sim::World w(test::worldParams());
  Renderer& r = test::sharedRenderer(w.renderModel());
  test::setPose(w, Vec3(0, 0, 10), Quat::Identity(), Vec3(0, 0, 15));
  Image rgb;
  DepthImage depth;
  KinematicsMirror mirror;
  r.render(mirror.update(w), fixedCamera(w.upCameraId()), 640, 480, RenderOptions::targetOnly(), &rgb, &depth);
  // The centre pixel sees the bottom of the hull box, 25 mm below the target origin.
  const float z = depth.z_m[static_cast<std::size_t>(240 * 640 + 320)];
  EXPECT_NEAR(z, 5.0 - 0.025, 0.01);
  const std::uint8_t* c = &rgb.rgb[static_cast<std::size_t>(3 * (240 * 640 + 320))];
  EXPECT_EQ(c[0], 255);
  EXPECT_EQ(c[1], 0);
  EXPECT_EQ(c[2], 255);
}

TEST(Renderer, RegionOfInterestEqualsTheSameCropOfTheFullFrame) {
  sim::World w(test::worldParams());
  Renderer& r = test::sharedRenderer(w.renderModel());
  test::setPose(w, Vec3(0, 0, 10), Quat(Eigen::AngleAxisd(0.4, Vec3::UnitZ())), Vec3(1.0, 0.6, 14));
  Image full, part;
  KinematicsMirror mirror;
  const mjData* d = mirror.update(w);
  r.render(d, fixedCamera(w.upCameraId()), 640, 480, RenderOptions::full(), &full);
  full.toTopDown();
  const Roi roi{300, 170, 96, 64};
  r.render(d, fixedCamera(w.upCameraId()), 640, 480, RenderOptions::full(), &part, nullptr, &roi);
  part.toTopDown();
  int differing = 0;
  for (int y = 0; y < roi.height; ++y)
    for (int x = 0; x < roi.width; ++x)
      for (int k = 0; k < 3; ++k)
        differing += part.rgb[static_cast<std::size_t>(3 * (y * roi.width + x) + k)] !=
                     full.rgb[static_cast<std::size_t>(3 * ((y + roi.row0) * 640 + x + roi.col0) + k)];
  EXPECT_EQ(differing, 0);
}

// Pixels of `part` (a window render) that differ from the same crop of `full`
// (both bottom-up as read back).
int windowPixelsDiffering(const Image& full, const Image& part, const Roi& roi) {
  int differing = 0;
  for (int y = 0; y < roi.height; ++y) {
    const int fy = full.height - roi.row0 - roi.height + y;  // bottom-up rows
    for (int x = 0; x < roi.width; ++x) {
      const std::uint8_t* a = &part.rgb[static_cast<std::size_t>(3 * (y * roi.width + x))];
      const std::uint8_t* b = &full.rgb[static_cast<std::size_t>(3 * (fy * full.width + x + roi.col0))];
      differing += (a[0] != b[0] || a[1] != b[1] || a[2] != b[2]) ? 1 : 0;
    }
  }
  return differing;
}

// The detector's window renders (target only, one emissive colour: the small
// one-channel buffer) equal the full frame's crop bit for bit, over random
// attitudes, distances and windows anywhere in the nominal 2048x1536 image. The
// former window (a shifted projection) differed by a pixel in ~1 % of such windows.
TEST(Renderer, TargetWindowsAreBitIdenticalToTheFullFrameCrop) {
  sim::World w(test::worldParams());
  Renderer& r = test::sharedRenderer(w.renderModel());
  KinematicsMirror mirror;
  perception::BlobDetector blobs;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int W = 2048, H = 1536;
  Image full, part;
  int windows = 0, fast = 0, differing_windows = 0, lit = 0;
  for (int i = 0; i < 60; ++i) {
    const double dz = 2.0 + 12.0 * (0.5 + 0.5 * u(rng));
    const Vec3 t(u(rng) * 0.5 * dz, u(rng) * 0.4 * dz, 10.0 + dz);
    const Quat q = Quat(Eigen::AngleAxisd(3.0 * u(rng), Vec3::UnitZ())) *
                   Quat(Eigen::AngleAxisd(0.3 * u(rng), Vec3(u(rng), u(rng), 0.0).normalized()));
    test::setPose(w, Vec3(0, 0, 10), q, t);
    const mjData* d = mirror.update(w);
    r.render(d, fixedCamera(w.upCameraId()), W, H, RenderOptions::targetOnly(), &full);
    const perception::Blob& b = blobs.find(full.view());
    if (!b.found) continue;
    for (int k = 0; k < 3; ++k) {
      // Around the blob, somewhat off-centre, and clipped to the image.
      const int span = std::max(b.col_max - b.col_min + 1, b.row_max - b.row_min + 1);
      Roi roi;
      roi.width = std::min(W, span + 8 + static_cast<int>(60 * (0.5 + 0.5 * u(rng))));
      roi.height = std::min(H, span + 8 + static_cast<int>(60 * (0.5 + 0.5 * u(rng))));
      roi.col0 = std::clamp(static_cast<int>(b.centroid_col - 0.5 * roi.width + 4 * u(rng)), 0, W - roi.width);
      roi.row0 = std::clamp(static_cast<int>(b.centroid_row - 0.5 * roi.height + 4 * u(rng)), 0, H - roi.height);
      r.render(d, fixedCamera(w.upCameraId()), W, H, RenderOptions::targetOnly(), &part, nullptr, &roi);
      ++windows;
      fast += r.lastWindowWasFast() ? 1 : 0;
      const int n = windowPixelsDiffering(full, part, roi);
      differing_windows += n > 0 ? 1 : 0;
      for (std::size_t p = 0; p < part.rgb.size(); p += 3) lit += part.rgb[p] != 0 ? 1 : 0;
    }
  }
  EXPECT_GE(windows, 120);
  EXPECT_EQ(fast, windows);  // all took the one-channel buffer
  EXPECT_GT(lit, 0);
  EXPECT_EQ(differing_windows, 0);
}

// Anything but a flat emissive picture (here the full scene with ground and sky)
// is drawn whole and only the window read back: the same pixels again.
TEST(Renderer, FullSceneWindowsTakeTheFullBufferAndAreIdenticalToo) {
  sim::World w(test::worldParams());
  Renderer& r = test::sharedRenderer(w.renderModel());
  KinematicsMirror mirror;
  test::setPose(w, Vec3(0, 0, 10), Quat(Eigen::AngleAxisd(0.5, Vec3::UnitX())), Vec3(1.0, 2.0, 14));
  const mjData* d = mirror.update(w);
  Image full, part;
  r.render(d, fixedCamera(w.upCameraId()), 2048, 1536, RenderOptions::full(), &full);
  const Roi roi{1500, 1100, 300, 200};
  r.render(d, fixedCamera(w.upCameraId()), 2048, 1536, RenderOptions::full(), &part, nullptr, &roi);
  EXPECT_FALSE(r.lastWindowWasFast());
  EXPECT_EQ(windowPixelsDiffering(full, part, roi), 0);
}

TEST(Renderer, RebindKeepsContextForTheSameSceneAndRemakesItOtherwise) {
  sim::World a(test::worldParams());
  Renderer& r = test::sharedRenderer(a.renderModel());
  sim::World b(test::worldParams());
  EXPECT_TRUE(r.bind(b.renderModel()));
  sim::World m(test::worldParams("mountain"));
  EXPECT_FALSE(r.bind(m.renderModel()));
  // Still renders correctly after re-binding.
  RenderedDetector det(r, RenderedDetectorParams{});
  test::setPose(b, Vec3(0, 0, 10), Quat::Identity(), Vec3(0.5, 0.5, 16));
  const Detection d = det.detect(b, 0.0);
  EXPECT_TRUE(d.valid);
  EXPECT_NEAR(d.u_px, 1140.0 * 0.5 / 6.0, 1.0);
  EXPECT_NEAR(d.d_m, std::sqrt(36.5), 0.3);
}

// The physics model carries no textures (sim/mjcf_text.hpp removeTextures), so a
// renderer made from it needs a context of its own for the render model; the
// flight and CatchEnv make theirs from World::renderModel() (flight/resources.cpp),
// and a renderer keeps its context from one scene's render model to another's
// with the same textures, planes and height fields.
TEST(Renderer, APhysicsModelsContextDoesNotServeTheRenderModelButRenderModelsShareOne) {
  sim::World m(test::worldParams("mountain"));
  Renderer& r = test::sharedRenderer(m.model());
  EXPECT_FALSE(r.bind(m.renderModel()));
  sim::World m2(test::worldParams("mountain"));
  EXPECT_TRUE(r.bind(m2.renderModel()));
  sim::World f(test::worldParams());
  r.bind(f.model());
  EXPECT_FALSE(r.bind(f.renderModel()));
}

TEST(Renderer, TooLargeAFrameIsAClearError) {
  sim::World w(test::worldParams());
  Renderer& r = test::sharedRenderer(w.renderModel());
  Image img;
  KinematicsMirror mirror;
  EXPECT_THROW(r.render(mirror.update(w), fixedCamera(w.upCameraId()), 4096, 3072, RenderOptions::full(), &img), RenderError);
}

TEST(RenderedDetector, FovyMismatchIsAClearError) {
  sim::WorldParams p = test::worldParams();
  p.camera_fovy_deg = 60.0;
  sim::World w(p);
  RenderedDetector det(test::sharedRenderer(w.renderModel()), RenderedDetectorParams{});
  EXPECT_THROW(det.detect(w, 0.0), RenderError);
}

// RenderOptions::cull leaves out the geoms that cannot reach the picture: the
// same RGB and depth bit for bit, over random attitudes (up to ~80° of tilt, so
// that the ground or the mountain comes into the upward camera's view in some),
// picture sizes and the chase camera, in the flat and the mountain scene.
TEST(Renderer, CulledPicturesAreBitIdenticalToTheWholeScene) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int pictures = 0, culled_some = 0, terrain_in_view = 0, differing = 0;
  for (const char* scene : {"flat", "mountain"}) {
    sim::World w(test::worldParams(scene));
    Renderer& r = test::sharedRenderer(w.renderModel());
    KinematicsMirror mirror;
    Image a, b;
    DepthImage da, db;
    for (int i = 0; i < 24; ++i) {
      const double tilt = 1.4 * (0.5 + 0.5 * u(rng));
      const Quat q = Quat(Eigen::AngleAxisd(3.0 * u(rng), Vec3::UnitZ())) *
                     Quat(Eigen::AngleAxisd(tilt, Vec3(u(rng), u(rng), 0.0).normalized()));
      const Vec3 p(20.0 * u(rng), 20.0 * u(rng), 3.0 + 10.0 * (0.5 + 0.5 * u(rng)));
      test::setPose(w, p, q, p + Vec3(2.0 * u(rng), 2.0 * u(rng), 3.0 + 4.0 * (0.5 + 0.5 * u(rng))));
      const mjData* d = mirror.update(w);
      const bool chase = i % 4 == 3;
      const mjvCamera cam = chase ? trackingCamera(w.carrierBodyId(), 4.0, 360.0 * u(rng), -20.0 + 10.0 * u(rng))
                                  : fixedCamera(w.upCameraId());
      const int width = i % 2 ? 128 : 320, height = i % 2 ? 128 : 240;
      RenderOptions whole = RenderOptions::full(), cull = RenderOptions::full();
      cull.cull = true;
      const bool with_depth = i % 3 == 0;
      r.render(d, cam, width, height, whole, &a, with_depth ? &da : nullptr);
      r.render(d, cam, width, height, cull, &b, with_depth ? &db : nullptr);
      ++pictures;
      culled_some += r.lastCulledGeoms() > 0 ? 1 : 0;
      differing += a.rgb != b.rgb ? 1 : 0;
      if (with_depth) differing += da.z_m != db.z_m ? 1 : 0;
      // Pictures where the terrain shows (hiding group 0 changes them): the
      // culled render had to keep it.
      RenderOptions no_terrain = whole;
      no_terrain.geom_groups[0] = false;
      Image c;
      r.render(d, cam, width, height, no_terrain, &c);
      terrain_in_view += c.rgb != a.rgb ? 1 : 0;
    }
  }
  EXPECT_EQ(pictures, 48);
  EXPECT_GE(culled_some, 40);
  EXPECT_GE(terrain_in_view, 8);
  EXPECT_EQ(differing, 0);
}

TEST(Renderer, CullIsIgnoredWithShadowsOrReflections) {
  sim::World w(test::worldParams());
  Renderer& r = test::sharedRenderer(w.renderModel());
  KinematicsMirror mirror;
  test::setPose(w, Vec3(0, 0, 10), Quat::Identity(), Vec3(0, 0, 15));
  const mjData* d = mirror.update(w);
  RenderOptions o = RenderOptions::full();
  o.cull = true;
  Image img;
  r.render(d, fixedCamera(w.upCameraId()), 128, 128, o, &img);
  EXPECT_GT(r.lastCulledGeoms(), 0);
  o.reflections = true;
  r.render(d, fixedCamera(w.upCameraId()), 128, 128, o, &img);
  EXPECT_EQ(r.lastCulledGeoms(), 0);
}

// Textures are uploaded at the first picture that draws one: the detector's
// target-only pictures leave them out, and every picture, before and after the
// upload, equals a renderer's that uploaded them with its context, bit for bit
// (the sky box, the textured ground, depth, and target-only windows).
TEST(Renderer, TexturesUploadedOnFirstUseGiveTheSamePixelsAsAtOnce) {
  for (const char* scene : {"flat", "mountain"}) {
    sim::World w(test::worldParams(scene));
    Renderer lazy(w.renderModel());
    Renderer eager(w.renderModel(), Backend::kOsmesa, Renderer::TextureUpload::kAtOnce);
    EXPECT_FALSE(lazy.texturesUploaded());
    EXPECT_TRUE(eager.texturesUploaded());
    KinematicsMirror mirror;
    test::setPose(w, Vec3(0, 0, 10), Quat(Eigen::AngleAxisd(1.1, Vec3::UnitX())), Vec3(1.0, 2.0, 14));
    const mjData* d = mirror.update(w);
    const Roi roi{900, 500, 300, 200};
    int pictures = 0, differing = 0;
    auto both = [&](const mjvCamera& cam, const RenderOptions& o, const Roi* window, bool with_depth) {
      Image a, b;
      DepthImage da, db;
      lazy.render(d, cam, 2048, 1536, o, &a, with_depth ? &da : nullptr, window);
      eager.render(d, cam, 2048, 1536, o, &b, with_depth ? &db : nullptr, window);
      ++pictures;
      differing += a.rgb != b.rgb || a.width != b.width ? 1 : 0;
      if (with_depth) differing += da.z_m != db.z_m ? 1 : 0;
    };
    const mjvCamera up = fixedCamera(w.upCameraId());
    both(up, RenderOptions::targetOnly(), nullptr, true);
    both(up, RenderOptions::targetOnly(), &roi, false);
    EXPECT_FALSE(lazy.texturesUploaded()) << scene;
    RenderOptions no_sky = RenderOptions::full();
    no_sky.skybox = false;  // the textured ground alone (tilted 63°: it is in view)
    both(up, no_sky, nullptr, true);
    EXPECT_TRUE(lazy.texturesUploaded()) << scene;
    both(up, RenderOptions::full(), nullptr, false);
    both(trackingCamera(w.carrierBodyId(), 4.0, 30.0, -20.0), RenderOptions::full(), nullptr, true);
    both(up, RenderOptions::targetOnly(), &roi, false);
    EXPECT_EQ(pictures, 6);
    EXPECT_EQ(differing, 0) << scene;
  }
}

// The sky box alone (no textured geom in view) uploads them too.
TEST(Renderer, TheSkyBoxAloneUploadsTheTextures) {
  sim::World w(test::worldParams());
  Renderer lazy(w.renderModel());
  Renderer eager(w.renderModel(), Backend::kOsmesa, Renderer::TextureUpload::kAtOnce);
  KinematicsMirror mirror;
  test::setPose(w, Vec3(0, 0, 10), Quat::Identity(), Vec3(0, 0, 15));
  const mjData* d = mirror.update(w);
  RenderOptions sky = RenderOptions::targetOnly();
  sky.skybox = true;
  Image a, b;
  lazy.render(d, fixedCamera(w.upCameraId()), 640, 480, sky, &a);
  eager.render(d, fixedCamera(w.upCameraId()), 640, 480, sky, &b);
  EXPECT_TRUE(lazy.texturesUploaded());
  EXPECT_EQ(a.rgb, b.rgb);
  Image none;
  lazy.render(d, fixedCamera(w.upCameraId()), 640, 480, RenderOptions::targetOnly(), &none);
  EXPECT_NE(a.rgb, none.rgb);  // the sky is in the picture
}
