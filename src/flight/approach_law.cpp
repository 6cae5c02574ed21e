#include "rmpcatch/flight/approach_law.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rmpcatch::flight {

namespace {

// Steady level flight at airspeed v and pitch θ (thrust T along body z, tilted
// forward by θ): the world-x force left over after drag, with T chosen so the
// vertical forces balance (a fixed point: ω depends on T). NaN when T exceeds
// t_max or does not converge.
double surplusForce(const sim::AeroParams& a, const VehicleParams& veh, double theta, double v, double t_max) {
  const double n = static_cast<double>(veh.rotors.size());
  const double c = std::cos(theta), s = std::sin(theta);
  const double cx = a.body_drag_coeff.x(), cz = a.body_drag_coeff.z();
  const double weight = veh.mass_kg * veh.gravity_mps2;
  // Airspeed in body axes: (v c, 0, v s); drag along body x: rotor n ω λ v c + body cx v² c;
  // along body z: body cz v² s. World: body x = (c, 0, −s), body z = (s, 0, c).
  double T = weight / c;
  for (int i = 0; i < 100; ++i) {
    const double omega = std::sqrt(std::max(T, 0.0) / n / a.thrust_coeff);
    const double dx = n * omega * a.rotor_drag_coeff * v * c + cx * v * v * c;
    const double dz = cz * v * v * s;
    const double next = (weight - dx * s + dz * c) / c;
    if (std::fabs(next - T) < 1e-12) {
      T = next;
      break;
    }
    T = next;
  }
  if (!(T <= t_max) || !(T > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  const double omega = std::sqrt(T / n / a.thrust_coeff);
  const double dx = n * omega * a.rotor_drag_coeff * v * c + cx * v * v * c;
  const double dz = cz * v * v * s;
  return T * s - dx * c - dz * s;
}

}  // namespace

double levelTopSpeed_mps(const sim::AeroParams& a, const VehicleParams& veh, const AccelerationEnvelope& env) {
  if (!a.enabled || (a.rotor_drag_coeff <= 0.0 && a.body_drag_coeff.x() <= 0.0)) {
    return std::numeric_limits<double>::infinity();
  }
  double best = 0.0;
  constexpr int kAngles = 400;
  for (int i = 1; i <= kAngles; ++i) {
    const double theta = env.max_tilt_rad * i / kAngles;
    // The surplus falls with v (drag grows); bisect its zero.
    double lo = 0.0, hi = 1.0;
    while (hi < 1e3 && surplusForce(a, veh, theta, hi, env.thrust_max_n) > 0.0) hi *= 2.0;
    if (!(surplusForce(a, veh, theta, lo, env.thrust_max_n) > 0.0)) continue;
    for (int k = 0; k < 80; ++k) {
      const double mid = 0.5 * (lo + hi);
      (surplusForce(a, veh, theta, mid, env.thrust_max_n) > 0.0 ? lo : hi) = mid;
    }
    best = std::max(best, lo);
  }
  return best;
}

Trajectory approachTrajectory(const ApproachLimits& lim, const Vec3& p0, const Vec3& v0, const Vec3& goal_p,
                              const Vec3& goal_v, double yaw_rad, double t0_s, double horizon_s, double dt_s) {
  Trajectory tr;
  tr.t_start_s = t0_s;
  tr.dt_s = dt_s;
  const int n = std::max(1, static_cast<int>(std::ceil(horizon_s / dt_s)));
  tr.points.reserve(static_cast<std::size_t>(n) + 1);
  Vec3 p = p0, v = v0;
  for (int i = 0; i <= n; ++i) {
    const double t = dt_s * i;
    const Vec3 e = goal_p + goal_v * t - p;
    const double d = e.norm();
    Vec3 want = goal_v;
    if (d > 1e-9) {
      const double closing = std::min({lim.speed_max_mps, std::sqrt(lim.accel_max_mps2 * d), d / lim.tau_s});
      want += closing * e / d;
    }
    want.z() = goal_v.z() + std::clamp(want.z() - goal_v.z(), -lim.descent_max_mps, lim.climb_max_mps);
    const double h = p.z() - lim.floor_z_m;  // +inf without a floor
    const double a_floor = std::max(lim.accel_max_mps2, lim.floor_accel_max_mps2);
    const double floor_vz = h > 0.0 ? -std::min(std::sqrt(a_floor * h), h / lim.tau_s) : 0.0;
    want.z() = std::max(want.z(), floor_vz);
    if (want.norm() > lim.speed_max_mps) want *= lim.speed_max_mps / want.norm();
    Vec3 a = (want - v) / lim.tau_s;
    if (v.z() < floor_vz) {  // braking a descent onto the floor: vertically at up to a_floor
      a.z() = std::min(a.z(), a_floor);
      const double ah = a.head<2>().norm();
      if (ah > lim.accel_max_mps2) a.head<2>() *= lim.accel_max_mps2 / ah;
    } else if (a.norm() > lim.accel_max_mps2) {
      a *= lim.accel_max_mps2 / a.norm();
    }
    tr.points.push_back(trajectoryPoint(p, v, a, yaw_rad));
    v += a * dt_s;
    p += v * dt_s;
  }
  return tr;
}

}  // namespace rmpcatch::flight
