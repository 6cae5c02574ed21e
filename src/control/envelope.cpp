#include "rmpcatch/control/envelope.hpp"

namespace rmpcatch::control {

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
