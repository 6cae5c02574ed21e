#pragma once
// Aerodynamic forces on the carrier (issue 10; equations, parameters and their
// sources in docs/DYNAMICS.md). Pure functions of the state, the wind and the
// rotor thrusts: no MuJoCo, so they are tested against hand-derived cases.
//
//   rotor drag (RotorS, "rotor drag"): each rotor i turning at |ω_i| feels
//       F_i = −|ω_i| λ v⊥_i,   v⊥_i = airspeed of its hub with the component
//       along the rotor axis (body z) removed, λ = rotor_drag_coeff;
//       applied at the hub, so it also gives a moment r_i × F_i;
//   body drag (parasitic, quadratic; RotorPy's form):
//       F = −diag(c) |v_a| v_a   in body axes, at the centre of mass;
// where v_a = v − w is the airspeed (carrier velocity minus wind) and ω_i is
// the rotor speed that gives its thrust: T_i = k_T ω_i².
#include <array>
#include <vector>

#include "rmpcatch/common/types.hpp"
#include "rmpcatch/common/vehicle.hpp"

namespace rmpcatch::sim {

struct AeroParams {
  bool enabled = false;                      ///< off: no aerodynamic force at all (the thesis world)
  double rotor_drag_coeff = 8.06428e-5;      ///< λ, N per (rad/s · m/s) (RotorS firefly)
  double thrust_coeff = 8.54858e-6;          ///< k_T, N per (rad/s)² (RotorS firefly), to get ω from thrust
  Vec3 body_drag_coeff = Vec3(0.02, 0.02, 0.05);  ///< c per body axis, N per (m/s)² (ours, docs/DYNAMICS.md)
};

/// A force and moment on the carrier's centre of mass.
struct Wrench {
  Vec3 force_world = Vec3::Zero();
  Vec3 torque_world = Vec3::Zero();
};

/// The aerodynamic wrench on a carrier in state `s` (true state) in wind
/// `wind_world`, with rotor thrusts thrust_n[0..count) (after the motor lag).
Wrench aerodynamicWrench(const AeroParams& p, const VehicleParams& vehicle, const CarrierState& s,
                         const Vec3& wind_world, const double* thrust_n, std::size_t count);

/// Vertical terminal speed of the carrier falling with its rotors stopped
/// (only body drag acts): sqrt(m g / c_z). Used by tests and docs.
double fallingTerminalSpeed(const AeroParams& p, const VehicleParams& vehicle);

}  // namespace rmpcatch::sim
