#pragma once
// The reference airframe, RotorS "firefly", built from the published values
// (../shared/NOTES-mujoco-osmesa.md) rather than from the MJCF: for tests of
// the control layer without MuJoCo, and as a cross-check of the MJCF-derived
// VehicleParams.
#include "rmpcatch/common/vehicle.hpp"

namespace rmpcatch::control {

/// Mass 1.5 kg + 6 x 5 g rotors, inertia diag(0.0347563, 0.0458929, 0.0977)
/// kg m², rotor k at angle 30° + k 60° on a 0.215 m arm. Propellers alternate
/// ccw, cw, ... starting at 30° (front-left); a ccw propeller (seen from above)
/// pushes the body clockwise, so rotor 0 has spin -1 (reaction moment
/// -0.016 m x thrust about body z). Thrust 0..6 N per rotor, g = 9.81 m/s².
VehicleParams fireflyVehicle();

}  // namespace rmpcatch::control
