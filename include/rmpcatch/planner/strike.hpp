#pragma once
// The interceptor's strike (docs/PLANNER.md "Strike"): intercept-point
// re-planning with motion primitives. At each replanning it looks along the
// target's predicted future for the earliest time T at which the carrier can
// be in a capture state, flying a minimum-jerk (quintic) primitive from its
// present position, velocity and acceleration to the state
//   p = p_target(t+T) − (capture height + gap) e_z,
//   v = v_target(t+T) + rise e_z,      a = a_target(t+T),
// with every acceleration along it inside the planning envelope and above the
// lowest height the terrain allows. The capture happens just after T: the
// carrier, rising at `rise` relative to the target, takes the gap in gap/rise.
// Maths only (Eigen), no allocation.
#include <array>
#include <functional>

#include "rmpcatch/common/envelope.hpp"
#include "rmpcatch/common/types.hpp"

namespace rmpcatch::planner {

/// One axis of a quintic x(τ) = Σ c_k τ^k on [0, T], the minimum-jerk curve
/// between the boundary states (x, v, a) at τ = 0 and at τ = T.
struct Quintic {
  std::array<double, 6> c{};
  double position(double tau) const;
  double velocity(double tau) const;
  double acceleration(double tau) const;
};

/// The quintic from (x0, v0, a0) to (x1, v1, a1) over T > 0.
Quintic quinticBetween(double x0, double v0, double a0, double x1, double v1, double a1, double T);

/// A 3-D primitive: one quintic per world axis over the same T.
struct Primitive {
  std::array<Quintic, 3> axis;
  double T = 0.0;
  Vec3 position(double tau) const;
  Vec3 velocity(double tau) const;
  Vec3 acceleration(double tau) const;
};

Primitive primitiveBetween(const Vec3& p0, const Vec3& v0, const Vec3& a0, const Vec3& p1, const Vec3& v1,
                           const Vec3& a1, double T);

/// Does every acceleration of the primitive (sampled at `samples` + 1 evenly
/// spaced times, ends included) lie in the envelope, and every height at or
/// above z_floor_m?
bool primitiveFits(const Primitive& prim, const AccelerationEnvelope& envelope, double z_floor_m, int samples);

/// The search's settings (planner.interceptor.strike_*).
struct StrikeSettings {
  double horizon_s = 1.5;  ///< latest T looked at, s (0: the strike is off)
  double min_s = 0.3;      ///< earliest T looked at, s
  double step_s = 0.05;    ///< spacing of the T looked at, s
  double gap_m = 0.3;      ///< target this far above the capture height at T, m
  double rise_mps = 1.0;   ///< carrier rising this fast relative to the target at T, m/s
  int samples = 10;        ///< envelope checks along each primitive
};

/// The target's predicted state at an absolute time.
using TargetFuture = std::function<void(double t_s, Vec3& p, Vec3& v, Vec3& a)>;

struct Strike {
  bool found = false;
  double t0_s = 0.0;  ///< when the primitive starts
  Primitive primitive;
};

/// The earliest strike from (p0, v0, a0) at t0_s against `target`, or found = false.
Strike findStrike(double t0_s, const Vec3& p0, const Vec3& v0, const Vec3& a0, const TargetFuture& target,
                  double capture_height_m, double z_floor_m, const AccelerationEnvelope& envelope,
                  const StrikeSettings& s);

}  // namespace rmpcatch::planner
