#pragma once
// The feasibility bound of a capture: could a point mass with the airframe's
// envelope and perfect knowledge of the target's future be in a capture state
// (below the target, inside the net ring, rising at most the capture speed
// relative to it) at some time before the flight ends? Maths only (Eigen).
//
// Exact for one axis: a double integrator x'' = u, -decel <= u <= accel,
// |v| <= V, from (x0, v0) reaches at time T exactly the states (x, w) with w in
// [v0 - decel T, v0 + accel T] and x between the two bang-bang extremes
//   x_max(w) = x0 + integral_0^T min(v0 + accel t, V, w + decel (T - t)) dt,
//   x_min(w) = x0 + integral_0^T max(v0 - decel t, -V, w - accel (T - t)) dt
// (the pointwise fastest and slowest velocity profiles that still end at w; both
// are feasible, and every feasible profile lies between them). Both are
// nondecreasing in w, x_max concave and x_min convex, so whether a box of
// positions x velocities is reachable is decided by one bisection.
//
// In three dimensions the bound is an OUTER one: the axes are decoupled (the
// horizontal acceleration disk |a_h| <= H becomes the square |a_x|, |a_y| <= H
// with H the largest horizontal acceleration the envelope allows at any
// vertical acceleration; the ring disk and the relative-speed ball become
// boxes; the acceleration lag and the ground are ignored). So a time it calls
// infeasible is infeasible for every pilot of this airframe; a time it calls
// feasible may, by the relaxation, still be out of reach (docs/METRICS.md).
#include <vector>

#include "rmpcatch/common/envelope.hpp"
#include "rmpcatch/common/types.hpp"

namespace rmpcatch::planner {

/// Bounds of a 1-D double integrator. All positive; speed_max_mps may be infinite.
struct AxisLimits {
  double accel_max_mps2 = 1.0;  ///< largest acceleration along +x
  double decel_max_mps2 = 1.0;  ///< largest acceleration along -x, as a positive number
  double speed_max_mps = 1e300; ///< |v| <= this
};

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

/// The furthest position reachable at time T >= 0 ending with velocity w (w must
/// be reachable: v0 - decel T <= w <= v0 + accel T, |w| <= V; |v0| <= V).
double furthestAt(double x0, double v0, double w, double T, const AxisLimits& lim);
/// The nearest such position (the mirror image of furthestAt).
double nearestAt(double x0, double v0, double w, double T, const AxisLimits& lim);

/// Can the 1-D double integrator be at a position in X with a velocity in W at
/// exactly time T (>= 0)? Exact; `tol_m` widens X (round-off).
bool reachableAt(double x0, double v0, double T, const AxisLimits& lim, Interval X, Interval W, double tol_m = 1e-9);

/// The point mass of the bound: per-axis limits derived from the envelope and
/// a horizontal and vertical speed limit.
struct PointMassLimits {
  AxisLimits horizontal;  ///< each of x and y
  AxisLimits vertical;    ///< accel = up, decel = down
};

/// Limits of the envelope: H = (T_max / m) sin(tilt) (the largest horizontal
/// acceleration at any vertical one), up = T_max / m - g, down = g - T_min / m;
/// speeds as given (infinite: none).
PointMassLimits limitsOf(const AccelerationEnvelope& env, double horizontal_speed_max_mps,
                         double vertical_speed_max_mps);

/// What a capture state is (the flight's catch rule): the target horizontally
/// within `radius_m` of the carrier (each axis, in the bound), its height above
/// the carrier in `height_m`, and the carrier's velocity within
/// `relative_speed_max_mps` of the target's in each component (infinite: any),
/// rising relative to it when `rising`. Net rule: {ring radius, [net height,
/// net height], capture_speed_max_mps, rising}; box rule: {catch_horizontal_m,
/// [-catch_vertical_m, catch_vertical_m], any, not rising}.
struct CaptureSet {
  double radius_m = 0.32;
  Interval height_m{0.12, 0.12};
  double relative_speed_max_mps = 3.0;
  bool rising = true;
};

/// One sample of the target's (known) future.
struct TargetSample {
  double t_s = 0.0;
  Vec3 p_world = Vec3::Zero();
  Vec3 v_world = Vec3::Zero();
};

struct Feasibility {
  bool feasible = false;
  double earliest_s = 0.0;  ///< first sample time at which a capture state is reachable (NaN if none)
};

/// Is a capture state of the target sample `s` reachable from the carrier's
/// (p0, v0) at t0_s, at the sample's time (s.t_s >= t0_s)?
bool captureReachable(const PointMassLimits& limits, const CaptureSet& capture, double t0_s, const Vec3& p0,
                      const Vec3& v0, const TargetSample& s);

/// Scans the target's samples (increasing t_s, from t0_s on) for the first time
/// a capture state is reachable from the carrier's (p0, v0) at t0_s. The
/// resolution is the samples' spacing.
Feasibility captureFeasibility(const PointMassLimits& limits, const CaptureSet& capture, double t0_s, const Vec3& p0,
                               const Vec3& v0, const std::vector<TargetSample>& target);

}  // namespace rmpcatch::planner
