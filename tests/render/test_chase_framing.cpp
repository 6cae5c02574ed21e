// The chase view: the free-camera projection against MuJoCo's own rendering,
// and ChaseFraming's guarantee that both bodies stay in the middle 80 % of the frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <unistd.h>

#include "render_fixture.hpp"
#include "rmpcatch/common/rng.hpp"
#include "rmpcatch/perception/blob_detector.hpp"
#include "rmpcatch/render/chase_framing.hpp"
#include "rmpcatch/render/video.hpp"

using namespace rmpcatch;
using namespace rmpcatch::render;

namespace {

constexpr int kWidth = 960, kHeight = 540;  // the chase video
constexpr double kFovyDeg = 45.0;           // MuJoCo's default m->vis.global.fovy, which the scenes keep

ChaseFraming defaultFraming() {
  return ChaseFraming(ChaseFramingParams{}, FreeCameraProjection(kWidth, kHeight, kFovyDeg));
}

/// The farthest either body (a sphere of the framing's body radius) reaches
/// towards a frame edge, in ndc.
double worstReach(const ChaseFraming& f, const FreeCamera& cam, const Vec3& carrier, const Vec3& target) {
  double worst = 0.0;
  for (const Vec3& p : {carrier, target}) {
    worst = std::max(worst, f.projection().ndcReach(cam, p, f.params().body_radius_m).maxCoeff());
  }
  return worst;
}

/// Farthest point of geom g from its body's origin (exact for boxes, cylinders
/// and capsules; an upper bound for other shapes).
double geomReachM(const mjModel* m, const mjData* d, int g) {
  using RowMat3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
  const int body = m->geom_bodyid[g];
  const Vec3 centre = Eigen::Map<const Vec3>(d->geom_xpos + 3 * g) - Eigen::Map<const Vec3>(d->xpos + 3 * body);
  const Mat3 R = Eigen::Map<const RowMat3>(d->geom_xmat + 9 * g);
  const double* s = m->geom_size + 3 * g;
  double reach_m = 0.0;
  switch (m->geom_type[g]) {
    case mjGEOM_BOX:
      for (int k = 0; k < 8; ++k) {
        const Vec3 corner(k & 1 ? s[0] : -s[0], k & 2 ? s[1] : -s[1], k & 4 ? s[2] : -s[2]);
        reach_m = std::max(reach_m, (centre + R * corner).norm());
      }
      return reach_m;
    case mjGEOM_CYLINDER: {
      // The farthest rim point lies on the side of the axis away from the origin.
      const Vec3 axis = R.col(2);
      const Vec3 radial = centre - centre.dot(axis) * axis;
      const Vec3 out = radial.norm() > 1e-12 ? Vec3(radial.normalized()) : Vec3(R.col(0));
      for (double side : {-1.0, 1.0}) reach_m = std::max(reach_m, (centre + side * s[1] * axis + s[0] * out).norm());
      return reach_m;
    }
    case mjGEOM_CAPSULE:
      for (double side : {-1.0, 1.0}) reach_m = std::max(reach_m, (centre + side * s[1] * R.col(2)).norm() + s[0]);
      return reach_m;
    case mjGEOM_ELLIPSOID:
      return centre.norm() + std::max({s[0], s[1], s[2]});
    default:
      return centre.norm() + m->geom_rbound[g];
  }
}

}  // namespace

TEST(FreeCameraProjection, FrameEdgesAreNdcPlusMinusOneAtTheModelsFovy) {
  const FreeCameraProjection proj(kWidth, kHeight, kFovyDeg);
  FreeCamera cam;
  cam.lookat_world = Vec3(1, 2, 10);
  cam.distance_m = 8.0;
  cam.azimuth_deg = 225.0;
  cam.elevation_deg = -10.0;
  const double tan_half_y = std::tan(0.5 * kFovyDeg * M_PI / 180.0);
  // Lookat projects to the frame centre; a point on the top edge of the frustum to y = +1.
  EXPECT_NEAR(proj.ndc(cam, cam.lookat_world).norm(), 0.0, 1e-12);
  const Vec3 top = cam.lookat_world + cam.distance_m * tan_half_y * cam.upWorld();
  EXPECT_NEAR(proj.ndc(cam, top).y(), 1.0, 1e-12);
  EXPECT_NEAR(proj.pixel(cam, top).y(), -0.5, 1e-9);  // the top edge: half a pixel above row 0's centre
  const Vec3 right = cam.lookat_world + cam.distance_m * tan_half_y * kWidth / kHeight * cam.rightWorld();
  EXPECT_NEAR(proj.ndc(cam, right).x(), 1.0, 1e-12);
  EXPECT_NEAR(proj.pixel(cam, right).x(), kWidth - 0.5, 1e-9);
  // Behind the eye is outside every box.
  EXPECT_TRUE(std::isinf(proj.ndc(cam, cam.eyeWorld() - cam.forwardWorld()).x()));
}

