#include "rmpcatch/flight/pad_mission.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rmpcatch/flight/approach_law.hpp"
#include "rmpcatch/sim/aerodynamics.hpp"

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
  const double dt = params.world.timestep_s;
  const auto n = static_cast<std::size_t>(std::max<long long>(1, std::llround(params.mission.release.window_s / dt)));
  carried_ = CarriedMassEstimate(n, dt, envelope.gravity_mps2);
  distress_ = CarryDistress(params.mission.release);
  dt_s_ = dt;
  liftable_kg_ = envelope.thrust_max_n / envelope.gravity_mps2;
  aero_ = params.world.aero;
}

bool PadMission::cannotCarry(double t_s, const sim::World& world, const CarrierState& measured, bool saturated) {
  if (!engagement_ || !engagement_->params().release.enabled || !world.netPhysics()) return false;
  if (!engagement_->distressWatched()) return false;
  const sim::RotorArray& rotors = world.rotorThrusts();
  double thrust = 0.0;
  for (double f : rotors) thrust += f;
  const double up = measured.q_world_body.toRotationMatrix()(2, 2);  // body z's world-z component
  // The airframe's drag model at the measured velocity in still air (the carrier does not know the wind).
  const double drag_z =
      aero_.enabled ? sim::aerodynamicWrench(aero_, world.vehicle(), measured, Vec3::Zero(), rotors.data(), rotors.size())
                          .force_world.z()
                    : 0.0;
  distress_.add(dt_s_, measured.v_world.z(), std::acos(std::clamp(up, -1.0, 1.0)), saturated);
  const bool carrying = engagement_->carrying();  // the mass estimate: from `caught` on
  if (carrying) carried_.add(thrust * up + drag_z, measured.v_world.z());
  const double m = carrying ? carried_.massKg() : std::numeric_limits<double>::quiet_NaN();  // NaN until full
  ReleaseRule rule = ReleaseRule::kNone;
  if (carrying && carried_.full() && m > engagement_->params().release.mass_ratio * liftable_kg_) {
    rule = ReleaseRule::kMass;
  } else if (distress_.distressed()) {
    rule = ReleaseRule::kDistress;
  }
  if (rule == ReleaseRule::kNone) return false;
  engagement_->onRelease(t_s, m, rule);
  return true;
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
  if (world.carrierTouchesPad() && engagement_->onPadContact(t_s, world.carrierState())) {
    return engagement_->released() ? Outcome::kReleased : Outcome::kLanded;
  }
  return Outcome::kRunning;
}

}  // namespace rmpcatch::flight
