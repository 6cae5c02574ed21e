#pragma once
// The physical description of a multirotor that the controller needs. The sim
// layer fills it from the loaded MJCF model (the model is the one source of
// truth for mass, inertia and rotor layout), so controller and physics agree.
#include <vector>

#include "rmpcatch/common/types.hpp"

namespace rmpcatch {

struct Rotor {
  Vec3 position_body = Vec3::Zero();  ///< rotor centre in body frame, m
  double spin = 1.0;     ///< +1: reaction yaw moment +k*thrust about body z; -1: the opposite
};

struct VehicleParams {
  double mass_kg = 1.53;
  Mat3 inertia_body = Mat3::Identity();   ///< about the centre of mass, kg m^2
  std::vector<Rotor> rotors;              ///< thrust acts along body +z
  double yaw_moment_coeff_m = 0.016;      ///< yaw moment = coeff * thrust, N m per N
  double rotor_thrust_min_n = 0.0;
  double rotor_thrust_max_n = 6.0;
  double gravity_mps2 = 9.81;
};

}  // namespace rmpcatch
