#include <gtest/gtest.h>

#include <cmath>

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

// The flight loop makes its renderer from World::model(), the physics model: the
// render model keeps that GL context (same textures, planes and height fields).
TEST(Renderer, AContextMadeForThePhysicsModelServesTheRenderModel) {
  sim::World m(test::worldParams("mountain"));
  Renderer& r = test::sharedRenderer(m.model());
  EXPECT_TRUE(r.bind(m.renderModel()));
  sim::World f(test::worldParams());
  r.bind(f.model());
  EXPECT_TRUE(r.bind(f.renderModel()));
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
