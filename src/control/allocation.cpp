#include "rmpcatch/control/allocation.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace rmpcatch::control {

AllocationMatrix allocationMatrix(const VehicleParams& vehicle) {
  if (vehicle.rotors.size() != static_cast<std::size_t>(kRotorCount)) {
    throw std::invalid_argument("allocation: vehicle has " + std::to_string(vehicle.rotors.size()) +
                                " rotors, the controller needs " + std::to_string(kRotorCount));
  }
  AllocationMatrix a;
  for (int i = 0; i < kRotorCount; ++i) {
    const Rotor& r = vehicle.rotors[static_cast<std::size_t>(i)];
    // r × (0, 0, f) = (r_y f, -r_x f, 0); the reaction moment adds spin k f about z.
    a(0, i) = 1.0;
    a(1, i) = r.position_body.y();
    a(2, i) = -r.position_body.x();
    a(3, i) = r.spin * vehicle.yaw_moment_coeff_m;
  }
  return a;
}

RotorAllocator::RotorAllocator(const VehicleParams& vehicle)
    : a_(allocationMatrix(vehicle)),
      f_min_(vehicle.rotor_thrust_min_n),
      f_max_(vehicle.rotor_thrust_max_n) {
  if (!(f_max_ > f_min_) || f_min_ < 0.0) {
    throw std::invalid_argument("allocation: rotor thrust limits must satisfy 0 <= min < max");
  }
  const Eigen::Matrix4d aat = a_ * a_.transpose();
  Eigen::FullPivLU<Eigen::Matrix4d> lu(aat);
  if (lu.rank() < 4) {
    throw std::invalid_argument("allocation: rotor layout cannot produce thrust and three torques independently");
  }
  pinv_ = a_.transpose() * lu.inverse();
  // Shifting collective thrust must raise every rotor, else the saturation
  // scheme's collective interval is not an interval.
  if ((pinv_.col(0).array() <= 0.0).any()) {
    throw std::invalid_argument("allocation: collective thrust does not load every rotor");
  }
  lo_.setConstant(f_min_);
  hi_.setConstant(f_max_);
  active_.setConstant(true);
}

void RotorAllocator::setRotorEfficiency(const RotorVector& efficiency) {
  if (!((efficiency.array() >= 0.0).all() && (efficiency.array() <= 1.0).all())) {
    throw std::invalid_argument("allocation: rotor efficiency must be in [0, 1]");
  }
  if ((efficiency.array() == 1.0).all()) {  // back to the nominal allocation, bit for bit
    degraded_ = false;
    efficiency_ = efficiency;
    lo_.setConstant(f_min_);
    hi_.setConstant(f_max_);
    active_.setConstant(true);
    return;
  }
  const RotorVector hi = efficiency * f_max_;
  const RotorVector lo = hi.cwiseMin(f_min_);  // a failed rotor cannot hold a minimum thrust
  Eigen::Matrix<bool, kRotorCount, 1> active;
  AllocationMatrix a = a_;
  std::string failed;
  for (int i = 0; i < kRotorCount; ++i) {
    active(i) = hi(i) > lo(i);
    if (!active(i)) a.col(i).setZero();
    if (efficiency(i) < 1.0) failed += (failed.empty() ? "" : ", ") + std::to_string(i);
  }
  // Thrust and roll/pitch: the pseudo-inverse of the first three rows over the
  // remaining rotors; yaw is left free (it may be unreachable in one sign).
  const Eigen::Matrix<double, 3, kRotorCount> b = a.topRows<3>();
  Eigen::FullPivLU<Eigen::Matrix3d> lu3(b * b.transpose());
  if (lu3.rank() < 3) {
    throw std::invalid_argument("allocation: with rotors {" + failed +
                                "} failed the rest cannot make thrust and roll/pitch torque independently");
  }
  AllocationInverse p = AllocationInverse::Zero();
  p.leftCols<3>() = b.transpose() * lu3.inverse();
  for (int i = 0; i < kRotorCount; ++i) {
    if (active(i) && !(p(i, 0) > 0.0)) {
      throw std::invalid_argument("allocation: with rotors {" + failed + "} failed collective thrust does not load rotor " +
                                  std::to_string(i));
    }
  }
  // Yaw: the minimum-norm thrusts that make unit yaw torque and no thrust or
  // roll/pitch torque (column 3 of the reduced 4-row pseudo-inverse); none when
  // the remaining layout cannot make yaw independently.
  Eigen::FullPivLU<Eigen::Matrix4d> lu4(a * a.transpose());
  if (lu4.rank() == 4) p.col(3) = (a.transpose() * lu4.inverse()).col(3);
  degraded_ = true;
  efficiency_ = efficiency;
  lo_ = lo;
  hi_ = hi;
  active_ = active;
  pinv_degraded_ = p;
}

