#include "rmpcatch/flight/csv_log.hpp"

#include <cmath>

#include "rmpcatch/common/number_format.hpp"
#include "rmpcatch/flight/flight.hpp"
#include "rmpcatch/planner/planner.hpp"

namespace rmpcatch::flight {

void appendDouble(std::string& out, double x) { appendNumber(out, x, kTableDigits); }

namespace {
double tiltDeg(const Quat& q) {
  return std::acos(std::clamp((q * Vec3::UnitZ()).z(), -1.0, 1.0)) * 180.0 / M_PI;
}
}  // namespace

void CsvLogObserver::onStart(const Flight& f) {
  text_.clear();
  text_.reserve(static_cast<std::size_t>(f.params().duration_s * f.params().log_rate_hz) * 700 + 4096);
  text_ +=
      "t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,qw,qx,qy,qz,wx_radps,wy_radps,wz_radps,yaw_deg,tilt_deg,"
      "ref_x_m,ref_y_m,ref_z_m,ref_vx_mps,ref_vy_mps,ref_vz_mps,ref_ax_mps2,ref_ay_mps2,ref_az_mps2,ref_yaw_deg,"
      "thrust0_n,thrust1_n,thrust2_n,thrust3_n,thrust4_n,thrust5_n,"
      "target_x_m,target_y_m,target_z_m,distance_m,clearance_m,"
      "mode,det_valid,det_u_px,det_v_px,det_d_m";
  // The air, only when there is any (logs of the airless thesis world unchanged).
  air_ = f.params().wind.enabled() || f.params().world.aero.enabled;
  if (air_) text_ += ",wind_x_mps,wind_y_mps,wind_z_mps,aero_fx_n,aero_fy_n,aero_fz_n";
  // The net's pocket, only with net physics (every other log unchanged): the
  // target's centre in the carrier's body frame (from its origin), its distance
  // off the carrier's z axis, the horizontal arm of its weight about the
  // carrier's origin (world frame), the collective demanded and the fraction
  // of the roll/pitch torque the mixer kept.
  net_ = f.netPhysics();
  if (net_)
    text_ +=
        ",net_target_x_m,net_target_y_m,net_target_z_m,net_target_off_axis_m,net_target_arm_m,"
        "collective_demand_n,torque_x_nm,torque_y_nm,roll_pitch_scale";
  for (const std::string& c : f.pilot().logColumns()) text_ += "," + c;
  text_ += '\n';
}

void CsvLogObserver::add(double x) {
  if (!first_) text_ += ',';
  first_ = false;
  appendDouble(text_, x);
}

void CsvLogObserver::onTick(const Flight& f) {
  if (!f.isAt(f.logPeriodTicks())) return;
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const CarrierState& state = f.trueCarrier();
  const Quat& q = state.q_world_body;
  const TrajectoryPoint& r = f.control().reference;
  const Vec3 tp = f.targetPosition();
  const Detection& det = f.lastFrame();
  first_ = true;
  add(f.time_s()), add(state.p_world), add(state.v_world);
  add(q.w()), add(q.x()), add(q.y()), add(q.z());
  add(state.omega_body), add(planner::yawOf(q) * 180.0 / M_PI), add(tiltDeg(q));
  add(r.p_world), add(r.v_world), add(r.a_world), add(r.yaw_rad * 180.0 / M_PI);
  for (double th : f.world().rotorThrusts()) add(th);
  add(tp), add((tp - state.p_world).norm()), add(f.world().groundClearance());
  const int mode = f.pilot().mode();
  add(f.cameraOn() && mode >= 0 ? static_cast<double>(mode) : nan);
  add(det.valid ? 1.0 : 0.0);
  add(det.valid ? det.u_px : nan), add(det.valid ? det.v_px : nan), add(det.valid ? det.d_m : nan);
  if (air_) add(f.wind()), add(f.world().aeroWrench().force_world);
  if (net_) {
    const Vec3 rel = tp - state.p_world;
    const Vec3 body = q.conjugate() * rel;
    add(body), add(std::hypot(body.x(), body.y())), add(std::hypot(rel.x(), rel.y()));
    const control::ControlOutput& c = f.control();
    add(c.collective_thrust_n), add(c.torque_cmd_body.x()), add(c.torque_cmd_body.y());
    add(c.allocation.roll_pitch_scale);
  }
  pilot_values_.clear();
  f.pilot().logValues(pilot_values_);
  for (double x : pilot_values_) add(x);
  text_ += '\n';
}

}  // namespace rmpcatch::flight
