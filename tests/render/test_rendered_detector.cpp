#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "rmpcatch/common/rng.hpp"
#include "rmpcatch/render/detector.hpp"
#include "rmpcatch/sim/compiled_scene.hpp"
#include "render_fixture.hpp"

using namespace rmpcatch;
using namespace rmpcatch::render;

namespace {

struct Pose {
  Quat q;
  Vec3 target;
  double d_m;
};

// Tilt up to 25° in a random direction, yaw in [-180°, 180°), target at 3–25 m
// somewhere in the inner 90 % of the nominal image.
std::vector<Pose> randomPoses(int n, std::uint64_t seed, const Vec3& carrier) {
  Rng rng(seed);
  const CameraModel cam(CameraIntrinsics{});
  std::vector<Pose> out;
  for (int i = 0; i < n; ++i) {
    const double tilt = rng.uniform(0.0, 25.0) * M_PI / 180.0;
    const double dir = rng.uniform(-M_PI, M_PI);
    const double yaw = rng.uniform(-M_PI, M_PI);
    const Quat q = Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ())) *
                   Quat(Eigen::AngleAxisd(tilt, Vec3(std::cos(dir), std::sin(dir), 0.0)));
    const double d = 3.0 + 22.0 * i / (n - 1);
    const Eigen::Vector2d uv(rng.uniform(-0.45, 0.45) * cam.width(), rng.uniform(-0.45, 0.45) * cam.height());
    const Vec3 p_cam = cam.backProjectDistance(uv, d);
    out.push_back({q, carrier + q * p_cam, d});
  }
  return out;
}

}  // namespace

// Issue 4: rendered vs analytic, noise off, >= 20 poses (tilt <= 25°, yaw <= 180°,
// 3–25 m): |Δu|, |Δv| <= 1 px at 2048x1536; distance within 5 % up to 15 m.
TEST(RenderedDetector, MatchesAnalyticWithinOnePixelAtNominalResolution) {
  sim::World w(test::worldParams());
  Renderer& r = test::sharedRenderer(w.renderModel());
  RenderedDetector rendered(r, RenderedDetectorParams{});
  AnalyticWorldDetector analytic(CameraIntrinsics{}, {});
  const Vec3 carrier(0.0, 0.0, 10.0);
  double max_du = 0, max_dv = 0, max_rel_d = 0;
  for (const Pose& p : randomPoses(24, 2024, carrier)) {
    test::setPose(w, carrier, p.q, p.target);
    const Detection a = analytic.detect(w, 0.0);
    const Detection b = rendered.detect(w, 0.0);
    ASSERT_TRUE(a.valid);
    ASSERT_TRUE(b.valid) << "at " << p.d_m << " m";
    const double du = b.u_px - a.u_px, dv = b.v_px - a.v_px, rel = (b.d_m - a.d_m) / a.d_m;
    std::printf("  d %5.1f m  u %7.1f v %7.1f  du %+6.3f dv %+6.3f  dd %+6.2f %%\n", a.d_m, a.u_px, a.v_px, du, dv,
                100 * rel);
    EXPECT_LE(std::fabs(du), 1.0) << "d " << a.d_m << " u " << a.u_px << " v " << a.v_px;
    EXPECT_LE(std::fabs(dv), 1.0) << "d " << a.d_m << " u " << a.u_px << " v " << a.v_px;
    if (a.d_m <= 15.0) {
      EXPECT_LE(std::fabs(rel), 0.05) << "d " << a.d_m;
    }
    max_du = std::max(max_du, std::fabs(du));
    max_dv = std::max(max_dv, std::fabs(dv));
    if (a.d_m <= 15.0) max_rel_d = std::max(max_rel_d, std::fabs(rel));
  }
  const auto& s = rendered.shape();
  std::printf("shape: polar %.4g m^4, area %.4g m^2, centroid height %.4f m, oblique gain %.3f\n",
              s.polar_moment_m4, s.area_m2, s.centroid_height_m, s.oblique_moment_gain);
  std::printf("max |du| %.3f px, max |dv| %.3f px, max |dd|/d (<= 15 m) %.2f %%\n", max_du, max_dv, 100 * max_rel_d);
}