// The projection is the one MuJoCo 2.2.2 renders: the magenta target, rendered in
// the chase view from several free cameras and placed across the frame up to its
// corners, has its pixel centroid where FreeCameraProjection puts its origin.
TEST(FreeCameraProjection, MatchesTheRenderedTargetWithinTwoPixels) {
  sim::World w(test::worldParams());
  Renderer& r = test::sharedRenderer(w.renderModel());
  KinematicsMirror mirror;
  ASSERT_NEAR(w.model()->vis.global.fovy, kFovyDeg, 1e-9) << "the scene changed the free camera's fovy";
  const FreeCameraProjection proj(kWidth, kHeight, w.model()->vis.global.fovy);
  perception::BlobDetector blobs;
  struct View {
    double azimuth_deg, elevation_deg;
  };
  const View views[] = {{225.0, -10.0}, {30.0, -45.0}, {120.0, 15.0}, {-80.0, -75.0}};
  const Eigen::Vector2d spots_ndc[] = {{0.0, 0.0},   {0.75, 0.7},  {-0.78, -0.72},
                                       {0.7, -0.75}, {-0.6, 0.78}, {0.3, -0.2}};
  double worst_px = 0.0;
  int renders = 0;
  for (const View& v : views) {
    FreeCamera cam;
    cam.lookat_world = Vec3(2.0, -1.0, 12.0);
    cam.distance_m = 9.0;
    cam.azimuth_deg = v.azimuth_deg;
    cam.elevation_deg = v.elevation_deg;
    for (const Eigen::Vector2d& s : spots_ndc) {
      // Place the target on the ray through this ndc, 5-10 m from the eye.
      const double depth_m = 5.0 + 5.0 * (renders % 3) / 2.0;
      const Vec3 ray = cam.forwardWorld() + s.x() * proj.tanHalfX() * cam.rightWorld() +
                       s.y() * proj.tanHalfY() * cam.upWorld();
      const Vec3 target = cam.eyeWorld() + depth_m * ray;
      test::setPose(w, Vec3(50, 50, 5), Quat::Identity(), target);  // carrier far away (not drawn anyway)
      Image img;
      r.render(mirror.update(w), cam.toMjv(), kWidth, kHeight, RenderOptions::targetOnly(), &img);
      const perception::Blob& b = blobs.find(img.view());
      ASSERT_TRUE(b.found) << "az " << v.azimuth_deg << " el " << v.elevation_deg << " ndc " << s.transpose();
      // Blob centroids count from pixel edges (centre = col + 0.5); pixel() from centres.
      const Eigen::Vector2d rendered(b.centroid_col - 0.5, b.centroid_row - 0.5);
      const Eigen::Vector2d predicted = proj.pixel(cam, target);
      const double err = (rendered - predicted).norm();
      std::printf("  az %6.1f el %6.1f ndc %+5.2f %+5.2f depth %4.1f m: predicted %7.2f %7.2f rendered %7.2f %7.2f "
                  "(%d px) error %.2f px\n",
                  v.azimuth_deg, v.elevation_deg, s.x(), s.y(), depth_m, predicted.x(), predicted.y(), rendered.x(),
                  rendered.y(), b.pixel_count, err);
      worst_px = std::max(worst_px, err);
      EXPECT_LT(err, 2.0) << "az " << v.azimuth_deg << " el " << v.elevation_deg << " ndc " << s.transpose();
      ++renders;
    }
  }
  std::printf("  worst |rendered - projected| = %.2f px over %d renders\n", worst_px, renders);
}

TEST(ChaseFraming, RequiredDistanceIsTheClosestThatKeepsBothBodiesInTheBox) {
  const ChaseFraming f = defaultFraming();
  const Vec3 carrier(0, 0, 10);
  for (const Vec3& target : {Vec3(0, 0, 15), Vec3(12, -3, 12), Vec3(-20, 20, 4), Vec3(0.1, 0, 10.2)}) {
    FreeCamera cam;
    cam.lookat_world = 0.5 * (carrier + target);
    cam.azimuth_deg = 225.0;
    cam.elevation_deg = -10.0;
    cam.distance_m = f.requiredDistance(cam, carrier, target, 0.8);
    EXPECT_NEAR(worstReach(f, cam, carrier, target), 0.8, 1e-9) << "target " << target.transpose();
    cam.distance_m *= 0.99;
    EXPECT_GT(worstReach(f, cam, carrier, target), 0.8) << "target " << target.transpose();
  }
}

