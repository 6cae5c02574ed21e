#include <gtest/gtest.h>

#include <cmath>

#include "rmpcatch/sim/target_path.hpp"

using namespace rmpcatch;
using namespace rmpcatch::sim;

TEST(TargetPath, StationaryNeverMoves) {
  TargetPathParams p;
  TargetPath path(p, Vec3(1, 2, 15), 7);
  for (int i = 0; i < 1000; ++i) path.advance(0.002);
  EXPECT_EQ(path.position(), Vec3(1, 2, 15));
}

TEST(TargetPath, LinearMovesAtSpeedWithinThetaBand) {
  TargetPathParams p;
  p.kind = "linear";
  p.speed_mps = 4.0;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    TargetPath path(p, Vec3(0, 0, 40), seed);
    EXPECT_NEAR(path.velocity().norm(), 4.0, 1e-12);
    EXPECT_GE(path.theta(), M_PI / 3 - 1e-12);
    EXPECT_LE(path.theta(), 2 * M_PI / 3 + 1e-12);
    const Vec3 start = path.position();
    for (int i = 0; i < 500; ++i) path.advance(0.002);
    EXPECT_NEAR((path.position() - start).norm(), 4.0, 1e-9) << "seed " << seed;
  }
}

TEST(TargetPath, LinearAndRandomReflectOffTheFloor) {
  for (const char* kind : {"linear", "random"}) {
    TargetPathParams p;
    p.kind = kind;
    p.speed_mps = 4.0;
    p.theta_min_rad = p.theta_max_rad = 2 * M_PI / 3;  // always descending
    p.floor_clearance_m = 8.0;
    TargetPath path(p, Vec3(0, 0, 12), 3, [](double x, double) { return 0.1 * x; });
    double min_clear = 1e9;
    for (int i = 0; i < 20000; ++i) {
      path.advance(0.002);
      min_clear = std::min(min_clear, path.position().z() - 0.1 * path.position().x());
    }
    // One step below the floor at most (4 m/s * 2 ms), then it climbs again.
    EXPECT_GT(min_clear, 8.0 - 0.05) << kind;
  }
}

TEST(TargetPath, RandomWalkIsSeededAndIndependentOfCallerStep) {
  TargetPathParams p;
  p.kind = "random";
  TargetPath a(p, Vec3(0, 0, 30), 11), b(p, Vec3(0, 0, 30), 11), c(p, Vec3(0, 0, 30), 12);
  for (int i = 0; i < 5000; ++i) a.advance(0.002);
  for (int i = 0; i < 5000; ++i) b.advance(0.002);
  for (int i = 0; i < 5000; ++i) c.advance(0.002);
  EXPECT_EQ(a.position(), b.position());
  EXPECT_GT((a.position() - c.position()).norm(), 1e-3);
  EXPECT_NEAR(a.velocity().norm(), 2.0, 1e-12);
}

TEST(TargetPath, ScriptedVisitsWaypointsAtTheirSpeeds) {
  TargetPathParams p;
  p.kind = "scripted";
  p.waypoints = {{Vec3(10, 0, 10), 2.0}, {Vec3(10, 10, 10), 5.0}};
  TargetPath path(p, Vec3(0, 0, 10), 0);
  for (int i = 0; i < 2500; ++i) path.advance(0.002);  // 5 s: end of leg 1
  EXPECT_NEAR((path.position() - Vec3(10, 0, 10)).norm(), 0.0, 1e-6);
  for (int i = 0; i < 1000; ++i) path.advance(0.002);  // 2 s at 5 m/s: end of leg 2
  EXPECT_NEAR((path.position() - Vec3(10, 10, 10)).norm(), 0.0, 1e-6);
  path.advance(1.0);
  EXPECT_NEAR((path.position() - Vec3(10, 10, 10)).norm(), 0.0, 1e-9);
}

TEST(TargetPath, RelativeStartHasRequestedDistanceAndPixelError) {
  const Vec3 c(0, 0, 10);
  const double f = 1140;
  for (double yaw : {0.0, 0.7}) {
    const Vec3 t = relativeStart(c, yaw, 12.0, 400.0, 1.1, CameraIntrinsics{});
    EXPECT_NEAR((t - c).norm(), 12.0, 1e-9);
    const Vec3 d = t - c;
    const double u = f / d.z() * (d.x() * std::cos(yaw) + d.y() * std::sin(yaw));
    const double v = f / d.z() * (-d.x() * std::sin(yaw) + d.y() * std::cos(yaw));
    EXPECT_NEAR(std::hypot(u, v), 400.0, 1e-9);
    EXPECT_NEAR(std::atan2(v, u), 1.1, 1e-9);
  }
}
