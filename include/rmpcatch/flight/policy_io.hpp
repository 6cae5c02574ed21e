#pragma once
// What a policy sees and how its action is flown, in one place for the
// Python environment (rmpcatch.env.CatchEnv: src/python/env.cpp) and the
// learned pilot (pilot.kind: learned, learned_pilot.cpp), so that a policy
// trained on the env flies the same observation and action mapping as a pilot
// (docs/PYTHON.md "Observation space", "Action space"; docs/PILOTS.md "learned").
#include <array>

#include "rmpcatch/common/types.hpp"
#include "rmpcatch/common/envelope.hpp"

namespace rmpcatch::flight {

class Flight;

/// The observation vector (docs/PYTHON.md has the table).
inline constexpr int kPolicyObservationSize = 25;
using PolicyObservation = std::array<double, kPolicyObservationSize>;
struct PolicyObservationElement {
  const char* name;
  const char* unit;
  double low, high;
};
const std::array<PolicyObservationElement, kPolicyObservationSize>& policyObservationLayout();

/// The observation of `flight` now (at time_s(), before the current tick's
/// sensing): the carrier's true state, the target estimate's mean relative to
/// it, the time since the last valid detection and the newest delivered
/// detection. Non-finite values (a diverged flight) are written as 0.
PolicyObservation policyObservation(const Flight& flight);

/// The acceleration action's box [-h, -h, -d] .. [h, h, u] of `envelope`
/// (docs/PYTHON.md "Action space").
void accelerationActionBox(const AccelerationEnvelope& envelope, Vec3& low, Vec3& high);
/// A normalised action element: x clipped to [-1, 1], mapped affinely onto [low, high] (0: the centre).
double fromNormalizedAction(double x, double low, double high);

/// An acceleration set point's hold: the set point (clamped already) held
/// for kSetpointHorizon_s as a point mass from the carrier's state at 0.01 s,
/// the yaw held (point_mass.hpp).
inline constexpr double kSetpointHorizon_s = 0.5;
void holdAcceleration(double t_s, const CarrierState& carrier, const Vec3& a_world, Trajectory& out);

}  // namespace rmpcatch::flight
