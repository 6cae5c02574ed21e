#include "rmpcatch/experiments/load_controller.hpp"

#include <cmath>
#include <stdexcept>

namespace rmpcatch {

namespace {
Vec3 vec3(const ConfigNode& node, const std::string& key, Range r) {
  const std::vector<double> v = node.getDoubles(key, r, 3, 3);
  return Vec3(v[0], v[1], v[2]);
}
}  // namespace

control::ControllerParams loadControllerParams(const ConfigNode& c) {
  control::ControllerParams p;
  p.rate_hz = c.getDouble("rate_hz", Range::above(0.0));

  const ConfigNode pos = c.child("position");
  p.kp_xy_per_s2 = pos.getDouble("kp_xy_per_s2", Range::atLeast(0.0));
  p.kp_z_per_s2 = pos.getDouble("kp_z_per_s2", Range::atLeast(0.0));
  p.kv_xy_per_s = pos.getDouble("kv_xy_per_s", Range::atLeast(0.0));
  p.kv_z_per_s = pos.getDouble("kv_z_per_s", Range::atLeast(0.0));
  p.ki_xy_per_s3 = pos.getDouble("ki_xy_per_s3", Range::atLeast(0.0));
  p.ki_z_per_s3 = pos.getDouble("ki_z_per_s3", Range::atLeast(0.0));
  p.integral_limit_mps2 = pos.getDouble("integral_limit_mps2", Range::atLeast(0.0));
  p.acceleration_feedforward = pos.getBool("acceleration_feedforward");

  const ConfigNode thrust = c.child("thrust");
  p.max_tilt_deg = thrust.getDouble("max_tilt_deg", Range::open(0.0, 90.0));
  p.thrust_min_fraction = thrust.getDouble("min_fraction", Range::halfOpen(0.0, 1.0));
  p.thrust_max_fraction =
      thrust.getDouble("max_fraction", Range{p.thrust_min_fraction, 1.0, true, false});

  const ConfigNode att = c.child("attitude");
  p.attitude_gain_per_s = vec3(att, "gain_per_s", Range::above(0.0));
  p.rate_limit_radps = vec3(att, "rate_limit_radps", Range::above(0.0));
  p.rate_gain_per_s = vec3(c.child("rate"), "gain_per_s", Range::above(0.0));

  // The ranges above are what validate() checks; this catches a drift between
  // the two as a configuration error rather than a crash later.
  try {
    control::validate(p);
  } catch (const std::invalid_argument& e) {
    c.fail("", e.what());
  }
  return p;
}

}  // namespace rmpcatch
