#include "rmpcatch/sim/aerodynamics.hpp"

#include <cmath>

namespace rmpcatch::sim {

Wrench aerodynamicWrench(const AeroParams& p, const VehicleParams& vehicle, const CarrierState& s,
                         const Vec3& wind_world, const double* thrust_n, std::size_t count) {
  Wrench w;
  if (!p.enabled) return w;
  const Mat3 R = s.q_world_body.toRotationMatrix();
  const Vec3 va_body = R.transpose() * (s.v_world - wind_world);  // airspeed of the centre of mass
  Vec3 f_body = Vec3::Zero();
  Vec3 tau_body = Vec3::Zero();
  const std::size_t n = std::min(vehicle.rotors.size(), count);
  for (std::size_t i = 0; i < n; ++i) {
    const double thrust = std::max(thrust_n[i], 0.0);
    const double omega = p.thrust_coeff > 0 ? std::sqrt(thrust / p.thrust_coeff) : 0.0;
    const Vec3& r = vehicle.rotors[i].position_body;
    Vec3 v_hub = va_body + s.omega_body.cross(r);
    v_hub.z() = 0.0;  // the part perpendicular to the rotor axis (body z)
    const Vec3 f = -omega * p.rotor_drag_coeff * v_hub;
    f_body += f;
    tau_body += r.cross(f);
  }
  const double speed = va_body.norm();
  f_body -= speed * p.body_drag_coeff.cwiseProduct(va_body);
  w.force_world = R * f_body;
  w.torque_world = R * tau_body;
  return w;
}

double fallingTerminalSpeed(const AeroParams& p, const VehicleParams& vehicle) {
  return std::sqrt(vehicle.mass_kg * vehicle.gravity_mps2 / p.body_drag_coeff.z());
}

}  // namespace rmpcatch::sim