double RotorAllocator::collectiveCapacity() const {
  if (!degraded_) return kRotorCount * f_max_;
  double c = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kRotorCount; ++i) {
    if (active_(i)) c = std::min(c, hi_(i) / pinv_degraded_(i, 0));
  }
  return c;
}

void RotorAllocator::collectiveInterval(const RotorVector& base, const RotorVector& t, double* lo,
                                        double* hi) const {
  *lo = -std::numeric_limits<double>::infinity();
  *hi = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kRotorCount; ++i) {
    if (!active_(i)) continue;
    *lo = std::max(*lo, (lo_(i) - base(i)) / t(i));
    *hi = std::min(*hi, (hi_(i) - base(i)) / t(i));
  }
}

double RotorAllocator::maxScaleWithCollective(const RotorVector& base, const RotorVector& d,
                                              const RotorVector& t) const {
  // Some c fits base + s d + c t iff for every pair (i, j):
  //   (f_min,i - b_i - s d_i) / t_i <= (f_max,j - b_j - s d_j) / t_j,
  // which is linear in s; each pair with a positive coefficient bounds s.
  // The per-rotor quotients once (the same operations as per pair, so the
  // same bits), then the pairs.
  RotorVector dt, hit, lot;
  for (int i = 0; i < kRotorCount; ++i) {
    if (!active_(i)) continue;
    dt(i) = d(i) / t(i);
    hit(i) = (hi_(i) - base(i)) / t(i);
    lot(i) = (lo_(i) - base(i)) / t(i);
  }
  double s = 1.0;
  for (int i = 0; i < kRotorCount; ++i) {
    if (!active_(i)) continue;
    for (int j = 0; j < kRotorCount; ++j) {
      if (i == j || !active_(j)) continue;
      const double k = dt(j) - dt(i);
      if (k <= 0.0) continue;
      const double rhs = hit(j) - lot(i);
      s = std::min(s, rhs / k);
    }
  }
  return std::max(s, 0.0);
}

double RotorAllocator::maxScaleFixed(const RotorVector& base, const RotorVector& d) const {
  double s = 1.0;
  for (int i = 0; i < kRotorCount; ++i) {
    if (d(i) > 0.0) s = std::min(s, (hi_(i) - base(i)) / d(i));
    if (d(i) < 0.0) s = std::min(s, (lo_(i) - base(i)) / d(i));
  }
  return std::max(s, 0.0);
}

AllocationResult RotorAllocator::allocate(const Wrench& demand) const {
  const AllocationInverse& p = activeInverse();
  AllocationResult out;
  // 1. roll/pitch torque, direction kept.
  const RotorVector u_rp = p.col(1) * demand(1) + p.col(2) * demand(2);
  out.roll_pitch_scale = maxScaleWithCollective(RotorVector::Zero(), u_rp, p.col(0));
  RotorVector u = out.roll_pitch_scale * u_rp;

  // 2. collective thrust into the interval left by roll/pitch.
  double lo = 0.0;
  double hi = 0.0;
  collectiveInterval(u, p.col(0), &lo, &hi);
  if (!raise_allowed_ && demand(0) < lo) {
    // Raise forbidden: the collective stays at the demand (within what the
    // rotors give without torque), the roll/pitch torque is scaled to fit it.
    double lo0 = 0.0;
    double hi0 = 0.0;
    collectiveInterval(RotorVector::Zero(), p.col(0), &lo0, &hi0);
    const double collective = std::clamp(demand(0), lo0, std::max(lo0, hi0));
    out.collective_shifted = collective != demand(0);
    u = collective * p.col(0);
    out.roll_pitch_scale = std::min(out.roll_pitch_scale, maxScaleFixed(u, u_rp));
    u += out.roll_pitch_scale * u_rp;
  } else {
    const double collective = std::clamp(demand(0), lo, std::max(lo, hi));
    out.collective_shifted = collective != demand(0);
    u += collective * p.col(0);
  }

  // 3. yaw torque as far as it fits. After a failure steps 1-2 leave a yaw
  // torque of their own: the correction to the demand is what is added.
  const double yaw_needed = degraded_ ? demand(3) - a_.row(3).dot(u) : demand(3);
  const RotorVector u_yaw = p.col(3) * yaw_needed;
  out.yaw_scale = maxScaleFixed(u, u_yaw);
  out.yaw_best_effort = degraded_;
  u += out.yaw_scale * u_yaw;

  out.thrust_n = u.cwiseMax(lo_).cwiseMin(hi_);  // round-off only
  out.wrench = a_ * out.thrust_n;
  return out;
}

}  // namespace rmpcatch::control
