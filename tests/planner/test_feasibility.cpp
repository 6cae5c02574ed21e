// The feasibility bound (planner/feasibility.hpp) against hand-solved cases,
// simulated controls (every state a control reaches is in the set), the
// extreme profiles themselves (the set is no larger than reachable), and whole
// targets: one already in the ring, one faster than the airframe, one overhead.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "rmpcatch/planner/feasibility.hpp"

namespace {

using rmpcatch::Vec3;
using namespace rmpcatch::planner;

constexpr double kInf = 1e300;

TEST(Feasibility, RestToRestTakesTheBangBangTime) {
  const AxisLimits lim{1.0, 1.0, kInf};
  // 1 m from rest to rest at 1 m/s²: 1 s accelerating, 1 s braking.
  EXPECT_TRUE(reachableAt(0, 0, 2.0, lim, {1, 1}, {0, 0}));
  EXPECT_FALSE(reachableAt(0, 0, 1.98, lim, {1, 1}, {0, 0}));
  EXPECT_TRUE(reachableAt(0, 0, 3.0, lim, {1, 1}, {0, 0})) << "slower is always possible";
  EXPECT_DOUBLE_EQ(furthestAt(0, 0, 0, 2.0, lim), 1.0);
  EXPECT_DOUBLE_EQ(nearestAt(0, 0, 0, 2.0, lim), -1.0);
}

TEST(Feasibility, ASpeedCapAddsACruise) {
  // V = 0.5: 0.5 s up (0.125 m), 1.5 s at 0.5 m/s (0.75 m), 0.5 s down (0.125 m).
  const AxisLimits lim{1.0, 1.0, 0.5};
  EXPECT_TRUE(reachableAt(0, 0, 2.5, lim, {1, 1}, {0, 0}));
  EXPECT_FALSE(reachableAt(0, 0, 2.48, lim, {1, 1}, {0, 0}));
  EXPECT_NEAR(furthestAt(0, 0, 0, 2.5, lim), 1.0, 1e-12);
}

TEST(Feasibility, AsymmetricLimitsUseEachSide) {
  // Climb h from rest to rest with a up and d down: T* = sqrt(2 h (1/a + 1/d)).
  const double a = 2.0, d = 9.81, h = 1.0;
  const AxisLimits lim{a, d, kInf};
  const double t_star = std::sqrt(2.0 * h * (1.0 / a + 1.0 / d));
  EXPECT_TRUE(reachableAt(0, 0, t_star * (1 + 1e-9), lim, {h, h}, {0, 0}));
  EXPECT_FALSE(reachableAt(0, 0, t_star * (1 - 1e-3), lim, {h, h}, {0, 0}));
  // The same distance downwards swaps the roles: a brakes, d accelerates.
  EXPECT_TRUE(reachableAt(0, 0, t_star * (1 + 1e-9), lim, {-h, -h}, {0, 0}));
  EXPECT_FALSE(reachableAt(0, 0, t_star * (1 - 1e-3), lim, {-h, -h}, {0, 0}));
}

TEST(Feasibility, AVelocityOutOfReachIsUnreachableWhereverThePositionIs) {
  const AxisLimits lim{1.0, 1.0, kInf};
  EXPECT_FALSE(reachableAt(0, 0, 2.0, lim, {-100, 100}, {5, 6}));  // at most 2 m/s after 2 s
  EXPECT_FALSE(reachableAt(0, 10, 1.0, lim, {-100, 100}, {0, 0})); // cannot stop from 10 m/s in 1 s
  EXPECT_TRUE(reachableAt(0, 10, 1.0, lim, {-100, 100}, {9, 9}));
  EXPECT_FALSE(reachableAt(0, 0, 1.0, AxisLimits{1.0, 1.0, 0.5}, {-100, 100}, {0.6, 1.0})) << "above the speed cap";
}

TEST(Feasibility, AFastStartCannotStopShort) {
  // From 5 m/s braking at 1 m/s² for 1 s the carrier covers at least 4.5 m
  // (nearestAt: v = 5 - t), whatever the final velocity in [3, 5].
  const AxisLimits lim{1.0, 1.0, kInf};
  EXPECT_DOUBLE_EQ(nearestAt(0, 5, 4, 1.0, lim), 4.5);
  EXPECT_FALSE(reachableAt(0, 5, 1.0, lim, {0, 4.4}, {3, 5}));
  EXPECT_TRUE(reachableAt(0, 5, 1.0, lim, {0, 4.5}, {3, 5}));
}

// Soundness: simulate random piecewise-constant controls (with the speed cap
// held by the control, as a real vehicle would) and check the state each one
// reaches is in the set.
TEST(Feasibility, EveryStateASimulatedControlReachesIsInTheSet) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const AxisLimits lim{0.5 + 4 * unit(rng), 0.5 + 9 * unit(rng), trial % 2 ? 1.0 + 5 * unit(rng) : kInf};
    const double T = 0.1 + 4 * unit(rng);
    double x = 0.0, v = lim.speed_max_mps < kInf ? (2 * unit(rng) - 1) * lim.speed_max_mps : 4 * unit(rng) - 2;
    const double x0 = x, v0 = v;
    const int segments = 1 + static_cast<int>(rng() % 8);
    const int steps = 4000;
    const double dt = T / steps;
    double u = 0.0;
    for (int k = 0; k < steps; ++k) {
      if (k % (steps / segments) == 0) u = -lim.decel_max_mps2 + (lim.accel_max_mps2 + lim.decel_max_mps2) * unit(rng);
      const double v_next = std::clamp(v + u * dt, -lim.speed_max_mps, lim.speed_max_mps);
      x += 0.5 * (v + v_next) * dt;  // exact for a constant acceleration within the step
      v = v_next;
    }
    ++checked;
    EXPECT_TRUE(reachableAt(x0, v0, T, lim, {x, x}, {v, v}, 1e-9))
        << "trial " << trial << ": x " << x << " v " << v << " not in the set [" << nearestAt(x0, v0, v, T, lim) << ", "
        << furthestAt(x0, v0, v, T, lim) << "]";
  }
  EXPECT_EQ(checked, 400);
}

