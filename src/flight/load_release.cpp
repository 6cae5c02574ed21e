#include "rmpcatch/flight/load_release.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace rmpcatch::flight {

CarriedMassEstimate::CarriedMassEstimate(std::size_t n, double dt_s, double gravity_mps2)
    : n_(n), dt_(dt_s), g_(gravity_mps2), thrust_(n + 1, 0.0), vz_(n + 1, 0.0) {
  if (n == 0 || !(dt_s > 0.0)) throw std::invalid_argument("CarriedMassEstimate: needs n >= 1 samples of dt > 0");
}

void CarriedMassEstimate::reset() {
  next_ = count_ = 0;
  thrust_sum_ = 0.0;
}

void CarriedMassEstimate::add(double thrust_z_n, double v_z_mps) {
  const std::size_t size = n_ + 1;
  // The sample leaving the newest n_ is the one at next_ + 1 (the oldest stays as the window's start).
  if (count_ >= n_) thrust_sum_ -= thrust_[(next_ + 1) % size];
  thrust_[next_] = thrust_z_n;
  vz_[next_] = v_z_mps;
  thrust_sum_ += thrust_z_n;
  next_ = (next_ + 1) % size;
  if (count_ <= n_) ++count_;
}

double CarriedMassEstimate::massKg() const {
  if (!full()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t size = n_ + 1;
  const double v_new = vz_[(next_ + size - 1) % size], v_old = vz_[next_];  // next_: the oldest
  const double w = static_cast<double>(n_) * dt_;
  const double denom = g_ * w + v_new - v_old;
  if (denom < 0.1 * g_ * w) return std::numeric_limits<double>::infinity();
  return thrust_sum_ * dt_ / denom;
}

const char* releaseRuleName(ReleaseRule r) {
  switch (r) {
    case ReleaseRule::kNone: return "";
    case ReleaseRule::kMass: return "mass";
    case ReleaseRule::kDistress: return "distress";
  }
  return "?";
}

void CarryDistress::add(double dt_s, double v_z_mps, double tilt_rad, bool saturated) {
  constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
  const bool sinking = v_z_mps < -params_.sink_mps;
  const bool tipped = tilt_rad * kRadToDeg > params_.tilt_deg;
  if (!sinking && !tipped) {
    time_s_ = 0.0;
  } else if (saturated) {  // a step unsaturated in an episode adds nothing but does not end it
    time_s_ += dt_s;
  }
}

}  // namespace rmpcatch::flight
