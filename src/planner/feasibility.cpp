#include "rmpcatch/planner/feasibility.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rmpcatch::planner {

double furthestAt(double x0, double v0, double w, double T, const AxisLimits& lim) {
  const double a = lim.accel_max_mps2, d = lim.decel_max_mps2, V = lim.speed_max_mps;
  // The profile min(v0 + a t, V, w + d (T - t)): its uncapped peak solves
  // (v_p - v0)/a + (v_p - w)/d = T.
  const double v_peak = (a * d * T + d * v0 + a * w) / (a + d);
  if (v_peak <= V) {
    const double t1 = std::max(0.0, (v_peak - v0) / a), t3 = std::max(0.0, (v_peak - w) / d);
    return x0 + 0.5 * (v0 + v_peak) * t1 + 0.5 * (v_peak + w) * t3;
  }
  const double t1 = std::max(0.0, (V - v0) / a), t3 = std::max(0.0, (V - w) / d);
  const double t2 = std::max(0.0, T - t1 - t3);
  return x0 + 0.5 * (v0 + V) * t1 + V * t2 + 0.5 * (V + w) * t3;
}

double nearestAt(double x0, double v0, double w, double T, const AxisLimits& lim) {
  const AxisLimits mirrored{lim.decel_max_mps2, lim.accel_max_mps2, lim.speed_max_mps};
  return -furthestAt(-x0, -v0, -w, T, mirrored);
}

bool reachableAt(double x0, double v0, double T, const AxisLimits& lim, Interval X, Interval W, double tol_m) {
  const double V = lim.speed_max_mps;
  v0 = std::clamp(v0, -V, V);
  const double w_lo = std::max({W.lo, v0 - lim.decel_max_mps2 * T, -V});
  const double w_hi = std::min({W.hi, v0 + lim.accel_max_mps2 * T, V});
  if (!(w_lo <= w_hi)) return false;
  const double x_lo = X.lo - tol_m, x_hi = X.hi + tol_m;
  if (furthestAt(x0, v0, w_hi, T, lim) < x_lo) return false;
  // The smallest final velocity that still reaches X.lo (furthestAt is
  // nondecreasing in w); nearestAt is nondecreasing too, so it is the best
  // chance of also staying below X.hi.
  double lo = w_lo, hi = w_hi;
  if (furthestAt(x0, v0, lo, T, lim) >= x_lo) {
    hi = lo;
  } else {
    for (int i = 0; i < 200 && hi - lo > 1e-13 * std::max(1.0, std::fabs(hi)); ++i) {
      const double mid = 0.5 * (lo + hi);
      (furthestAt(x0, v0, mid, T, lim) >= x_lo ? hi : lo) = mid;
    }
  }
  return nearestAt(x0, v0, hi, T, lim) <= x_hi;
}

PointMassLimits limitsOf(const AccelerationEnvelope& env, double horizontal_speed_max_mps,
                         double vertical_speed_max_mps) {
  PointMassLimits l;
  const double thrust_accel = env.thrust_max_n / env.mass_kg;
  const double h = thrust_accel * std::sin(env.max_tilt_rad);
  l.horizontal = {h, h, horizontal_speed_max_mps};
  l.vertical = {env.up_max_mps2(), env.down_max_mps2(), vertical_speed_max_mps};
  return l;
}

bool captureReachable(const PointMassLimits& limits, const CaptureSet& capture, double t0_s, const Vec3& p0,
                      const Vec3& v0, const TargetSample& s) {
  const double r = capture.radius_m, c = capture.relative_speed_max_mps;
  const double T = s.t_s - t0_s;
  if (!(T >= 0.0)) return false;
  for (int i = 0; i < 2; ++i) {
    if (!reachableAt(p0[i], v0[i], T, limits.horizontal, {s.p_world[i] - r, s.p_world[i] + r},
                     {s.v_world[i] - c, s.v_world[i] + c})) {
      return false;
    }
  }
  const double vz = s.v_world.z();
  return reachableAt(p0.z(), v0.z(), T, limits.vertical,
                     {s.p_world.z() - capture.height_m.hi, s.p_world.z() - capture.height_m.lo},
                     {capture.rising ? vz : vz - c, vz + c});
}

Feasibility captureFeasibility(const PointMassLimits& limits, const CaptureSet& capture, double t0_s, const Vec3& p0,
                               const Vec3& v0, const std::vector<TargetSample>& target) {
  Feasibility f;
  f.earliest_s = std::numeric_limits<double>::quiet_NaN();
  for (const TargetSample& s : target) {
    if (s.t_s >= t0_s && captureReachable(limits, capture, t0_s, p0, v0, s)) {
      f.feasible = true;
      f.earliest_s = s.t_s;
      return f;
    }
  }
  return f;
}

}  // namespace rmpcatch::planner
