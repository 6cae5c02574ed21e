#include "rmpcatch/control/allocation.hpp"

#include <Eigen/LU>
#include <algorithm>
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
}

void RotorAllocator::collectiveInterval(const RotorVector& base, double* lo, double* hi) const {
  const auto t = pinv_.col(0).array();
  *lo = ((f_min_ - base.array()) / t).maxCoeff();
  *hi = ((f_max_ - base.array()) / t).minCoeff();
}

double RotorAllocator::maxScaleWithCollective(const RotorVector& base, const RotorVector& d) const {
  // Some c fits base + s d + c t iff for every pair (i, j):
  //   (f_min - b_i - s d_i) / t_i <= (f_max - b_j - s d_j) / t_j,
  // which is linear in s; each pair with a positive coefficient bounds s.
  const auto t = pinv_.col(0);
  double s = 1.0;
  for (int i = 0; i < kRotorCount; ++i) {
    for (int j = 0; j < kRotorCount; ++j) {
      if (i == j) continue;
      const double k = d(j) / t(j) - d(i) / t(i);
      if (k <= 0.0) continue;
      const double rhs = (f_max_ - base(j)) / t(j) - (f_min_ - base(i)) / t(i);
      s = std::min(s, rhs / k);
    }
  }
  return std::max(s, 0.0);
}

double RotorAllocator::maxScaleFixed(const RotorVector& base, const RotorVector& d) const {
  double s = 1.0;
  for (int i = 0; i < kRotorCount; ++i) {
    if (d(i) > 0.0) s = std::min(s, (f_max_ - base(i)) / d(i));
    if (d(i) < 0.0) s = std::min(s, (f_min_ - base(i)) / d(i));
  }
  return std::max(s, 0.0);
}

AllocationResult RotorAllocator::allocate(const Wrench& demand) const {
  AllocationResult out;
  // 1. roll/pitch torque, direction kept.
  const RotorVector u_rp = pinv_.col(1) * demand(1) + pinv_.col(2) * demand(2);
  out.roll_pitch_scale = maxScaleWithCollective(RotorVector::Zero(), u_rp);
  RotorVector u = out.roll_pitch_scale * u_rp;

  // 2. collective thrust into the interval left by roll/pitch.
  double lo = 0.0;
  double hi = 0.0;
  collectiveInterval(u, &lo, &hi);
  const double collective = std::clamp(demand(0), lo, std::max(lo, hi));
  out.collective_shifted = collective != demand(0);
  u += collective * pinv_.col(0);

  // 3. yaw torque as far as it fits.
  const RotorVector u_yaw = pinv_.col(3) * demand(3);
  out.yaw_scale = maxScaleFixed(u, u_yaw);
  u += out.yaw_scale * u_yaw;

  out.thrust_n = u.cwiseMax(f_min_).cwiseMin(f_max_);  // round-off only
  out.wrench = a_ * out.thrust_n;
  return out;
}

}  // namespace rmpcatch::control
