// The strike's motion primitives (planner/strike.hpp) against their boundary
// conditions, finite differences and the minimum-jerk closed form; the search
// against hand-solved targets and the feasibility bound; the track memory
// (planner/track_memory.hpp) against a repeated path.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rmpcatch/planner/feasibility.hpp"
#include "rmpcatch/planner/interceptor.hpp"
#include "rmpcatch/planner/strike.hpp"
#include "rmpcatch/planner/track_memory.hpp"

namespace {

using rmpcatch::AccelerationEnvelope;
using rmpcatch::Vec3;
using namespace rmpcatch::planner;

TEST(Quintic, MeetsItsBoundaryStates) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 100; ++trial) {
    const double x0 = u(rng), v0 = u(rng), a0 = u(rng), x1 = u(rng), v1 = u(rng), a1 = u(rng);
    const double T = 0.2 + std::fabs(u(rng));
    const Quintic q = quinticBetween(x0, v0, a0, x1, v1, a1, T);
    EXPECT_NEAR(q.position(0), x0, 1e-12);
    EXPECT_NEAR(q.velocity(0), v0, 1e-12);
    EXPECT_NEAR(q.acceleration(0), a0, 1e-12);
    EXPECT_NEAR(q.position(T), x1, 1e-9);
    EXPECT_NEAR(q.velocity(T), v1, 1e-9);
    EXPECT_NEAR(q.acceleration(T), a1, 1e-8);
  }
}

TEST(Quintic, DerivativesMatchFiniteDifferences) {
  const Quintic q = quinticBetween(0.3, -1.0, 2.0, 4.0, 1.5, -0.5, 1.7);
  const double h = 1e-5;
  for (double tau : {0.1, 0.5, 0.9, 1.3, 1.6}) {
    EXPECT_NEAR(q.velocity(tau), (q.position(tau + h) - q.position(tau - h)) / (2 * h), 1e-7);
    EXPECT_NEAR(q.acceleration(tau), (q.velocity(tau + h) - q.velocity(tau - h)) / (2 * h), 1e-6);
  }
}

TEST(Quintic, RestToRestIsTheMinimumJerkProfile) {
  // From rest to rest over distance D in T: x = D (10 s³ − 15 s⁴ + 6 s⁵), s = τ/T;
  // its peak acceleration is 10 D / (√3 T²).
  const double D = 2.0, T = 1.5;
  const Quintic q = quinticBetween(0, 0, 0, D, 0, 0, T);
  for (double s : {0.25, 0.5, 0.75}) {
    EXPECT_NEAR(q.position(s * T), D * (10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5)), 1e-12);
  }
  const double s_peak = 0.5 - std::sqrt(3.0) / 6.0;
  EXPECT_NEAR(q.acceleration(s_peak * T), 10.0 * D / (std::sqrt(3.0) * T * T), 1e-9);
}

AccelerationEnvelope envelope() {
  AccelerationEnvelope e;  // 1.53 kg, thrust 3.6-32.4 N, 45°
  return e;
}

TEST(Strike, FitsOnlyInsideTheEnvelope) {
  const AccelerationEnvelope env = envelope();
  // 1 m sideways in 2 s: gentle. 10 m in 0.5 s: far beyond any tilt.
  const Primitive gentle = primitiveBetween(Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3(1, 0, 0), Vec3::Zero(),
                                            Vec3::Zero(), 2.0);
  const Primitive hard = primitiveBetween(Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3(10, 0, 0), Vec3::Zero(),
                                          Vec3::Zero(), 0.5);
  EXPECT_TRUE(primitiveFits(gentle, env, -1e9, 20));
  EXPECT_FALSE(primitiveFits(hard, env, -1e9, 20));
  // The floor: a primitive that dips below it does not fit.
  const Primitive dip = primitiveBetween(Vec3::Zero(), Vec3(0, 0, -2), Vec3::Zero(), Vec3::Zero(), Vec3::Zero(),
                                         Vec3::Zero(), 2.0);
  EXPECT_FALSE(primitiveFits(dip, env, -0.1, 20));
  EXPECT_TRUE(primitiveFits(dip, env, -5.0, 20));
}

