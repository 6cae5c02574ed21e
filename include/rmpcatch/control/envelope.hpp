#pragma once
// What accelerations the airframe and its controller can deliver: the thrust
// vector m (a + g e_z) must stay within the collective thrust limits and the
// tilt limit of the tracking controller (cascade.hpp ThrustLimits). Pilots are
// told this envelope; the flight metrics compare plans against it.
#include "rmpcatch/common/types.hpp"
#include "rmpcatch/common/vehicle.hpp"
#include "rmpcatch/control/cascade.hpp"

namespace rmpcatch::control {

struct AccelerationEnvelope {
  double mass_kg = 1.53;
  double gravity_mps2 = 9.81;
  double thrust_min_n = 0.0;     ///< collective thrust limits, N
  double thrust_max_n = 0.0;
  double max_tilt_rad = 0.0;     ///< thrust vector from world +z
  /// Largest vertical acceleration upwards (thrust at its limit, level): T_max/m - g.
  double up_max_mps2() const { return thrust_max_n / mass_kg - gravity_mps2; }
  /// Largest downward acceleration (thrust at its minimum): g - T_min/m.
  double down_max_mps2() const { return gravity_mps2 - thrust_min_n / mass_kg; }
  /// Largest horizontal acceleration holding altitude: min(g tan(tilt), sqrt((T_max/m)² - g²)).
  double horizontal_max_mps2() const;
  /// Can acceleration `a_world` (no gravity) be produced? |f| ≤ T_max, f_z ≥ T_min
  /// (vertical part, as the controller limits it) and the tilt limit, f = m (a + g e_z).
  bool contains(const Vec3& a_world, double tolerance = 1e-9) const;
};

AccelerationEnvelope envelopeOf(const VehicleParams& vehicle, const ThrustLimits& limits);

}  // namespace rmpcatch::control