// Any geometry the demo can produce: the target 0-30 m from the carrier in any
// direction (straight above, end-on towards or away from the camera), and a
// previous camera that lags far behind; every body stays inside |ndc| <= 0.8.
TEST(ChaseFraming, KeepsBothBodiesInsideTheMiddle80PercentForAnySeparation) {
  const ChaseFraming f = defaultFraming();
  const Vec3 view = FreeCamera{Vec3::Zero(), 1.0, 225.0, -10.0}.forwardWorld();
  Rng rng(7);
  double worst = 0.0;
  Vec3 worst_offset = Vec3::Zero();
  for (int i = 0; i < 2000; ++i) {
    const Vec3 carrier(rng.uniform(-30, 30), rng.uniform(-30, 30), rng.uniform(2, 30));
    Vec3 dir;
    switch (i % 4) {
      case 0: dir = Vec3::UnitZ(); break;             // straight above
      case 1: dir = i % 8 == 1 ? view : -view; break;  // end-on
      default: dir = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
    }
    const Vec3 target = carrier + rng.uniform(0.0, 30.0) * dir;
    FreeCamera lagging;
    lagging.lookat_world = carrier + Vec3(rng.uniform(-15, 15), rng.uniform(-15, 15), rng.uniform(-15, 15));
    lagging.distance_m = rng.uniform(0.5, 40.0);
    lagging.azimuth_deg = 225.0;
    lagging.elevation_deg = -10.0;
    for (const std::optional<FreeCamera>& previous : {std::optional<FreeCamera>(), std::optional(lagging)}) {
      const FreeCamera cam = f.at(carrier, target, previous, 1.0 / 30.0);
      const double reach = worstReach(f, cam, carrier, target);
      if (reach > worst) worst = reach, worst_offset = target - carrier;
    }
  }
  EXPECT_LE(worst, 0.8 + 1e-9) << "target - carrier = " << worst_offset.transpose();
}