// Tightness: the extreme profile min(v0 + a t, V, w + d (T - t)) is flown and
// lands on furthestAt; 1 cm beyond it is out of the set.
TEST(Feasibility, TheExtremeProfilesAreFlyableAndNothingBeyondIsInTheSet) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const AxisLimits lim{0.5 + 4 * unit(rng), 0.5 + 9 * unit(rng), trial % 2 ? 1.0 + 5 * unit(rng) : kInf};
    const double T = 0.2 + 4 * unit(rng);
    const double v0 = lim.speed_max_mps < kInf ? (2 * unit(rng) - 1) * lim.speed_max_mps : 4 * unit(rng) - 2;
    const double w_lo = std::max(v0 - lim.decel_max_mps2 * T, -lim.speed_max_mps);
    const double w_hi = std::min(v0 + lim.accel_max_mps2 * T, lim.speed_max_mps);
    const double w = w_lo + (w_hi - w_lo) * unit(rng);
    const int steps = 20000;
    const double dt = T / steps;
    double x = 0.0, v_prev = v0;
    for (int k = 1; k <= steps; ++k) {
      const double t = k * dt;
      const double v = std::min({v0 + lim.accel_max_mps2 * t, lim.speed_max_mps, w + lim.decel_max_mps2 * (T - t)});
      EXPECT_LE(std::fabs(v - v_prev), std::max(lim.accel_max_mps2, lim.decel_max_mps2) * dt * (1 + 1e-9));
      x += 0.5 * (v_prev + v) * dt;
      v_prev = v;
    }
    EXPECT_NEAR(x, furthestAt(0, v0, w, T, lim), 1e-6) << "trial " << trial;
    EXPECT_TRUE(reachableAt(0, v0, T, lim, {x, x}, {w, w}, 1e-6));
    EXPECT_FALSE(reachableAt(0, v0, T, lim, {x + 0.01, x + 0.01}, {w, w}, 0.0)) << "trial " << trial;
  }
}

std::vector<TargetSample> path(double duration_s, double dt_s, const Vec3& p0, const Vec3& v) {
  std::vector<TargetSample> s;
  for (int k = 0; k * dt_s <= duration_s + 1e-12; ++k) s.push_back({k * dt_s, p0 + v * (k * dt_s), v});
  return s;
}

PointMassLimits airframe(double v_h = 15.0) {
  PointMassLimits l;
  l.horizontal = {9.0, 9.0, v_h};
  l.vertical = {2.0, 9.0, kInf};
  return l;
}

TEST(Feasibility, ATargetAlreadyInTheRingAtCaptureHeightIsFeasibleAtOnce) {
  const CaptureSet cap{0.32, {0.12, 0.12}, 3.0, true};
  const auto f = captureFeasibility(airframe(), cap, 0.0, Vec3::Zero(), Vec3::Zero(),
                                    path(5.0, 0.01, Vec3(0.1, 0, 0.12), Vec3::Zero()));
  EXPECT_TRUE(f.feasible);
  EXPECT_DOUBLE_EQ(f.earliest_s, 0.0);
}