namespace {

Quat pitch(double rad) { return Quat(Eigen::AngleAxisd(rad, Vec3::UnitY())); }

}  // namespace

TEST(RenderedDetector, OutOfImageIsInvalid) {
  sim::World w(test::worldParams());
  RenderedDetector rendered(test::sharedRenderer(w.renderModel()), RenderedDetectorParams{});
  AnalyticWorldDetector analytic(CameraIntrinsics{}, {});
  // u = 1140 * 8 / 5 = 1824 px: well outside the 2048 px wide image.
  test::setPose(w, Vec3(0, 0, 10), Quat::Identity(), Vec3(8, 0, 15));
  EXPECT_FALSE(analytic.detect(w, 0).valid);
  EXPECT_FALSE(rendered.detect(w, 0).valid);
  EXPECT_FALSE(rendered.lastBlob().found);
  // Inside (u = 684 px) both see it.
  test::setPose(w, Vec3(0, 0, 10), Quat::Identity(), Vec3(3, 0, 15));
  EXPECT_TRUE(analytic.detect(w, 0).valid);
  EXPECT_TRUE(rendered.detect(w, 0).valid);
}

// A blob cut by the frame's border measures too small, so its size-based range
// reads far too long (the interceptor campaign's fast captures, seed 9011):
// with drop_border_blobs such a frame is no detection; inside the frame both
// settings give the same detection.
TEST(RenderedDetector, ABlobCutByTheFrameBorderIsDroppedWhenAsked) {
  sim::World w(test::worldParams());
  Renderer& r = test::sharedRenderer(w.renderModel());
  RenderedDetectorParams keep_p, drop_p;
  drop_p.drop_border_blobs = true;
  RenderedDetector keep(r, keep_p), drop(r, drop_p);
  // 5 m above, u = 1140 · 4.43 / 5 ≈ 1010 px: the ~45 px wide image of the
  // target crosses the border at u = 1024 px.
  test::setPose(w, Vec3(0, 0, 10), Quat::Identity(), Vec3(4.43, 0, 15));
  const Detection k = keep.detect(w, 0);
  ASSERT_TRUE(keep.lastBlob().found);
  EXPECT_TRUE(keep.lastBlob().touches_border);
  ASSERT_TRUE(k.valid);
  const double true_d = std::hypot(4.43, 5.0);
  EXPECT_GT(k.d_m, 1.15 * true_d) << "the cut blob's range, " << k.d_m << " m for " << true_d << " m";
  EXPECT_FALSE(drop.detect(w, 0).valid);
  EXPECT_TRUE(drop.lastBlob().touches_border);
  // Inside the frame (u = 684 px): the same detection either way.
  test::setPose(w, Vec3(0, 0, 10), Quat::Identity(), Vec3(3, 0, 15));
  const Detection ki = keep.detect(w, 0), di = drop.detect(w, 0);
  ASSERT_TRUE(ki.valid);
  ASSERT_TRUE(di.valid);
  EXPECT_FALSE(drop.lastBlob().touches_border);
  EXPECT_EQ(ki.u_px, di.u_px);
  EXPECT_EQ(ki.v_px, di.v_px);
  EXPECT_EQ(ki.d_m, di.d_m);
}

TEST(RenderedDetector, BeyondMaximumRangeIsInvalid) {
  sim::World w(test::worldParams());
  RenderedDetector rendered(test::sharedRenderer(w.renderModel()), RenderedDetectorParams{});
  AnalyticWorldDetector analytic(CameraIntrinsics{}, {});
  test::setPose(w, Vec3(0, 0, 10), Quat::Identity(), Vec3(0.5, 0.3, 42));  // 32 m
  EXPECT_FALSE(analytic.detect(w, 0).valid);
  const Detection far = rendered.detect(w, 0);
  EXPECT_TRUE(rendered.lastBlob().found);
  EXPECT_FALSE(far.valid) << "d " << far.d_m;
  test::setPose(w, Vec3(0, 0, 10), Quat::Identity(), Vec3(0.5, 0.3, 37));  // 27 m
  EXPECT_TRUE(analytic.detect(w, 0).valid);
  EXPECT_TRUE(rendered.detect(w, 0).valid);
}