TEST(ChaseFraming, SettlesOnTheMidpointWithAFirstOrderLag) {
  ChaseFramingParams p;
  p.min_fill = 0.0;  // never closer than min_distance_m
  const ChaseFraming f(p, FreeCameraProjection(kWidth, kHeight, kFovyDeg));
  const Vec3 carrier(0, 0, 10), target(0, 0, 11);
  std::optional<FreeCamera> cam = f.at(carrier, target, std::nullopt, 0.0);
  EXPECT_NEAR((cam->lookat_world - Vec3(0, 0, 10.5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(cam->distance_m, 5.0, 1e-12) << "close pair, min_fill 0: the configured distance";
  cam->lookat_world += Vec3(1.0, 0, 0);
  // One time constant in 30 steps leaves e^-1 of the offset.
  const double tau_s = f.params().time_constant_s;
  for (int k = 0; k < 30; ++k) cam = f.at(carrier, target, cam, tau_s / 30.0);
  EXPECT_NEAR(cam->lookat_world.x(), std::exp(-1.0), 1e-9);
}

// The lookat filter is fed forward with the midpoint's motion: a pair moving at
// a steady velocity is looked at, not trailed by velocity x time constant.
TEST(ChaseFraming, ASteadilyMovingPairIsLookedAtWithoutLag) {
  const ChaseFraming f = defaultFraming();
  const Vec3 v(4.0, -3.0, 2.0);
  std::optional<FreeCamera> cam;
  Vec3 mid = Vec3::Zero();
  for (int k = 0; k <= 60; ++k) {
    const Vec3 carrier = Vec3(0, 0, 10) + v * (k / 30.0);
    mid = carrier + Vec3(0, 0, 0.5);
    cam = f.at(carrier, carrier + Vec3(0, 0, 1), cam, 1.0 / 30.0);
  }
  EXPECT_NEAR((cam->lookat_world - mid).norm(), 0.0, 1e-9);
}

TEST(ChaseFraming, SuddenSeparationZoomsOutAtOnceInsteadOfLeavingTheBox) {
  const ChaseFraming f = defaultFraming();
  const Vec3 carrier(0, 0, 10);
  const FreeCamera close = f.at(carrier, Vec3(0, 0, 11), std::nullopt, 0.0);
  const Vec3 far(-20, 5, 30);
  const FreeCamera next = f.at(carrier, far, close, 1.0 / 30.0);
  EXPECT_LE(worstReach(f, next, carrier, far), 0.8 + 1e-9);
  EXPECT_GT(next.distance_m, 3.0 * close.distance_m);
}

TEST(ChaseFraming, SteepPairBringsAHighCameraTowardsTheHorizon) {
  ChaseFramingParams p;
  p.elevation_deg = -70.0;
  const ChaseFraming f(p, FreeCameraProjection(kWidth, kHeight, kFovyDeg));
  const Vec3 carrier(0, 0, 10);
  EXPECT_NEAR(f.goalElevationDeg(carrier, Vec3(0, 0, 20)), -45.0, 1e-9) << "vertical: seen 45° off the line";
  EXPECT_NEAR(f.goalElevationDeg(carrier, Vec3(10, 0, 10)), -70.0, 1e-9) << "level: as configured";
  EXPECT_NEAR(f.goalElevationDeg(carrier, carrier), -70.0, 1e-9) << "caught: as configured";
  // The default, nearly level, view already sees a vertical pair from the side.
  EXPECT_NEAR(defaultFraming().goalElevationDeg(carrier, Vec3(0, 0, 20)), -10.0, 1e-9);
}

// body_radius_m bounds every drawn geom of carrier and target about the body
// origin, so the box holds for the bodies, not only for their origins.
TEST(ChaseFraming, BodyRadiusBoundsEveryDrawnGeomOfCarrierAndTarget) {
  sim::World w(test::worldParams());
  test::setPose(w, Vec3(0, 0, 10), Quat::Identity(), Vec3(3, 0, 16));
  KinematicsMirror mirror;  // the drawn geoms are the render model's
  const mjModel* m = w.renderModel();
  const mjData* d = mirror.update(w);
  const int target_body = mj_name2id(m, mjOBJ_BODY, "target");
  const double radius_m = ChaseFramingParams{}.body_radius_m;
  int checked = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    const int body = m->geom_bodyid[g];
    if ((body != w.carrierBodyId() && body != target_body) || m->geom_group[g] > 2) continue;
    EXPECT_LE(geomReachM(m, d, g), radius_m) << mj_id2name(m, mjOBJ_GEOM, g);
    ++checked;
  }
  EXPECT_GT(checked, 40);
}

// FlightVideo renders the chase view from ChaseFraming: the target, rendered in
// the chase frame while it climbs away from the carrier, stays in the middle 80 %.
TEST(FlightVideo, ChaseFramesKeepTheRenderedTargetInTheMiddle80Percent) {
  sim::World w(test::worldParams());
  Renderer& r = test::sharedRenderer(w.renderModel());
  KinematicsMirror mirror;
  VideoParams vp;
  vp.camera_enabled = false;
  const auto dir = std::filesystem::temp_directory_path() / ("rmpcatch_test_chase_" + std::to_string(getpid()));
  FlightVideo video(r, vp, dir.string());
  w.reset(Vec3(0, 0, 10), 0.0, Vec3(0.5, 0, 11));
  w.setHoverThrust();
  perception::BlobDetector blobs;
  const ChaseFraming f = chaseFraming(vp, w.model());
  double worst_blob_ndc = 0.0;
  for (int step = 0; step <= 1000; ++step) {  // 2 s at 500 Hz: the target climbs and drifts 0 → 24 m away
    const double t = w.time();
    w.setTargetPosition(Vec3(0.5 + 6.0 * t, -3.0 * t, 11.0 + 8.0 * t));
    if (video.frameDue(t)) {
      video.addFrame(w, OverlayInfo{});
      ASSERT_TRUE(video.lastChaseCamera().has_value());
      const FreeCamera cam = *video.lastChaseCamera();
      // Framed on what is drawn: every corner of every drawn geom's box inside the 0.8 box.
      const mjData* md = mirror.update(w);
      for (int group : {1, 2}) {
        for (const Vec3& p : drawnPoints(w.renderModel(), md, group == 1 ? w.carrierBodyId() : w.targetBodyId(), group)) {
          EXPECT_LE(f.projection().ndc(cam, p).cwiseAbs().maxCoeff(), 0.8 + 1e-9) << "t " << t;
        }
      }
      if (video.frames() % 10 == 1) {  // every tenth frame: render the same view and find the target
        Image img;
        r.render(mirror.update(w), cam.toMjv(), vp.chase_width_px, vp.chase_height_px, RenderOptions::targetOnly(), &img);
        const perception::Blob& b = blobs.find(img.view());
        ASSERT_TRUE(b.found) << "t " << t;
        const double half_w = 0.5 * vp.chase_width_px, half_h = 0.5 * vp.chase_height_px;
        for (double col : {b.col_min + 0.0, b.col_max + 1.0})
          worst_blob_ndc = std::max(worst_blob_ndc, std::fabs(col - half_w) / half_w);
        for (double row : {b.row_min + 0.0, b.row_max + 1.0})
          worst_blob_ndc = std::max(worst_blob_ndc, std::fabs(row - half_h) / half_h);
      }
    }
    w.step();
  }
  video.close();
  std::filesystem::remove_all(dir);
  EXPECT_EQ(video.frames(), 61);
  EXPECT_GT(worst_blob_ndc, 0.0);
  EXPECT_LE(worst_blob_ndc, 0.8) << "rendered target's farthest pixel edge, ndc";
}
