#include "rmpcatch/control/firefly.hpp"

#include <cmath>

namespace rmpcatch::control {

VehicleParams fireflyVehicle() {
  constexpr double kArm_m = 0.215;
  VehicleParams v;
  v.mass_kg = 1.5 + 6 * 0.005;
  v.inertia_body = Vec3(0.0347563, 0.0458929, 0.0977).asDiagonal();
  v.yaw_moment_coeff_m = 0.016;
  v.rotor_thrust_min_n = 0.0;
  v.rotor_thrust_max_n = 6.0;
  v.gravity_mps2 = 9.81;
  v.rotors.resize(6);
  for (int k = 0; k < 6; ++k) {
    const double angle_rad = (30.0 + 60.0 * k) * M_PI / 180.0;
    Rotor& r = v.rotors[static_cast<std::size_t>(k)];
    r.position_body = Vec3(kArm_m * std::cos(angle_rad), kArm_m * std::sin(angle_rad), 0.0);
    r.spin = (k % 2 == 0) ? -1.0 : 1.0;  // ccw propellers at even k
  }
  return v;
}

}  // namespace rmpcatch::control
