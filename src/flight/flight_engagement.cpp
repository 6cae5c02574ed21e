// Flight's part of the engagement from a pad (flight/engagement.hpp): the pad
// in the world, the start on it, the engagement's turn at each pilot period
// and its word after the end rules. The phases themselves are Engagement's.
#include "rmpcatch/flight/approach_law.hpp"
#include "rmpcatch/flight/flight.hpp"

namespace rmpcatch::flight {

PilotSetup Flight::pilotSetup(double t_s) const {
  PilotSetup setup;
  setup.t_s = t_s;
  setup.start = world_->carrierState();
  setup.camera = params_.perception.intrinsics;
  setup.camera_pointed = params_.perception.gimbal.enabled;
  setup.envelope = envelope_;
  setup.capture_height_m = net_rule_ ? world_->net().height_m : params_.outcome.catch_vertical_m;
  setup.terrain = terrain();
  return setup;
}

// Before the world is built: the checks across keys, and the pad in the scene.
void Flight::prepareEngagement() {
  const MissionParams& m = params_.mission;
  if (!m.start_on_pad) {
    if (m.return_home) throw ParamError("mission.return", "needs carrier.start: pad (the pad to return to)");
    return;
  }
  if (!camera_on_) {
    throw ParamError("carrier.start", "pad needs a pilot that uses the camera (interceptor, pn, pursuit, rmp)");
  }
  if (m.launch_at_s < 0.0 && !params_.cue.enabled) {
    throw ParamError("carrier.start", "pad takes off on the cue's first designation: set cue.enabled: true, or "
                                      "mission.launch_at_s >= 0");
  }
  if (m.return_home && !net_physics_) {
    throw ParamError("mission.return", "needs net.physics: true (the target carried home in the net)");
  }
  params_.world.pad.enabled = true;
}

// After the world: the carrier at rest on the pad's centre, the top speed.
void Flight::initEngagement() {
  if (!params_.mission.start_on_pad) return;
  const sim::PadParams& pad = params_.world.pad;
  const Vec3 rest(pad.position.x(), pad.position.y(), pad.topZ() + world_->carrierRestHeight());
  params_.carrier_start = rest;
  const double top = levelTopSpeed_mps(params_.world.aero, world_->vehicle(), envelope_);
  engagement_ = std::make_unique<Engagement>(params_.mission, rest, top);
}

// Step 2 with an engagement: true when it, not the pilot, flies this period.
bool Flight::engagementSteers(double t) {
  if (!engagement_) return false;
  const bool was_on_pad = engagement_->onPad();
  Engagement::Input in;
  in.t_s = t;
  in.carrier = &state_;
  const estimation::CueTracker* cue = feed_->cue();
  in.designated = cue && cue->designated();
  estimation::TargetTrack track;
  const EngagementPhase phase = engagement_->phase();
  const bool outward = phase == EngagementPhase::kTakeoff || phase == EngagementPhase::kOutbound || was_on_pad;
  if (outward && feed_->estimator()) {  // the estimate only where the engagement reads it
    track = targetTrack(t);
    in.target = track.status != estimation::TrackStatus::kNone ? &track : nullptr;
    in.camera_track = feed_->estimator()->track(t).valid();
  }
  const TrajectoryPoint reference = controller_->trajectory().sample(t);
  in.reference = &reference;
  bool handed_over = false;
  const bool steers = engagement_->steer(in, plan_, handed_over);
  if (was_on_pad && !engagement_->onPad()) last_valid_t_s_ = t;  // the launch counts as a detection, as the start does
  if (handed_over) pilot_->reset(pilotSetup(t));
  if (!steers) return false;
  if (!plan_.empty()) {
    controller_->setTrajectory(plan_);
    PilotCall call;
    call.t_s = t;
    call.new_trajectory = true;
    call.trajectory = &controller_->trajectory();
    for (FlightObserver* o : observers_) o->onPilotCall(*this, call);
  }
  return true;
}

// After the end rules: with the return home, `caught` starts it (the flight
// goes on; `bounced`, `collision`, `crashed` still end it), and touching the
// pad while landing ends the flight `landed`.
Outcome Flight::engagementJudge(Outcome o) {
  if (!engagement_) return o;
  if (o == Outcome::kCaught) engagement_->onCaught(sim_time_s_);
  if (o != Outcome::kCaught || !engagement_->carriesHome()) return o;
  // Carried home: the target held in the net (net physics says `caught` every step from then on).
  if (world_->carrierTouchesPad() && engagement_->onPadContact(sim_time_s_, world_->carrierState())) {
    return Outcome::kLanded;
  }
  return Outcome::kRunning;
}

}  // namespace rmpcatch::flight
