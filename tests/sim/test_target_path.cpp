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
  p.kind = sim::PathKind::kLinear;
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
    p.kind = parsePathKind(kind);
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
  p.kind = sim::PathKind::kRandom;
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
  p.kind = sim::PathKind::kScripted;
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

// Zigzag (issue 9's evasive path): legs at ±45° about the drawn mean heading,
// the lateral offset from the mean line stays within ±amplitude and reaches
// both bounds; the speed is constant.
TEST(TargetPath, ZigzagStaysWithinItsAmplitudeAndTurnsAtBothBounds) {
  TargetPathParams p;
  p.kind = sim::PathKind::kZigzag;
  p.speed_mps = 3.0;
  p.theta_min_rad = p.theta_max_rad = M_PI / 2;  // level, so the lateral geometry is exact
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    TargetPath path(p, Vec3(0, 0, 40), seed);
    const Vec3 mean_dir(std::cos(path.phi()), std::sin(path.phi()), 0.0);
    const Vec3 lateral_dir(-mean_dir.y(), mean_dir.x(), 0.0);
    double lo = 0.0, hi = 0.0;
    int turns = 0;
    Vec3 v_prev = path.velocity();
    for (int i = 0; i < 10000; ++i) {  // 20 s
      path.advance(0.002);
      ASSERT_NEAR(path.velocity().norm(), 3.0, 1e-9);
      const double l = path.position().dot(lateral_dir);
      lo = std::min(lo, l), hi = std::max(hi, l);
      if (path.velocity().dot(v_prev) < 0.5 * 9.0) {
        ++turns;
        EXPECT_NEAR(path.velocity().dot(v_prev), 0.0, 1e-9);  // ±45° legs: a 90° turn
      }
      v_prev = path.velocity();
    }
    EXPECT_NEAR(hi, 3.0, 0.01) << "seed " << seed;
    EXPECT_NEAR(lo, -3.0, 0.01) << "seed " << seed;
    EXPECT_GE(turns, 6);  // a leg crosses 6 m at 3 sin 45° m/s: 2.83 s
  }
}

TEST(TargetPath, TurnChangesHeadingOnceByTheTurnAngle) {
  TargetPathParams p;
  p.kind = sim::PathKind::kTurn;
  p.speed_mps = 4.0;
  p.turn_after_s = 4.0;
  int left = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    TargetPath path(p, Vec3(0, 0, 40), seed);
    const Vec3 v0 = path.velocity();
    for (int i = 0; i < 1999; ++i) path.advance(0.002);  // just before 4 s
    EXPECT_TRUE(path.velocity().isApprox(v0));
    for (int i = 0; i < 1001; ++i) path.advance(0.002);  // to 6 s
    const Vec3 v1 = path.velocity();
    EXPECT_NEAR(v1.z(), v0.z(), 1e-12);
    const Eigen::Vector2d h0 = v0.head<2>(), h1 = v1.head<2>();
    EXPECT_NEAR(h0.dot(h1), 0.0, 1e-9);
    left += h0.x() * h1.y() - h0.y() * h1.x() > 0.0;
  }
  EXPECT_GT(left, 2);  // both sides are drawn
  EXPECT_LT(left, 18);
}

// max_accel_mps2 (a real multicopter's bound): no step changes the velocity by
// more than a dt, and the target ends up at its path's velocity.
TEST(TargetPath, BoundedAccelerationNeverExceedsItsBound) {
  for (const char* kind : {"linear", "random", "zigzag", "turn"}) {
    TargetPathParams p;
    p.kind = parsePathKind(kind);
    p.speed_mps = 4.0;
    p.max_accel_mps2 = 5.0;
    int acted = 0;
    for (std::uint64_t seed = 0; seed < 5; ++seed) {
      TargetPath path(p, Vec3(0, 0, 12), seed);  // low: descending linear/random paths reflect off the floor
      EXPECT_TRUE(path.velocity().isApprox(path.pathVelocity()));  // starts at the path's velocity
      double largest = 0.0;
      for (int i = 0; i < 5000; ++i) {  // 10 s
        const Vec3 v0 = path.velocity();
        path.advance(0.002);
        largest = std::max(largest, (path.velocity() - v0).norm() / 0.002);
      }
      EXPECT_LE(largest, 5.0 + 1e-9) << kind << " seed " << seed;
      acted += largest > 4.0;  // the bound was reached
    }
    EXPECT_GE(acted, 2) << kind;  // it acts
  }
}