TEST(Strike, FindsTheEarliestFittingTimeAndEndsInTheCaptureState) {
  const AccelerationEnvelope env = envelope();
  // A target 3 m above, 2 m ahead, flying +x at 2 m/s.
  const Vec3 p0(0, 0, 3), v0(2, 0, 0);
  const TargetFuture target = [&](double t, Vec3& p, Vec3& v, Vec3& a) {
    p = Vec3(2, 0, 3) + v0 * t + p0 - Vec3(0, 0, 3);
    v = v0;
    a.setZero();
  };
  StrikeSettings s;
  s.horizon_s = 3.0, s.min_s = 0.2, s.step_s = 0.05, s.gap_m = 0.3, s.rise_mps = 1.0;
  const Strike st = findStrike(0.0, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), target, 0.12, -1e9, env, s);
  ASSERT_TRUE(st.found);
  const double T = st.primitive.T;
  Vec3 pt, vt, at;
  target(T, pt, vt, at);
  EXPECT_LT((st.primitive.position(T) - (pt - Vec3(0, 0, 0.42))).norm(), 1e-9);
  EXPECT_LT((st.primitive.velocity(T) - (vt + Vec3(0, 0, 1.0))).norm(), 1e-9);
  // The earliest: one step sooner does not fit.
  const Primitive sooner = primitiveBetween(Vec3::Zero(), Vec3::Zero(), Vec3::Zero(),
                                            [&] {
                                              Vec3 p, v, a;
                                              target(T - s.step_s, p, v, a);
                                              return Vec3(p - Vec3(0, 0, 0.42));
                                            }(),
                                            v0 + Vec3(0, 0, 1.0), Vec3::Zero(), T - s.step_s);
  EXPECT_FALSE(primitiveFits(sooner, env, -1e9, s.samples));
  // No sooner than the feasibility bound allows (a point mass with the same envelope).
  const PointMassLimits lim = limitsOf(env, 1e300, 1e300);
  CaptureSet cap;
  cap.radius_m = 0.01, cap.height_m = {0.41, 0.43}, cap.relative_speed_max_mps = 1.01, cap.rising = true;
  bool bound_ok = false;
  for (double t = 0.0; t <= T + 1e-9; t += 0.01) {
    Vec3 p, v, a;
    target(t, p, v, a);
    if (captureReachable(lim, cap, 0.0, Vec3::Zero(), Vec3::Zero(), {t, p, v})) bound_ok = true;
  }
  EXPECT_TRUE(bound_ok) << "a strike at " << T << " s is sooner than the bound allows";
}

TEST(Strike, NoneWhenTheTargetOutrunsTheHorizon) {
  const AccelerationEnvelope env = envelope();
  const TargetFuture away = [](double t, Vec3& p, Vec3& v, Vec3& a) {
    v = Vec3(30, 0, 0);  // faster than any reachable state within the horizon
    p = Vec3(20, 0, 5) + v * t;
    a.setZero();
  };
  StrikeSettings s;
  s.horizon_s = 1.5;
  EXPECT_FALSE(findStrike(0.0, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), away, 0.12, -1e9, env, s).found);
  s.horizon_s = 0.0;  // off
  const TargetFuture still = [](double, Vec3& p, Vec3& v, Vec3& a) {
    p = Vec3(0, 0, 2), v.setZero(), a.setZero();
  };
  EXPECT_FALSE(findStrike(0.0, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), still, 0.12, -1e9, env, s).found);
}

// A target lapping a circle of radius 5 m at 5 m/s (period 2π s).
void circle(double t, Vec3& p, Vec3& v) {
  p = Vec3(5 * std::cos(t), 5 * std::sin(t), 3);
  v = Vec3(-5 * std::sin(t), 5 * std::cos(t), 0);
}

