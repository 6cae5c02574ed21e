#pragma once
// Control allocation ("mixer") for a six-rotor airframe: wrench = A u, where
// wrench = (collective thrust N, roll, pitch, yaw torque N m in body frame) and
// u = the six rotor thrusts, N. The unconstrained solution is the pseudo-inverse
// u = A⁺ wrench; when that leaves the rotor limits, the wrench is reduced with
// the thrust direction (roll/pitch torque) first:
//   1. roll/pitch torque is kept whole if some collective thrust makes it fit,
//      else scaled down (direction kept) to the largest fraction that fits;
//   2. collective thrust is moved into the interval in which that roll/pitch
//      torque fits (shifted up or down; it gives way to roll/pitch);
//   3. yaw torque is added only as far as it fits without moving any rotor out
//      of its limits (scaled down, sign kept; yaw gives way to both).
// The result is exact (A u = demand) whenever the demand and its part without
// yaw both fit, and it varies continuously with the demand (no jump at the
// edge of the feasible set).
//
// With the collective raise forbidden (setCollectiveRaise(false); the
// interceptor's choice, docs/CONTROLLER.md "Collective raise") step 2 never
// moves the collective above the demand: where the roll/pitch torque of step 1
// would need a larger collective (the rotors on its low side would fall below
// their minimum), the collective stays at the demand and the roll/pitch torque
// is scaled down (direction kept) to the largest fraction that fits around it.
// A carrier that asks for little thrust to brake a climb then gets it, at the
// cost of a slower attitude change. Lowering the collective to make room at
// the top is unchanged; so is every allocation the demand fits.
//
// After a rotor failure (setRotorEfficiency, docs/CONTROLLER.md "Degraded
// allocation") the same three steps run over the remaining rotors, each with
// its own upper limit e_i f_max: steps 1-2 use the pseudo-inverse of the
// thrust and roll/pitch rows only (yaw left free), and step 3 adds, as far as
// it fits, the yaw correction along the reduced layout's pure-yaw direction.
// A hexacopter on five rotors can make yaw torque of one sign only around
// hover: yaw is then best effort and does not count as saturation.
#include <Eigen/Core>

#include "rmpcatch/common/types.hpp"
#include "rmpcatch/common/vehicle.hpp"

namespace rmpcatch::control {

constexpr int kRotorCount = 6;
using RotorVector = Eigen::Matrix<double, kRotorCount, 1>;
using Wrench = Eigen::Vector4d;  ///< (collective thrust N, torque x, y, z N m), body frame
using AllocationMatrix = Eigen::Matrix<double, 4, kRotorCount>;
using AllocationInverse = Eigen::Matrix<double, kRotorCount, 4>;

/// Row 0: Σ f_i; rows 1-3: Σ r_i × (0, 0, f_i) + spin_i k f_i e_z.
/// Throws std::invalid_argument unless the vehicle has exactly six rotors.
AllocationMatrix allocationMatrix(const VehicleParams& vehicle);

struct AllocationResult {
  RotorVector thrust_n = RotorVector::Zero();  ///< within [min, max] per rotor
  Wrench wrench = Wrench::Zero();              ///< what thrust_n produces, A u
  double roll_pitch_scale = 1.0;  ///< fraction of the roll/pitch torque kept (1 = all)
  double yaw_scale = 1.0;         ///< fraction of the yaw torque kept
  bool collective_shifted = false;  ///< collective thrust moved to make room
  /// Degraded allocation (a rotor failed): yaw_scale is the fraction of the yaw
  /// correction applied, and yaw is best effort (not part of saturated()).
  bool yaw_best_effort = false;
  bool saturated() const {
    return roll_pitch_scale < 1.0 || (yaw_scale < 1.0 && !yaw_best_effort) || collective_shifted;
  }
};

class RotorAllocator {
 public:
  /// Throws std::invalid_argument for a vehicle without six rotors, a rank-
  /// deficient layout, or one where collective thrust does not load every rotor.
  explicit RotorAllocator(const VehicleParams& vehicle);

  /// Rotor thrusts for `demand`, saturated as described at the top of this file.
  AllocationResult allocate(const Wrench& demand) const;
  /// The unconstrained pseudo-inverse solution (may leave the rotor limits).
  RotorVector allocateUnconstrained(const Wrench& demand) const { return pinv_ * demand; }
  /// The wrench produced by rotor thrusts `u`.
  Wrench wrench(const RotorVector& u) const { return a_ * u; }

  /// Rotor i delivers at most efficiency(i) x its nominal maximum from now on
  /// (0 = lost). All ones = the nominal allocation, exactly as constructed.
  /// Throws std::invalid_argument (allocator unchanged) for an efficiency
  /// outside [0, 1] or a remaining rotor set that cannot make thrust and
  /// roll/pitch torque independently with collective thrust loading every
  /// remaining rotor.
  void setRotorEfficiency(const RotorVector& efficiency);
  bool degraded() const { return degraded_; }
  /// Whether step 2 may raise the collective above the demand (the default,
  /// true: every allocation as before) or must scale the roll/pitch torque instead.
  void setCollectiveRaise(bool allowed) { raise_allowed_ = allowed; }
  bool collectiveRaiseAllowed() const { return raise_allowed_; }
  const RotorVector& efficiency() const { return efficiency_; }
  /// Largest collective thrust with zero roll/pitch torque that steps 1-2
  /// guarantee, N: n f_max nominally, min_i f_max,i / t_i after a failure.
  double collectiveCapacity() const;

  const AllocationMatrix& matrix() const { return a_; }
  /// The nominal pseudo-inverse; after a failure the allocation uses activeInverse().
  const AllocationInverse& pseudoInverse() const { return pinv_; }
  /// Columns t, c_x, c_y, c_z in use: pseudoInverse() nominally; after a failure
  /// t, c_x, c_y of the reduced thrust/roll/pitch rows and c_z the reduced
  /// layout's pure-yaw direction (zero when it has none).
  const AllocationInverse& activeInverse() const { return degraded_ ? pinv_degraded_ : pinv_; }
  double thrustMin() const { return f_min_; }
  double thrustMax() const { return f_max_; }
  /// Per-rotor limits in use (e_i f_max after a failure).
  const RotorVector& rotorThrustMin() const { return lo_; }
  const RotorVector& rotorThrustMax() const { return hi_; }

 private:
  /// Collective thrust interval [lo, hi] in which base + c * t is within limits.
  void collectiveInterval(const RotorVector& base, const RotorVector& t, double* lo, double* hi) const;
  /// Largest s in [0, 1] such that some collective fits base + s * d.
  double maxScaleWithCollective(const RotorVector& base, const RotorVector& d, const RotorVector& t) const;
  /// Largest s in [0, 1] such that base + s * d is within limits as it stands.
  double maxScaleFixed(const RotorVector& base, const RotorVector& d) const;

  AllocationMatrix a_;
  AllocationInverse pinv_;
  double f_min_;
  double f_max_;
  // Rotor failures: limits per rotor, which rotors still work, and the inverse used then.
  bool degraded_ = false;
  bool raise_allowed_ = true;
  RotorVector efficiency_ = RotorVector::Ones();
  RotorVector lo_;
  RotorVector hi_;
  Eigen::Matrix<bool, kRotorCount, 1> active_;
  AllocationInverse pinv_degraded_ = AllocationInverse::Zero();
};

}  // namespace rmpcatch::control