TEST(RenderedDetector, UnderFourPixelsIsInvalid) {
  // A 256x192 camera with the same field of view (f = 142.5 px) and a 100 m range:
  // the target covers f² A / z² = 1.5 px at 20 m and 17 px at 6 m.
  const CameraIntrinsics small{256, 192, 142.5, 142.5};
  sim::World w(test::worldParams());
  RenderedDetectorParams p;
  p.nominal = small;
  p.validity.max_range_m = 100.0;
  AnalyticWorldDetectorParams ap;
  ap.validity.max_range_m = 100.0;
  RenderedDetector rendered(test::sharedRenderer(w.renderModel()), p);
  AnalyticWorldDetector analytic(small, ap);
  test::setPose(w, Vec3(0, 0, 10), Quat::Identity(), Vec3(0, 0, 30));
  EXPECT_FALSE(analytic.detect(w, 0).valid);
  EXPECT_FALSE(rendered.detect(w, 0).valid) << "area " << rendered.lastFrame().area_nominal_px;
  test::setPose(w, Vec3(0, 0, 10), Quat::Identity(), Vec3(0, 0, 16));
  EXPECT_TRUE(analytic.detect(w, 0).valid);
  EXPECT_TRUE(rendered.detect(w, 0).valid) << "area " << rendered.lastFrame().area_nominal_px;
}

// A 20 m hill at x = 20 m between the carrier (pitched 50° towards it) and the
// target: the terrain is drawn in the detector's picture and hides the target.
TEST(RenderedDetector, TargetBehindTerrainIsInvalid) {
  sim::WorldParams wp = test::worldParams("mountain");
  wp.terrain.peak_height_m = 20.0;
  wp.terrain.sigma_m = 6.0;
  wp.terrain.center_x_m = 20.0;
  sim::World w(wp);
  RenderedDetector rendered(test::sharedRenderer(w.renderModel()), RenderedDetectorParams{});
  AnalyticWorldDetector analytic(CameraIntrinsics{}, {});
  const Vec3 carrier(5, 0, 3);
  ASSERT_GT(carrier.z() - w.terrainHeight(5, 0), 1.5);
  test::setPose(w, carrier, pitch(50 * M_PI / 180), Vec3(35, 0, 12));
  const Detection a = analytic.detect(w, 0);
  const Detection r = rendered.detect(w, 0);
  EXPECT_TRUE(rendered.lastFrame().rendered_terrain);
  EXPECT_FALSE(a.valid);
  EXPECT_FALSE(r.valid);
  // Without the hill in the way (target in front of it), both see the target.
  test::setPose(w, carrier, pitch(50 * M_PI / 180), Vec3(8, 0, 4.5));
  EXPECT_TRUE(analytic.detect(w, 0).valid);
  const Detection front = rendered.detect(w, 0);
  EXPECT_TRUE(front.valid) << "found " << rendered.lastBlob().found << " px " << rendered.lastBlob().pixel_count
                           << " d " << front.d_m << " u " << front.u_px << " v " << front.v_px;
  // High above the terrain it is safe to leave it out of the picture.
  test::setPose(w, Vec3(5, 0, 25), Quat::Identity(), Vec3(6, 1, 31));
  EXPECT_TRUE(rendered.detect(w, 0).valid);
  EXPECT_FALSE(rendered.lastFrame().rendered_terrain);
}

