#include "rmpcatch/flight/engagement.hpp"

#include <cmath>

namespace rmpcatch::flight {

const char* engagementPhaseName(EngagementPhase p) {
  switch (p) {
    case EngagementPhase::kOnPad: return "on_pad";
    case EngagementPhase::kTakeoff: return "takeoff";
    case EngagementPhase::kOutbound: return "outbound";
    case EngagementPhase::kPursuit: return "pursuit";
    case EngagementPhase::kCapture: return "capture";
    case EngagementPhase::kReturn: return "return";
    case EngagementPhase::kLanding: return "landing";
    case EngagementPhase::kLanded: return "landed";
  }
  return "?";
}

Engagement::Engagement(const MissionParams& params, const Vec3& pad_rest, double top_speed_mps)
    : params_(params), pad_rest_(pad_rest) {
  record_.top_speed_mps = top_speed_mps;
  record_.cruise_speed_mps = params.cruise_speed_mps > 0.0 ? params.cruise_speed_mps : top_speed_mps;
  if (!std::isfinite(record_.cruise_speed_mps)) {
    throw ParamError("mission.cruise_speed_mps", "auto (0) needs drag (vehicle.aerodynamics on) for a top speed; "
                                                 "set a speed in (0, 50]");
  }
  outbound_.speed_max_mps = record_.cruise_speed_mps;
  outbound_.accel_max_mps2 = params.accel_max_mps2;
  outbound_.climb_max_mps = params.climb_speed_mps;
  outbound_.descent_max_mps = params.climb_speed_mps;
  back_ = outbound_;
  back_.speed_max_mps = params.return_speed_mps;
  landing_ = back_;
  landing_.speed_max_mps = std::max(params.landing_speed_mps, 0.5);
  landing_.descent_max_mps = params.landing_speed_mps;
  // The outward flight and the return: never below floor_m over the pad (a
  // target diving towards its floor clearance drew the aim under it).
  // A carrier sinking onto it (a release after a tip) brakes at up to
  // kFloorBrake_mps2: alone it has 0.9 x 36 N / 1.63 kg - g = 10 m/s² upwards.
  constexpr double kFloorBrake_mps2 = 8.0;
  outbound_.floor_z_m = back_.floor_z_m = pad_rest.z() + params.floor_m;
  outbound_.floor_accel_max_mps2 = back_.floor_accel_max_mps2 = kFloorBrake_mps2;
}

void Engagement::reset(double yaw_rad) {
  yaw_ = yaw_rad;
  phase_ = EngagementPhase::kOnPad;
  const EngagementRecord keep = record_;
  record_ = EngagementRecord{};
  record_.top_speed_mps = keep.top_speed_mps;
  record_.cruise_speed_mps = keep.cruise_speed_mps;
}

bool Engagement::steer(const Input& in, Trajectory& out, bool& handed_over) {
  handed_over = false;
  out.points.clear();
  const CarrierState& c = *in.carrier;
  const bool anchored = in.reference && (in.reference->p_world - c.p_world).norm() < kReanchor_m;
  const Vec3 p0 = anchored ? in.reference->p_world : c.p_world;
  const Vec3 v0 = anchored ? in.reference->v_world : c.v_world;
  const Vec3 over_pad = pad_rest_ + Vec3(0, 0, params_.takeoff_height_m);
  if (in.designated && std::isnan(record_.first_designation_s)) record_.first_designation_s = in.t_s;
  if (phase_ == EngagementPhase::kOnPad) {
    const bool launch = params_.launch_at_s >= 0.0 ? in.t_s >= params_.launch_at_s - 1e-9 : in.designated;
    if (!launch) return true;
    record_.launch_s = in.t_s;
    phase_ = EngagementPhase::kTakeoff;
  }
  if (phase_ == EngagementPhase::kTakeoff) {
    if (c.p_world.z() < over_pad.z() - 0.3) {
      out = approachTrajectory(outbound_, p0, v0, over_pad, Vec3::Zero(), yaw_, in.t_s);
      return true;
    }
    phase_ = EngagementPhase::kOutbound;
  }
  if (phase_ == EngagementPhase::kOutbound) {
    const bool target = in.target && in.target->valid();
    if (target) {
      const Vec3 aim = in.target->p_world - Vec3(0, 0, params_.standoff_m);
      if (in.camera_track || (aim - c.p_world).norm() < params_.handover_range_m) {
        phase_ = EngagementPhase::kPursuit;
        record_.handover_s = in.t_s;
        record_.handover_on_camera = in.camera_track;
        handed_over = true;
        return false;
      }
      out = approachTrajectory(outbound_, p0, v0, aim, in.target->v_world, yaw_, in.t_s);
    } else {
      out = approachTrajectory(outbound_, p0, v0, c.p_world, Vec3::Zero(), yaw_, in.t_s);  // stop, wait
    }
    return true;
  }
  if (phase_ == EngagementPhase::kPursuit || phase_ == EngagementPhase::kCapture) return false;
  if (phase_ == EngagementPhase::kReturn) {
    const Vec3 home = pad_rest_ + Vec3(0, 0, params_.return_height_m);
    if ((home - c.p_world).head<2>().norm() < 0.3 && std::fabs(home.z() - c.p_world.z()) < 0.5 &&
        c.v_world.norm() < 0.3) {
      phase_ = EngagementPhase::kLanding;
    } else {
      out = approachTrajectory(back_, p0, v0, home, Vec3::Zero(), yaw_, in.t_s);
      return true;
    }
  }
  if (phase_ == EngagementPhase::kLanding) {
    // Down to 0.2 m below the resting height: contact comes before the reference ends.
    out = approachTrajectory(landing_, p0, v0, pad_rest_ - Vec3(0, 0, 0.2), Vec3::Zero(), yaw_, in.t_s);
    return true;
  }
  return true;  // landed: hold
}

void Engagement::onCaught(double t_s) {
  if (!std::isnan(record_.capture_s)) return;
  record_.capture_s = t_s;
  if (params_.return_home) phase_ = EngagementPhase::kReturn;
}

bool Engagement::onPadContact(double t_s, const CarrierState& c) {
  if (phase_ != EngagementPhase::kLanding) return false;
  phase_ = EngagementPhase::kLanded;
  record_.touchdown_s = t_s;
  record_.touchdown_speed_mps = c.v_world.norm();
  record_.touchdown_vertical_speed_mps = -c.v_world.z();
  record_.pad_error_m = (c.p_world - pad_rest_).head<2>().norm();
  return true;
}

}  // namespace rmpcatch::flight