TEST(Feasibility, ATargetFasterThanTheAirframesTopSpeedIsNeverFeasible) {
  const CaptureSet cap{0.32, {0.12, 0.12}, 3.0, true};
  // 10 m ahead, flying away at 8 m/s from a carrier whose top speed is 5 m/s:
  // it can never be matched within 3 m/s and never be reached.
  const auto f = captureFeasibility(airframe(5.0), cap, 0.0, Vec3::Zero(), Vec3::Zero(),
                                    path(20.0, 0.01, Vec3(10, 0, 6), Vec3(8, 0, 0)));
  EXPECT_FALSE(f.feasible);
  EXPECT_TRUE(std::isnan(f.earliest_s));
  // At 9 m/s top speed it is caught up with: 1 s to reach 9 m/s (4.5 m), then
  // 1 m/s closing on the 10 m head start less the ring: 9 T - 4.5 = 10 + 8 T - 0.32.
  const auto g = captureFeasibility(airframe(9.0), cap, 0.0, Vec3::Zero(), Vec3::Zero(),
                                    path(20.0, 0.01, Vec3(10, 0, 6), Vec3(8, 0, 0)));
  ASSERT_TRUE(g.feasible);
  EXPECT_GE(g.earliest_s, 14.18 - 1e-9);
  EXPECT_LE(g.earliest_s, 14.19 + 1e-9);
}

TEST(Feasibility, AHoveringTargetOverheadIsReachedInTheHandSolvedClimbTime) {
  // Climb H = 5 m (to the capture height under the target) from rest with
  // 2 m/s² up and 9 m/s² down, arriving at most 3 m/s: accelerate to v_p, brake
  // to 3 m/s. v_p² = (H + c²/2d) / (1/2a + 1/2d), T* = v_p/a + (v_p - c)/d.
  const double a = 2.0, d = 9.0, c = 3.0, H = 5.0;
  const double v_p = std::sqrt((H + c * c / (2 * d)) / (1 / (2 * a) + 1 / (2 * d)));
  const double t_star = v_p / a + (v_p - c) / d;
  const CaptureSet cap{0.32, {0.12, 0.12}, c, true};
  const auto f = captureFeasibility(airframe(), cap, 0.0, Vec3::Zero(), Vec3::Zero(),
                                    path(10.0, 0.001, Vec3(0, 0, H + 0.12), Vec3::Zero()));
  ASSERT_TRUE(f.feasible);
  EXPECT_GE(f.earliest_s, t_star - 1e-9);
  EXPECT_LE(f.earliest_s, t_star + 0.001 + 1e-9);
}

TEST(Feasibility, TheBoxRuleAcceptsAnySpeedInsideTheBox) {
  // A target passing 3 m overhead at 8 m/s: under the net rule's 3 m/s window
  // from a 4.5 m/s airframe never (it cannot come within 3 m/s of 8), under the
  // box rule (any speed) as soon as the carrier can climb into the box under its path.
  const auto target = path(20.0, 0.01, Vec3(-20, 0, 3.0), Vec3(8, 0, 0));
  EXPECT_FALSE(captureFeasibility(airframe(4.5), CaptureSet{0.32, {0.12, 0.12}, 3.0, true}, 0.0, Vec3::Zero(),
                                  Vec3::Zero(), target)
                   .feasible);
  const auto box = captureFeasibility(airframe(4.5), CaptureSet{0.25, {-0.25, 0.25}, kInf, false}, 0.0, Vec3::Zero(),
                                      Vec3::Zero(), target);
  ASSERT_TRUE(box.feasible);
  // It passes x = 0 at 2.5 s; the carrier needs sqrt(2 (2.75) (1/2 + 1/9)) = 1.83 s to climb
  // 2.75 m and could wait there, so the box is reached when the target comes within
  // 0.25 m of x = 0 - or earlier, met on the way: no later than 2.5 - 0.25/8 s.
  EXPECT_LE(box.earliest_s, 2.5 - 0.25 / 8 + 0.01);
}

TEST(Feasibility, EnvelopeLimitsAreTheThrustAndTiltBounds) {
  rmpcatch::AccelerationEnvelope env;  // 1.53 kg, T in [3.6, 32.4] N, 45 deg
  const PointMassLimits l = limitsOf(env, 12.0, kInf);
  EXPECT_NEAR(l.horizontal.accel_max_mps2, 32.4 / 1.53 * std::sin(M_PI / 4), 1e-12);
  EXPECT_NEAR(l.vertical.accel_max_mps2, 32.4 / 1.53 - 9.81, 1e-12);
  EXPECT_NEAR(l.vertical.decel_max_mps2, 9.81 - 3.6 / 1.53, 1e-12);
  EXPECT_GE(l.horizontal.accel_max_mps2, env.horizontal_max_mps2()) << "an outer bound: never below the level-flight limit";
  EXPECT_DOUBLE_EQ(l.horizontal.speed_max_mps, 12.0);
}

}  // namespace
