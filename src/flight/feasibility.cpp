#include "rmpcatch/flight/feasibility.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "rmpcatch/common/seed_streams.hpp"
#include "rmpcatch/sim/target_scene.hpp"
#include "rmpcatch/sim/wind.hpp"

namespace rmpcatch::flight {

void visitTargetFuture(const FlightParams& p, const Vec3& target0, std::uint64_t seed,
                       const sim::TargetPath::HeightFn& height, double period_s,
                       const std::function<bool(const planner::TargetSample&)>& visit) {
  // The flight's own target scene (without decoys), seeds and order of calls.
  const double dt = p.world.timestep_s;
  sim::TargetSceneParams sp = targetSceneParams(p);
  sp.decoy_count = 0;
  sim::TargetScene scene(sp, height);
  scene.reset(target0, seed);
  if (scene.reactive()) throw std::logic_error("feasibility: the future of a target that reacts to the carrier is not known");
  std::unique_ptr<sim::WindField> wind;
  if (p.wind.enabled()) wind = std::make_unique<sim::WindField>(p.wind, streamSeed(seed, SeedStream::kWind), dt);
  const auto ticks = static_cast<std::uint64_t>(std::llround(p.duration_s / dt));
  const auto every = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(period_s / dt)));
  auto sample = [&](std::uint64_t k) {
    return visit({static_cast<double>(k) * dt, scene.targetPosition(), scene.targetVelocity()});
  };
  if (!sample(0)) return;
  for (std::uint64_t k = 0; k < ticks && !scene.ended(); ++k) {
    sim::SceneInput in;
    if (wind) in.wind_world = &wind->velocity();
    scene.step(dt, in);
    if (wind) wind->advance();
    if (((k + 1) % every == 0 || scene.ended()) && !sample(k + 1)) return;
  }
}

std::vector<planner::TargetSample> targetFuture(const FlightParams& p, const Vec3& target0, std::uint64_t seed,
                                                const sim::TargetPath::HeightFn& height, double period_s) {
  std::vector<planner::TargetSample> out;
  visitTargetFuture(p, target0, seed, height, period_s, [&out](const planner::TargetSample& s) {
    out.push_back(s);
    return true;
  });
  return out;
}

planner::CaptureSet captureSetOf(const OutcomeParams& o, const sim::NetRing* net) {
  if (net) return {net->radius_m, {net->height_m, net->height_m}, o.capture_speed_max_mps, true};
  return {o.catch_horizontal_m, {-o.catch_vertical_m, o.catch_vertical_m}, std::numeric_limits<double>::infinity(),
          false};
}

planner::Feasibility flightFeasibility(const FlightParams& p, const Vec3& target0, std::uint64_t seed,
                                       const sim::TargetPath::HeightFn& height, const planner::PointMassLimits& limits,
                                       const planner::CaptureSet& capture) {
  planner::Feasibility f;
  f.earliest_s = std::numeric_limits<double>::quiet_NaN();
  visitTargetFuture(p, target0, seed, height, kFeasibilityPeriod_s, [&](const planner::TargetSample& s) {
    if (!planner::captureReachable(limits, capture, 0.0, p.carrier_start, Vec3::Zero(), s)) return true;
    f.feasible = true;
    f.earliest_s = s.t_s;
    return false;
  });
  return f;
}

double boundTopSpeed_mps(const FlightParams& p, const VehicleParams& vehicle, const AccelerationEnvelope& env) {
  constexpr double kNone = std::numeric_limits<double>::infinity();
  if (!p.world.aero.enabled || p.wind.enabled()) return kNone;
  const sim::AeroParams& a = p.world.aero;
  const double rotors = static_cast<double>(vehicle.rotors.size());
  const double per_rotor_n = env.thrust_max_n / rotors;
  // Rotor drag: |ω| λ v⊥ per rotor, v⊥ = v cos(tilt) for a horizontal airspeed
  // across a rotor tilted by the tilt limit; body drag c v² with the smallest c.
  const double linear = rotors * std::sqrt(per_rotor_n / a.thrust_coeff) * a.rotor_drag_coeff * std::cos(env.max_tilt_rad);
  const double quadratic = a.body_drag_coeff.minCoeff();
  const double force = env.thrust_max_n * std::sin(env.max_tilt_rad);
  if (!(quadratic > 0.0)) return linear > 0.0 ? force / linear : kNone;
  return (-linear + std::sqrt(linear * linear + 4.0 * quadratic * force)) / (2.0 * quadratic);
}

}  // namespace rmpcatch::flight