// Lower detection resolutions (intrinsics scaled, output in nominal pixels): the
// errors they cost, measured over the same poses as the nominal test.
TEST(RenderedDetector, LowerDetectionResolutionAccuracy) {
  sim::World w(test::worldParams());
  AnalyticWorldDetector analytic(CameraIntrinsics{}, {});
  const Vec3 carrier(0.0, 0.0, 10.0);
  struct Res { int w, h; double tol_px, tol_d; } const sizes[] = {{1024, 768, 1.5, 0.05}, {640, 480, 4.0, 0.15}};
  for (const Res& res : sizes) {
    RenderedDetectorParams p;
    p.width_px = res.w;
    p.height_px = res.h;
    RenderedDetector rendered(test::sharedRenderer(w.renderModel()), p);
    double max_uv = 0, max_rel15 = 0, max_rel = 0, sum_uv = 0;
    int n = 0, invalid_far = 0;
    for (const Pose& pose : randomPoses(24, 2024, carrier)) {
      test::setPose(w, carrier, pose.q, pose.target);
      const Detection a = analytic.detect(w, 0.0);
      const Detection b = rendered.detect(w, 0.0);
      if (!b.valid && pose.d_m > 15.0) {
        ++invalid_far;  // the range limit applies to the estimated distance
        continue;
      }
      ASSERT_TRUE(b.valid) << res.w << "x" << res.h << " at " << pose.d_m << " m: found " << rendered.lastBlob().found
                           << " d " << b.d_m << " px " << rendered.lastBlob().pixel_count;
      const double e = std::max(std::fabs(b.u_px - a.u_px), std::fabs(b.v_px - a.v_px));
      const double rel = std::fabs(b.d_m - a.d_m) / a.d_m;
      max_uv = std::max(max_uv, e);
      sum_uv += e;
      ++n;
      max_rel = std::max(max_rel, rel);
      if (a.d_m <= 15.0) max_rel15 = std::max(max_rel15, rel);
    }
    std::printf("%dx%d: max |du|,|dv| %.2f px (mean %.2f), max |dd|/d %.1f %% (<= 15 m), %.1f %% (<= 25 m), "
                "%d of the 24 invalid beyond 15 m\n", res.w, res.h, max_uv, sum_uv / n, 100 * max_rel15, 100 * max_rel,
                invalid_far);
    EXPECT_LE(max_uv, res.tol_px) << res.w << "x" << res.h;
    EXPECT_LE(max_rel15, res.tol_d) << res.w << "x" << res.h;
  }
}

TEST(RenderedDetector, RegionOfInterestKeepsAccuracy) {
  sim::World w(test::worldParams());
  RenderedDetectorParams p;
  p.roi = true;
  RenderedDetector rendered(test::sharedRenderer(w.renderModel()), p);
  RenderedDetector full(test::sharedRenderer(w.renderModel()), RenderedDetectorParams{});
  // A slow pass across the image: after the first frame every frame uses the window.
  int roi_frames = 0;
  double max_diff = 0;
  for (int k = 0; k < 30; ++k) {
    test::setPose(w, Vec3(0, 0, 10), Quat::Identity(), Vec3(-3.0 + 0.2 * k, 1.0, 16));
    const Detection a = full.detect(w, 0);
    const Detection b = rendered.detect(w, 0);
    ASSERT_TRUE(a.valid && b.valid);
    roi_frames += rendered.lastFrame().used_roi ? 1 : 0;
    max_diff = std::max({max_diff, std::fabs(a.u_px - b.u_px), std::fabs(a.v_px - b.v_px)});
    EXPECT_NEAR(a.d_m, b.d_m, 1e-6);
  }
  EXPECT_GE(roi_frames, 29);
  EXPECT_LT(max_diff, 1e-6);  // a whole-pixel window is the same pixels as the full frame
}

