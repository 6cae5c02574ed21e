#pragma once
// What accelerations the airframe and its controller can deliver: the thrust
// vector m (a + g e_z) must stay within the collective thrust limits and the
// tilt limit of the tracking controller. Pilots are told this envelope
// (control::envelopeOf builds it from the loaded model and the controller);
// planners keep their plans inside it and the flight metrics compare plans with it.
#include "rmpcatch/common/types.hpp"

namespace rmpcatch {

struct AccelerationEnvelope {
  double mass_kg = 1.53;
  double gravity_mps2 = 9.81;
  double thrust_min_n = 0.1 * 36.0;  ///< collective thrust limits, N
  double thrust_max_n = 0.9 * 36.0;
  double max_tilt_rad = 0.7853981633974483;  ///< thrust vector from world +z
  /// Largest vertical acceleration upwards (thrust at its limit, level): T_max/m - g.
  double up_max_mps2() const { return thrust_max_n / mass_kg - gravity_mps2; }
  /// Largest downward acceleration (thrust at its minimum): g - T_min/m.
  double down_max_mps2() const { return gravity_mps2 - thrust_min_n / mass_kg; }
  /// Largest horizontal acceleration holding altitude: min(g tan(tilt), sqrt((T_max/m)² - g²)).
  double horizontal_max_mps2() const { return horizontalMaxAt(0.0); }
  /// Largest horizontal acceleration with vertical acceleration a_z.
  double horizontalMaxAt(double a_z_mps2) const;
  /// Can acceleration `a_world` (no gravity) be produced? |f| ≤ T_max, f_z ≥ T_min
  /// and the tilt limit, f = m (a + g e_z).
  bool contains(const Vec3& a_world, double tolerance = 1e-9) const;
  /// The acceleration of the envelope nearest `a_world` with the vertical part
  /// kept first (altitude safety), as the controller limits its thrust vector:
  /// a_z into [-down_max, up_max], then the horizontal part shortened.
  Vec3 clamp(const Vec3& a_world) const;
};

}  // namespace rmpcatch
