#include "rmpcatch/control/envelope.hpp"

#include <algorithm>
#include <cmath>

namespace rmpcatch::control {

double AccelerationEnvelope::horizontal_max_mps2() const {
  const double a_thrust = thrust_max_n / mass_kg;
  const double by_thrust = a_thrust > gravity_mps2 ? std::sqrt(a_thrust * a_thrust - gravity_mps2 * gravity_mps2) : 0.0;
  return std::min(gravity_mps2 * std::tan(max_tilt_rad), by_thrust);
}

bool AccelerationEnvelope::contains(const Vec3& a, double tol) const {
  const Vec3 f = mass_kg * (a + Vec3(0, 0, gravity_mps2));
  if (f.norm() > thrust_max_n * (1.0 + tol)) return false;
  if (f.z() < thrust_min_n * (1.0 - tol)) return false;
  return f.head<2>().norm() <= f.z() * std::tan(max_tilt_rad) * (1.0 + tol) + tol;
}

AccelerationEnvelope envelopeOf(const VehicleParams& v, const ThrustLimits& l) {
  AccelerationEnvelope e;
  e.mass_kg = v.mass_kg;
  e.gravity_mps2 = v.gravity_mps2;
  e.thrust_min_n = l.collective_min_n;
  e.thrust_max_n = l.collective_max_n;
  e.max_tilt_rad = l.max_tilt_rad;
  return e;
}

}  // namespace rmpcatch::control
