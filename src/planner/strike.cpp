#include "rmpcatch/planner/strike.hpp"

#include <cmath>

namespace rmpcatch::planner {

double Quintic::position(double tau) const {
  double x = 0.0;
  for (int k = 5; k >= 0; --k) x = x * tau + c[static_cast<std::size_t>(k)];
  return x;
}

double Quintic::velocity(double tau) const {
  double x = 0.0;
  for (int k = 5; k >= 1; --k) x = x * tau + k * c[static_cast<std::size_t>(k)];
  return x;
}

double Quintic::acceleration(double tau) const {
  double x = 0.0;
  for (int k = 5; k >= 2; --k) x = x * tau + k * (k - 1) * c[static_cast<std::size_t>(k)];
  return x;
}

Quintic quinticBetween(double x0, double v0, double a0, double x1, double v1, double a1, double T) {
  // x(τ) = x0 + v0 τ + a0 τ²/2 + c3 τ³ + c4 τ⁴ + c5 τ⁵; the end conditions give
  // (with the residuals dx, dv, da of the first three terms at T) the closed form
  // of the 3 x 3 system [T³ T⁴ T⁵; 3T² 4T³ 5T⁴; 6T 12T² 20T³] c = (dx, dv, da).
  const double dx = x1 - (x0 + v0 * T + 0.5 * a0 * T * T);
  const double dv = v1 - (v0 + a0 * T);
  const double da = a1 - a0;
  const double T2 = T * T, T3 = T2 * T;
  Quintic q;
  q.c = {x0,
         v0,
         0.5 * a0,
         (10.0 * dx - 4.0 * dv * T + 0.5 * da * T2) / T3,
         (-15.0 * dx + 7.0 * dv * T - da * T2) / (T3 * T),
         (6.0 * dx - 3.0 * dv * T + 0.5 * da * T2) / (T3 * T2)};
  return q;
}

Vec3 Primitive::position(double tau) const {
  return {axis[0].position(tau), axis[1].position(tau), axis[2].position(tau)};
}
Vec3 Primitive::velocity(double tau) const {
  return {axis[0].velocity(tau), axis[1].velocity(tau), axis[2].velocity(tau)};
}
Vec3 Primitive::acceleration(double tau) const {
  return {axis[0].acceleration(tau), axis[1].acceleration(tau), axis[2].acceleration(tau)};
}

Primitive primitiveBetween(const Vec3& p0, const Vec3& v0, const Vec3& a0, const Vec3& p1, const Vec3& v1,
                           const Vec3& a1, double T) {
  Primitive prim;
  prim.T = T;
  for (int i = 0; i < 3; ++i)
    prim.axis[static_cast<std::size_t>(i)] = quinticBetween(p0(i), v0(i), a0(i), p1(i), v1(i), a1(i), T);
  return prim;
}

bool primitiveFits(const Primitive& prim, const AccelerationEnvelope& envelope, double z_floor_m, int samples) {
  for (int k = 0; k <= samples; ++k) {
    const double tau = prim.T * k / samples;
    if (!envelope.contains(prim.acceleration(tau))) return false;
    if (prim.axis[2].position(tau) < z_floor_m) return false;
  }
  return true;
}

Strike findStrike(double t0_s, const Vec3& p0, const Vec3& v0, const Vec3& a0, const TargetFuture& target,
                  double capture_height_m, double z_floor_m, const AccelerationEnvelope& envelope,
                  const StrikeSettings& s) {
  Strike out;
  out.t0_s = t0_s;
  if (!(s.horizon_s > 0.0) || !(s.step_s > 0.0)) return out;
  const Vec3 below(0.0, 0.0, capture_height_m + s.gap_m);
  const Vec3 rise(0.0, 0.0, s.rise_mps);
  const int n = static_cast<int>(std::floor((s.horizon_s - s.min_s) / s.step_s + 1e-9));
  for (int k = 0; k <= n; ++k) {
    const double T = s.min_s + k * s.step_s;
    Vec3 pt, vt, at;
    target(t0_s + T, pt, vt, at);
    const Primitive prim = primitiveBetween(p0, v0, a0, pt - below, vt + rise, at, T);
    if (primitiveFits(prim, envelope, z_floor_m, s.samples)) {
      out.found = true;
      out.primitive = prim;
      return out;
    }
  }
  return out;
}

}  // namespace rmpcatch::planner
