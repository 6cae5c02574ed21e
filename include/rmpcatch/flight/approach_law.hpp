#pragma once
// The engagement's own flight laws (issue 24 item 2; docs/FLIGHT.md "Pad,
// take-off and landing"): maths only, no MuJoCo.
//
// levelTopSpeed_mps: the airframe's drag-limited top speed in level flight.
// approachTrajectory: a reference from the carrier's state towards a goal
// moving at constant velocity, at most a speed, an acceleration and vertical
// speeds, arriving at the goal's velocity (the outward flight under the
// designated track, the return above the pad and the landing descent).
#include <limits>

#include "rmpcatch/common/envelope.hpp"
#include "rmpcatch/common/types.hpp"
#include "rmpcatch/common/vehicle.hpp"
#include "rmpcatch/sim/aerodynamics.hpp"

namespace rmpcatch::flight {

/// The largest steady level airspeed of the airframe in still air: over pitch
/// angles up to env.max_tilt_rad, the speed v at which thrust T along the
/// tilted body z balances weight and the drag of `aero` (rotor drag
/// 6 |ω| λ v⊥ with ω = sqrt(T / 6 / k_T), body drag c |v_a| v_a per body axis;
/// sim/aerodynamics.hpp) with T <= env.thrust_max_n. Infinite with drag off.
double levelTopSpeed_mps(const sim::AeroParams& aero, const VehicleParams& vehicle, const AccelerationEnvelope& env);

struct ApproachLimits {
  double speed_max_mps = 10.0;   ///< |v| of the reference
  double accel_max_mps2 = 4.0;   ///< |a| of the reference
  double climb_max_mps = 3.0;    ///< upward speed relative to the goal's
  double descent_max_mps = 2.0;  ///< downward speed relative to the goal's
  double tau_s = 0.5;            ///< the reference's velocity follows the wanted one at this time constant
  /// The reference stops descending at this height (world z; a soft floor:
  /// the velocity's lag τ carries it a little below, test ApproachLaw.StopsAtItsFloor*): above it
  /// the wanted descent is at most min(sqrt(a_f h), h / tau) at h over it, at
  /// or below it none, with a_f = max(accel_max, floor_accel_max); a reference
  /// descending faster than that brakes vertically at up to a_f (its
  /// horizontal part within accel_max). −∞: no floor.
  double floor_z_m = -std::numeric_limits<double>::infinity();
  double floor_accel_max_mps2 = 0.0;
};

/// A reference of `horizon_s` at `dt_s` from (p0, v0) at t0 towards goal(t) =
/// goal_p + goal_v (t − t0): the wanted velocity is goal_v plus, towards the
/// goal, min(speed_max, sqrt(accel_max · d), d / tau) at distance d (so it
/// brakes at half the acceleration bound), its vertical part relative to the
/// goal within [−descent_max, climb_max], its norm within speed_max; the
/// reference's acceleration (wanted − current) / tau within accel_max,
/// integrated forward (Euler), descending no more once at or below floor_z_m. Yaw held at yaw_rad.
Trajectory approachTrajectory(const ApproachLimits& limits, const Vec3& p0, const Vec3& v0, const Vec3& goal_p,
                              const Vec3& goal_v, double yaw_rad, double t0_s, double horizon_s = 2.0,
                              double dt_s = 0.02);

}  // namespace rmpcatch::flight
