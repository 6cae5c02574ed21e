#include "rmpcatch/control/controller_params.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rmpcatch::control {

namespace {
void require(bool ok, const char* field, const char* rule) {
  if (!ok) throw std::invalid_argument(std::string("controller params: ") + field + " must be " + rule);
}
bool allPositive(const Vec3& v) { return (v.array() > 0.0).all() && v.allFinite(); }
}  // namespace

void validate(const ControllerParams& p) {
  require(p.rate_hz > 0.0 && std::isfinite(p.rate_hz), "rate_hz", "> 0");
  require(p.kp_xy_per_s2 >= 0.0, "kp_xy_per_s2", ">= 0");
  require(p.kp_z_per_s2 >= 0.0, "kp_z_per_s2", ">= 0");
  require(p.kv_xy_per_s >= 0.0, "kv_xy_per_s", ">= 0");
  require(p.kv_z_per_s >= 0.0, "kv_z_per_s", ">= 0");
  require(p.ki_xy_per_s3 >= 0.0, "ki_xy_per_s3", ">= 0");
  require(p.ki_z_per_s3 >= 0.0, "ki_z_per_s3", ">= 0");
  require(p.integral_limit_mps2 >= 0.0, "integral_limit_mps2", ">= 0");
  require(p.max_tilt_deg > 0.0 && p.max_tilt_deg < 90.0, "max_tilt_deg", "in (0, 90)");
  require(p.thrust_min_fraction >= 0.0 && p.thrust_min_fraction < 1.0, "thrust_min_fraction",
          "in [0, 1)");
  require(p.thrust_max_fraction > p.thrust_min_fraction && p.thrust_max_fraction <= 1.0,
          "thrust_max_fraction", "in (thrust_min_fraction, 1]");
  require(allPositive(p.attitude_gain_per_s), "attitude_gain_per_s", "> 0 on every axis");
  require(allPositive(p.rate_limit_radps), "rate_limit_radps", "> 0 on every axis");
  require(allPositive(p.rate_gain_per_s), "rate_gain_per_s", "> 0 on every axis");
}

}  // namespace rmpcatch::control
