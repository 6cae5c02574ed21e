#include "rmpcatch/config/load_controller.hpp"


#include <cmath>
#include <stdexcept>
#include <string>

#include "rmpcatch/common/number_format.hpp"

namespace rmpcatch::config {

control::ControllerParams loadControllerParams(const ConfigNode& c) {
  namespace limits = control::limits;
  control::ControllerParams p;
  p.rate_hz = c.getDouble("rate_hz", limits::kRate);

  const ConfigNode pos = c.child("position");
  p.kp_xy_per_s2 = pos.getDouble("kp_xy_per_s2", limits::kGain);
  p.kp_z_per_s2 = pos.getDouble("kp_z_per_s2", limits::kGain);
  p.kv_xy_per_s = pos.getDouble("kv_xy_per_s", limits::kGain);
  p.kv_z_per_s = pos.getDouble("kv_z_per_s", limits::kGain);
  p.ki_xy_per_s3 = pos.getDouble("ki_xy_per_s3", limits::kGain);
  p.ki_z_per_s3 = pos.getDouble("ki_z_per_s3", limits::kGain);
  p.integral_limit_mps2 = pos.getDouble("integral_limit_mps2", limits::kGain);
  p.acceleration_feedforward = pos.getBool("acceleration_feedforward");

  const ConfigNode thrust = c.child("thrust");
  p.max_tilt_deg = thrust.getDouble("max_tilt_deg", limits::kMaxTilt);
  p.thrust_min_fraction = thrust.getDouble("min_fraction", limits::kThrustMinFraction);
  p.thrust_max_fraction = thrust.getDouble("max_fraction", Range::closed(0.0, 1.0));
  if (!limits::thrustMaxFraction(p.thrust_min_fraction).contains(p.thrust_max_fraction)) {
    failAcross({{thrust, "max_fraction"}, {thrust, "min_fraction"}},
               "must be in " + limits::thrustMaxFraction(p.thrust_min_fraction).str() +
                   " (above controller.thrust.min_fraction), got " + formatNumber(p.thrust_max_fraction));
  }

  const ConfigNode att = c.child("attitude");
  p.attitude_gain_per_s = att.getVec3("gain_per_s", limits::kPositiveAxis);
  p.rate_limit_radps = att.getVec3("rate_limit_radps", limits::kPositiveAxis);
  p.rate_gain_per_s = c.child("rate").getVec3("gain_per_s", limits::kPositiveAxis);

  using Raise = control::ControllerParams::CollectiveRaise;
  const std::string raise = c.child("allocation").getEnum("collective_raise", {"auto", "allow", "forbid"});
  p.collective_raise = raise == "allow" ? Raise::kAllow : raise == "forbid" ? Raise::kForbid : Raise::kAuto;

  // Every range above is the one validate() checks (control::limits); what is
  // left for validate() here are rules across keys, reported as config errors.
  try {
    control::validate(p);
  } catch (const std::invalid_argument& e) {
    c.fail("", e.what());
  }
  return p;
}

}  // namespace rmpcatch::config
