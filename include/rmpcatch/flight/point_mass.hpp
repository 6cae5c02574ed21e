#pragma once
// The short reference trajectory of the baseline pilots (pn, pursuit, a Python
// pilot's acceleration set point): a point mass integrated from the carrier's
// state under an acceleration law, semi-implicit Euler (v += dt a, then
// p += dt v), the yaw held.
#include <functional>

#include "rmpcatch/common/types.hpp"

namespace rmpcatch::flight {

/// The acceleration (world frame, m/s²) wanted at t_s in state (p_world, v_world).
using AccelerationLaw = std::function<Vec3(double t_s, const Vec3& p_world, const Vec3& v_world)>;

/// Fills `out` with n_points points dt_s apart from t_start_s: point i is the
/// state (p, v) at t_i = t_start_s + i dt_s with a = law(t_i, p, v) and yaw_rad;
/// then v += dt_s a, p += dt_s v. Reuses out's storage.
void rolloutPointMass(double t_start_s, const Vec3& p_world, const Vec3& v_world, double yaw_rad, int n_points,
                      double dt_s, const AccelerationLaw& law, Trajectory& out);

}  // namespace rmpcatch::flight
