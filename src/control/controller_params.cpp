#include "rmpcatch/control/controller_params.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rmpcatch::control {

namespace {
void require(const Range& r, double x, const char* field) {
  if (!r.contains(x)) throw std::invalid_argument(std::string("controller params: ") + field + " must be in " + r.str());
}
void requireAxes(const Range& r, const Vec3& v, const char* field) {
  for (int i = 0; i < 3; ++i) {
    if (!r.contains(v(i))) {
      throw std::invalid_argument(std::string("controller params: ") + field + " must be in " + r.str() + " on every axis");
    }
  }
}
}  // namespace

void validate(const ControllerParams& p) {
  require(limits::kRate, p.rate_hz, "rate_hz");
  require(limits::kGain, p.kp_xy_per_s2, "kp_xy_per_s2");
  require(limits::kGain, p.kp_z_per_s2, "kp_z_per_s2");
  require(limits::kGain, p.kv_xy_per_s, "kv_xy_per_s");
  require(limits::kGain, p.kv_z_per_s, "kv_z_per_s");
  require(limits::kGain, p.ki_xy_per_s3, "ki_xy_per_s3");
  require(limits::kGain, p.ki_z_per_s3, "ki_z_per_s3");
  require(limits::kGain, p.integral_limit_mps2, "integral_limit_mps2");
  require(limits::kMaxTilt, p.max_tilt_deg, "max_tilt_deg");
  require(limits::kThrustMinFraction, p.thrust_min_fraction, "thrust_min_fraction");
  require(limits::thrustMaxFraction(p.thrust_min_fraction), p.thrust_max_fraction, "thrust_max_fraction");
  requireAxes(limits::kPositiveAxis, p.attitude_gain_per_s, "attitude_gain_per_s");
  requireAxes(limits::kPositiveAxis, p.rate_limit_radps, "rate_limit_radps");
  requireAxes(limits::kPositiveAxis, p.rate_gain_per_s, "rate_gain_per_s");
}

}  // namespace rmpcatch::control