// A bound so large that no step reaches it gives the unbounded path bit for
// bit: the bound adds no draws and moves nothing else.
TEST(TargetPath, AnUnreachableBoundGivesTheUnboundedPath) {
  for (const char* kind : {"linear", "random", "turn"}) {
    TargetPathParams p;
    p.kind = parsePathKind(kind);
    p.speed_mps = 4.0;
    TargetPathParams q = p;
    q.max_accel_mps2 = 1e9;
    TargetPath a(p, Vec3(0, 0, 12), 5), b(q, Vec3(0, 0, 12), 5);
    for (int i = 0; i < 5000; ++i) {
      a.advance(0.002), b.advance(0.002);
      ASSERT_EQ(a.position(), b.position()) << kind << " step " << i;
      // (A reflection off the floor reaches the bounded velocity at the next step.)
      ASSERT_EQ(a.velocity(), b.pathVelocity()) << kind << " step " << i;
    }
  }
}

// Hand-derived: a 90° turn at 4 m/s is a velocity change of 4√2 m/s along the
// chord; at 5 m/s² it takes 4√2 / 5 = 1.131 s, and halfway through the speed
// is 4 cos 45° = 2.83 m/s.
TEST(TargetPath, BoundedTurnTakesItsVelocityChangeOverTime) {
  TargetPathParams p;
  p.kind = sim::PathKind::kTurn;
  p.speed_mps = 4.0;
  p.turn_after_s = 1.0;
  p.theta_min_rad = p.theta_max_rad = M_PI / 2;
  p.max_accel_mps2 = 5.0;
  TargetPath path(p, Vec3(0, 0, 40), 3);
  const double dt = 0.001;
  double t = 0.0, done_at = -1.0, slowest = 1e9;
  for (int i = 0; i < 4000; ++i) {
    path.advance(dt);
    t += dt;
    slowest = std::min(slowest, path.velocity().norm());
    if (done_at < 0.0 && t > 1.0 && path.velocity() == path.pathVelocity()) done_at = t;
  }
  EXPECT_NEAR(done_at, 1.0 + 4.0 * std::sqrt(2.0) / 5.0, 2.0 * dt);
  EXPECT_NEAR(slowest, 4.0 * std::cos(M_PI / 4.0), 0.01);
  EXPECT_NEAR(path.velocity().norm(), 4.0, 1e-12);
}

// Bounded zigzag: the target reverses early enough to stop at the bounds, so
// its lateral offset reaches ±amplitude and stays within it (unbounded it
// reverses at the bound itself).
TEST(TargetPath, BoundedZigzagStaysWithinItsAmplitude) {
  TargetPathParams p;
  p.kind = sim::PathKind::kZigzag;
  p.speed_mps = 3.0;
  p.theta_min_rad = p.theta_max_rad = M_PI / 2;
  p.max_accel_mps2 = 5.0;
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    TargetPath path(p, Vec3(0, 0, 40), seed);
    const Vec3 lateral_dir(-std::sin(path.phi()), std::cos(path.phi()), 0.0);
    double lo = 0.0, hi = 0.0;
    for (int i = 0; i < 10000; ++i) {  // 20 s
      path.advance(0.002);
      const double l = path.position().dot(lateral_dir);
      lo = std::min(lo, l), hi = std::max(hi, l);
    }
    // Discrete steps: within one step's lateral travel (3 sin 45° x 2 ms) of the bound.
    EXPECT_LE(hi, 3.0 + 0.005) << "seed " << seed;
    EXPECT_GE(hi, 3.0 - 0.01) << "seed " << seed;
    EXPECT_GE(lo, -3.0 - 0.005) << "seed " << seed;
    EXPECT_LE(lo, -3.0 + 0.01) << "seed " << seed;
  }
}
