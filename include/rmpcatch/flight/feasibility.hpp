#pragma once
// The feasibility bound of one flight (docs/METRICS.md "Feasibility bound"):
// the target's own future, flown from the flight's seeds exactly as the flight
// flies it (its path and, in wind, its drift; none of it depends on the
// carrier: an evader, which reacts to it, has no bound), against the point mass of the pilot's envelope from the carrier's
// start, with the capture state of the flight's catch rule.
#include <cstdint>
#include <functional>
#include <vector>

#include "rmpcatch/common/envelope.hpp"
#include "rmpcatch/common/vehicle.hpp"
#include "rmpcatch/flight/params.hpp"
#include "rmpcatch/planner/feasibility.hpp"
#include "rmpcatch/sim/target_path.hpp"
#include "rmpcatch/sim/world.hpp"

namespace rmpcatch::flight {

/// Sample spacing of the target's future for the bound, s (the earliest
/// feasible time's resolution).
inline constexpr double kFeasibilityPeriod_s = 0.02;

/// Calls `visit` with the target's truth (path + wind drift) at t = 0, period,
/// 2 period, ... up to the time limit or the recording's end, as the flight
/// with `p` and `seed` will fly it from `target0` (`height`: the terrain below
/// (x, y)), until `visit` returns false. std::logic_error for a target that
/// reacts to the carrier (target.path: evader): its future is not known.
void visitTargetFuture(const FlightParams& p, const Vec3& target0, std::uint64_t seed,
                       const sim::TargetPath::HeightFn& height, double period_s,
                       const std::function<bool(const planner::TargetSample&)>& visit);
/// All of those samples.
std::vector<planner::TargetSample> targetFuture(const FlightParams& p, const Vec3& target0, std::uint64_t seed,
                                                const sim::TargetPath::HeightFn& height, double period_s);

/// The bound of the flight with `p` and `seed` from the carrier's start (at
/// rest): the first sample of the target's future at which a capture state
/// is reachable (the future is flown only as far as that).
planner::Feasibility flightFeasibility(const FlightParams& p, const Vec3& target0, std::uint64_t seed,
                                       const sim::TargetPath::HeightFn& height, const planner::PointMassLimits& limits,
                                       const planner::CaptureSet& capture);

/// The capture state of the flight's catch rule: the net ring of `net` (null:
/// the SPEC's catch box of `outcome`).
planner::CaptureSet captureSetOf(const OutcomeParams& outcome, const sim::NetRing* net);

/// The largest horizontal speed the bound allows: none (infinite) in the
/// airless world or in wind (a tailwind adds to it); with drag, the speed at
/// which the largest horizontal thrust T_max sin(tilt) balances the smallest
/// drag the models give there (rotor drag on the airspeed across rotors tilted
/// by the tilt limit at full thrust, body drag with the smallest coefficient),
/// so never below what the airframe can fly.
double boundTopSpeed_mps(const FlightParams& p, const VehicleParams& vehicle, const AccelerationEnvelope& env);

}  // namespace rmpcatch::flight