// Pictures come from the render model posed like the physics data: detections,
// calibrated shape and pixels equal those of the single full model (physics and
// pictures on one model, as before the physics model left out the visual geoms).
TEST(RenderedDetector, RenderModelDetectionsEqualTheSingleFullModelOnes) {
  sim::WorldParams one = test::worldParams();
  one.separate_render_model = false;
  struct Frame {
    Detection det;
    std::vector<std::uint8_t> rgb;
  };
  auto fly = [](sim::World& w, bool hide_non_target, perception::TargetShape* shape) {
    RenderedDetectorParams p;
    p.hide_non_target = hide_non_target;
    RenderedDetector rendered(test::sharedRenderer(w.renderModel()), p);
    std::vector<Frame> frames;
    for (const Pose& pose : randomPoses(8, 77, Vec3(0, 0, 10))) {
      test::setPose(w, Vec3(0, 0, 10), pose.q, pose.target);
      frames.push_back({rendered.detect(w, 0.0), rendered.lastImage().rgb});
    }
    *shape = rendered.shape();
    return frames;
  };
  for (bool hide : {true, false}) {
    perception::TargetShape shape_split, shape_single;
    sim::World split(test::worldParams());
    const std::vector<Frame> a = fly(split, hide, &shape_split);
    sim::World single(one);
    const std::vector<Frame> b = fly(single, hide, &shape_single);
    ASSERT_TRUE(split.scene().split());
    ASSERT_FALSE(single.scene().split());
    EXPECT_EQ(shape_split.polar_moment_m4, shape_single.polar_moment_m4);
    EXPECT_EQ(shape_split.centroid_height_m, shape_single.centroid_height_m);
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_TRUE(a[i].det.valid) << i;
      EXPECT_EQ(a[i].det.valid, b[i].det.valid) << i;
      EXPECT_EQ(a[i].det.u_px, b[i].det.u_px) << i;
      EXPECT_EQ(a[i].det.v_px, b[i].det.v_px) << i;
      EXPECT_EQ(a[i].det.d_m, b[i].det.d_m) << i;
      EXPECT_TRUE(a[i].rgb == b[i].rgb) << "frame " << i << (hide ? " (target only)" : " (full scene)");
    }
  }
}

// Issue 10, decoys with the rendered detector: every blob of target colour is a
// candidate, the target's (by the truth) first and equal to detect()'s when it
// is the largest; a decoy sphere's range is size-based, as if it were the target.
TEST(RenderedDetector, ReportsEveryBlobAsACandidateTargetFirst) {
  sim::WorldParams wp = test::worldParams();
  wp.decoys = {sim::DecoyLook::kBird, sim::DecoyLook::kDrone, sim::DecoyLook::kBalloon};
  sim::World w(wp);
  Renderer& r = test::sharedRenderer(w.renderModel());
  RenderedDetector rendered(r, RenderedDetectorParams{});
  const Vec3 carrier(0.0, 0.0, 10.0);
  test::setPose(w, carrier, Quat::Identity(), carrier + Vec3(1.0, 0.5, 6.0));
  for (int i = 0; i < 3; ++i) w.setDecoyPosition(i, Vec3(200.0 + 10 * i, 0, 10));  // out of view
  std::vector<Detection> c;
  rendered.detectCandidates(w, 0.0, c);
  ASSERT_EQ(c.size(), 1u);
  const Detection alone = rendered.detect(w, 0.0);
  ASSERT_TRUE(alone.valid);
  EXPECT_TRUE(c[0].valid);
  EXPECT_EQ(c[0].u_px, alone.u_px);
  EXPECT_EQ(c[0].d_m, alone.d_m);
  // The balloon (0.5 m sphere) 8 m straight up, the bird (0.25 m) off to one side.
  w.setDecoyPosition(2, carrier + Vec3(0.0, 0.0, 8.0));
  w.setDecoyPosition(0, carrier + Vec3(-2.0, 1.0, 7.0));
  rendered.detectCandidates(w, 0.0, c);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_TRUE(c[0].valid);
  EXPECT_NEAR(c[0].u_px, alone.u_px, 1e-9);
  EXPECT_NEAR(c[0].d_m, alone.d_m, 1e-9);
  // The balloon is the candidate near the image centre: its range is not 8 m.
  const Detection* balloon = nullptr;
  for (std::size_t i = 1; i < c.size(); ++i)
    if (std::hypot(c[i].u_px, c[i].v_px) < 20.0) balloon = &c[i];
  ASSERT_NE(balloon, nullptr);
  EXPECT_TRUE(balloon->valid);
  EXPECT_GT(std::fabs(balloon->d_m - 8.0), 0.5) << "a size-based range should be wrong for a decoy";
  // The target hidden (far away): no target candidate, the decoys still reported.
  w.setTargetPosition(Vec3(500, 0, 10));
  rendered.detectCandidates(w, 0.0, c);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_FALSE(c[0].valid);
}

