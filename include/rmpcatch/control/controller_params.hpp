#pragma once
// Gains and limits of the tracking cascade. Loaded from config/controller.yaml
// (experiments/load_controller.hpp); the defaults here equal the YAML defaults
// and are tuned for the RotorS firefly airframe (docs/CONTROLLER.md).
//
// Gains are in acceleration units (mass and inertia factored out), so that the
// same numbers give the same closed-loop dynamics on any airframe: the position
// loop commands m/s², the rate loop rad/s².
#include "rmpcatch/common/range.hpp"
#include "rmpcatch/common/types.hpp"

namespace rmpcatch::control {

struct ControllerParams {
  /// Controller update rate; the integrator uses dt = 1 / rate_hz.
  double rate_hz = 500.0;

  // Position / velocity loop (world frame): a = -kp e_p - kv e_v - ki ∫e_p + a_ref.
  double kp_xy_per_s2 = 7.5;   ///< horizontal position gain, (m/s²)/m
  double kp_z_per_s2 = 16.0;   ///< vertical position gain, (m/s²)/m
  double kv_xy_per_s = 4.5;    ///< horizontal velocity gain, (m/s²)/(m/s)
  double kv_z_per_s = 8.0;     ///< vertical velocity gain, (m/s²)/(m/s)
  double ki_xy_per_s3 = 0.0;   ///< horizontal integral gain, (m/s²)/(m s)
  double ki_z_per_s3 = 2.0;    ///< vertical integral gain, (m/s²)/(m s)
  double integral_limit_mps2 = 2.0;  ///< bound on each component of the integral term, m/s²
  bool acceleration_feedforward = true;  ///< add the reference acceleration a_ref

  // Thrust vector limits.
  double max_tilt_deg = 45.0;         ///< angle of the thrust vector from world +z, deg
  double thrust_min_fraction = 0.1;   ///< min collective thrust / (n_rotors * rotor max)
  double thrust_max_fraction = 0.9;   ///< max collective thrust / (n_rotors * rotor max)

  // Attitude loop: ω_cmd = -k_att ∘ e_R (body frame, roll, pitch, yaw).
  Vec3 attitude_gain_per_s = Vec3(8.0, 8.0, 2.0);     ///< (rad/s) per unit of e_R
  Vec3 rate_limit_radps = Vec3(5.0, 5.0, 2.0);        ///< |ω_cmd| bound per axis, rad/s

  // Body-rate loop: α_cmd = k_rate ∘ (ω_cmd - ω).
  Vec3 rate_gain_per_s = Vec3(20.0, 20.0, 5.0);       ///< (rad/s²) per (rad/s)

  // Allocation: may the collective rise above the demand to make room for
  // roll/pitch torque (RotorAllocator::setCollectiveRaise)? kAuto leaves the
  // choice to the flight's pilot (Pilot::forbidsCollectiveRaise); a controller
  // built on its own treats kAuto as kAllow.
  enum class CollectiveRaise { kAuto, kAllow, kForbid };
  CollectiveRaise collective_raise = CollectiveRaise::kAuto;

  double dt_s() const { return 1.0 / rate_hz; }
};

/// The allowed values, stated once: validate() checks them and the YAML loader
/// (experiments/load_controller.cpp) reads every key against them.
namespace limits {
inline const Range kRate = Range::closed(1.0, 1e5);      ///< rate_hz (at most the fastest physics rate, 1/10 us)
inline const Range kGain = Range::atLeast(0.0);           ///< position/velocity/integral gains and limit
inline const Range kMaxTilt = Range::open(0.0, 90.0);     ///< max_tilt_deg
inline const Range kThrustMinFraction = Range::halfOpen(0.0, 1.0);
/// thrust_max_fraction: above the min fraction, at most 1.
inline Range thrustMaxFraction(double min_fraction) { return Range::openClosed(min_fraction, 1.0); }
inline const Range kPositiveAxis = Range::above(0.0);     ///< each axis of the attitude/rate gains and rate limit
}  // namespace limits

/// Throws std::invalid_argument naming the first field that is out of range.
void validate(const ControllerParams& params);

}  // namespace rmpcatch::control
