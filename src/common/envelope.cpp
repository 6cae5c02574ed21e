#include "rmpcatch/common/envelope.hpp"

#include <algorithm>
#include <cmath>

namespace rmpcatch {

double AccelerationEnvelope::horizontalMaxAt(double a_z) const {
  const double fz = a_z + gravity_mps2;  // vertical thrust per mass
  if (!(fz > 0.0)) return 0.0;
  const double a_thrust = thrust_max_n / mass_kg;
  const double by_thrust = a_thrust > fz ? std::sqrt(a_thrust * a_thrust - fz * fz) : 0.0;
  return std::min(fz * std::tan(max_tilt_rad), by_thrust);
}

bool AccelerationEnvelope::contains(const Vec3& a, double tol) const {
  const Vec3 f = mass_kg * (a + Vec3(0, 0, gravity_mps2));
  if (f.norm() > thrust_max_n * (1.0 + tol)) return false;
  if (f.z() < thrust_min_n * (1.0 - tol)) return false;
  return f.head<2>().norm() <= f.z() * std::tan(max_tilt_rad) * (1.0 + tol) + tol;
}

Vec3 AccelerationEnvelope::clamp(const Vec3& a) const {
  Vec3 out = a;
  out.z() = std::clamp(a.z(), -down_max_mps2(), up_max_mps2());
  const double h = out.head<2>().norm();
  const double h_max = horizontalMaxAt(out.z());
  if (h > h_max && h > 0.0) out.head<2>() *= h_max / h;
  return out;
}

}  // namespace rmpcatch