// Exposure blur (perception/exposure.hpp): the rendered detector averages the
// exposure's sub-frames; the analytic one uses the swept-disc model. A target
// crossing the view at 8 m/s, 6 m up, 20 ms exposure: both centroids move back
// to mid-exposure (f x 0.08 m / 6 m, ~15 px) and agree within 1.5 px; at 40 m/s
// the smear exceeds the target and no pixel is lit long enough in either.
TEST(RenderedDetector, ExposureBlurAgreesWithTheAnalyticModel) {
  sim::World w(test::worldParams());
  Renderer& r = test::sharedRenderer(w.renderModel());
  RenderedDetector rendered(r, RenderedDetectorParams{});
  AnalyticWorldDetector analytic(CameraIntrinsics{}, {});
  const Vec3 carrier(0.0, 0.0, 10.0);
  test::setPose(w, carrier, Quat::Identity(), carrier + Vec3(0.5, 0.3, 6.0));
  const Detection sharp_r = rendered.detect(w, 0.0), sharp_a = analytic.detect(w, 0.0);
  ASSERT_TRUE(sharp_r.valid && sharp_a.valid);
  perception::ExposureParams e;
  e.exposure_s = 0.02;
  e.samples = 8;
  for (Detector* d : std::initializer_list<Detector*>{&rendered, &analytic}) {
    d->setExposure(e);
    d->setSceneMotion(Vec3::Zero(), {});
  }
  {
    const Detection still = rendered.detect(w, 0.0);
    EXPECT_EQ(still.u_px, sharp_r.u_px);
    EXPECT_EQ(still.d_m, sharp_r.d_m);
  }
  for (Detector* d : std::initializer_list<Detector*>{&rendered, &analytic}) d->setSceneMotion(Vec3(8.0, 0.0, 0.0), {});
  const Detection blur_r = rendered.detect(w, 0.0), blur_a = analytic.detect(w, 0.0);
  ASSERT_TRUE(blur_r.valid);
  ASSERT_TRUE(blur_a.valid);
  const CameraModel cam(CameraIntrinsics{});
  // Body x is image u (thesis camera): moving +x, the mid-exposure image is 0.08 m behind.
  const double expected_shift = -cam.f() * 8.0 * 0.01 / 6.0;
  EXPECT_NEAR(blur_a.u_px - sharp_a.u_px, expected_shift, 1.0);
  EXPECT_NEAR(blur_r.u_px - sharp_r.u_px, blur_a.u_px - sharp_a.u_px, 1.5);
  EXPECT_NEAR(blur_r.v_px - sharp_r.v_px, blur_a.v_px - sharp_a.v_px, 1.5);
  EXPECT_GT(std::fabs(expected_shift), 10.0);
  // The smear shrinks the lit area: both size-based ranges grow.
  EXPECT_GT(blur_a.d_m, sharp_a.d_m);
  EXPECT_GT(blur_r.d_m, sharp_r.d_m);
  for (Detector* d : std::initializer_list<Detector*>{&rendered, &analytic}) d->setSceneMotion(Vec3(40.0, 0.0, 0.0), {});
  EXPECT_FALSE(rendered.detect(w, 0.0).valid);
  EXPECT_FALSE(analytic.detect(w, 0.0).valid);
}