TEST(TrackMemory, ReplaysTheLastLapOfARepeatedPath) {
  TrackMemoryParams mp;
  mp.length_s = 30.0, mp.min_age_s = 3.0, mp.match_m = 1.0, mp.match_mps = 1.0;
  TrackMemory mem(mp);
  const double lap = 2.0 * M_PI;
  for (double t = 0.0; t < lap + 1.0; t += 0.1) {
    Vec3 p, v;
    circle(t, p, v);
    mem.add(t, p, v);
  }
  // Before a lap is remembered there is nothing to match; after it, the present
  // matches the same place one lap ago, and the replay predicts the circle.
  Vec3 p, v;
  circle(2.0, p, v);
  const double t_now = lap + 1.0;
  circle(t_now, p, v);
  const TrackMatch m = mem.match(t_now, p, v);
  ASSERT_TRUE(m.found);
  EXPECT_NEAR(m.t_s, 1.0, 0.051);
  TargetPrediction pred;
  pred.valid = true, pred.t_s = t_now, pred.p_world = p, pred.v_world = v;
  pred.memory = &mem, pred.replay = m;
  for (double ahead : {0.5, 1.5, 2.5}) {
    Vec3 p_true, v_true;
    circle(t_now + ahead, p_true, v_true);
    if (ahead <= m.span_s) {
      EXPECT_LT((pred.positionAt(t_now + ahead) - p_true).norm(), 0.3) << ahead;
      EXPECT_LT((pred.velocityAt(t_now + ahead) - v_true).norm(), 0.3) << ahead;
    }
  }
  // Constant velocity would be metres off at 1.5 s; the replay's acceleration is centripetal.
  Vec3 p15, v15;
  circle(t_now + 1.5, p15, v15);
  EXPECT_GT((p + 1.5 * v - p15).norm(), 4.0);
  EXPECT_NEAR(pred.accelerationAt(t_now + 0.5).norm(), 5.0, 0.3);
}

TEST(TrackMemory, NoMatchFarFromThePastOrTooRecent) {
  TrackMemoryParams mp;
  mp.length_s = 30.0, mp.min_age_s = 3.0, mp.match_m = 1.0, mp.match_mps = 1.0;
  TrackMemory mem(mp);
  for (double t = 0.0; t < 4.0; t += 0.1) {
    Vec3 p, v;
    circle(t, p, v);
    mem.add(t, p, v);
  }
  Vec3 p, v;
  circle(3.9, p, v);
  EXPECT_FALSE(mem.match(3.9, p, v).found) << "its own last 3 s are not a past";
  EXPECT_FALSE(mem.match(3.9, Vec3(0, 0, 3), v).found) << "the circle's centre is no place it has been";
  circle(0.5, p, v);
  EXPECT_FALSE(mem.match(3.9, p, -v).found) << "the same place flown the other way";
  EXPECT_TRUE(mem.match(3.9, p, v).found);
  TrackMemory off;  // length 0: keeps nothing
  off.add(0.0, p, v);
  EXPECT_EQ(off.size(), 0u);
}

}  // namespace

namespace rmpcatch::planner {
namespace {

TEST(TrackMemory, PrefersTheMoreRecentLap) {
  TrackMemoryParams mp;
  mp.length_s = 60.0, mp.min_age_s = 3.0, mp.match_m = 1.0, mp.match_mps = 1.0;
  TrackMemory mem(mp);
  const double lap = 2.0 * M_PI;
  const double t_now = 2.0 * lap + 1.0;
  for (double t = 0.0; t < t_now; t += 0.1) {
    Vec3 p, v;
    circle(t, p, v);
    mem.add(t, p, v);
  }
  // The same place was flown one and two laps ago, equally well: the match is the last lap.
  Vec3 p, v;
  circle(t_now, p, v);
  const TrackMatch m = mem.match(t_now, p, v);
  ASSERT_TRUE(m.found);
  EXPECT_NEAR(m.t_s, lap + 1.0, 0.11);
}

}  // namespace
}  // namespace rmpcatch::planner
