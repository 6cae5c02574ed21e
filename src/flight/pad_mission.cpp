#include "rmpcatch/flight/pad_mission.hpp"

#include "rmpcatch/flight/approach_law.hpp"

namespace rmpcatch::flight {

void PadMission::prepare(FlightParams& params, bool camera_on, bool net_physics) {
  const MissionParams& m = params.mission;
  if (!m.start_on_pad) {
    if (m.return_home) throw ParamError("mission.return", "needs carrier.start: pad (the pad to return to)");
    return;
  }
  if (!camera_on) {
    throw ParamError("carrier.start", "pad needs a pilot that uses the camera (interceptor, pn, pursuit, rmp)");
  }
  if (m.launch_at_s < 0.0 && !params.cue.enabled) {
    throw ParamError("carrier.start", "pad takes off on the cue's first designation: set cue.enabled: true, or "
                                      "mission.launch_at_s >= 0");
  }
  if (m.return_home && !net_physics) {
    throw ParamError("mission.return", "needs net.physics: true (the target carried home in the net)");
  }
  params.world.pad.enabled = true;
}

void PadMission::init(FlightParams& params, const sim::World& world, const AccelerationEnvelope& envelope) {
  engagement_.reset();
  if (!params.mission.start_on_pad) return;
  const sim::PadParams& pad = params.world.pad;
  const Vec3 rest(pad.position.x(), pad.position.y(), pad.topZ() + world.carrierRestHeight());
  params.carrier_start = rest;
  const double top = levelTopSpeed_mps(params.world.aero, world.vehicle(), envelope);
  engagement_ = std::make_unique<Engagement>(params.mission, rest, top);
}

PadMission::Turn PadMission::steer(double t_s, const CarrierState& carrier, const estimation::TargetFeed& feed,
                                   const Trajectory& flown, Trajectory& plan) {
  Turn turn;
  if (!engagement_) return turn;
  const bool was_on_pad = engagement_->onPad();
  Engagement::Input in;
  in.t_s = t_s;
  in.carrier = &carrier;
  const estimation::CueTracker* cue = feed.cue();
  in.designated = cue && cue->designated();
  estimation::TargetTrack track;
  const EngagementPhase phase = engagement_->phase();
  const bool outward = phase == EngagementPhase::kTakeoff || phase == EngagementPhase::kOutbound || was_on_pad;
  if (outward && feed.estimator()) {  // the estimate only where the engagement reads it
    track = feed.track(t_s);
    in.target = track.status != estimation::TrackStatus::kNone ? &track : nullptr;
    in.camera_track = feed.estimator()->track(t_s).valid();
  }
  const TrajectoryPoint reference = flown.sample(t_s);
  in.reference = &reference;
  turn.steers = engagement_->steer(in, plan, turn.handed_over);
  turn.launched = was_on_pad && !engagement_->onPad();
  return turn;
}

Outcome PadMission::judge(Outcome o, double t_s, const sim::World& world) {
  if (!engagement_) return o;
  if (o == Outcome::kCaught) engagement_->onCaught(t_s);
  if (o != Outcome::kCaught || !engagement_->carriesHome()) return o;
  // Carried home: the target held in the net (net physics says `caught` every step from then on).
  if (world.carrierTouchesPad() && engagement_->onPadContact(t_s, world.carrierState())) return Outcome::kLanded;
  return Outcome::kRunning;
}

}  // namespace rmpcatch::flight
