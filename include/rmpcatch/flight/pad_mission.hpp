#pragma once
// The flight's side of the engagement from a pad (engagement.hpp holds the
// phases, docs/FLIGHT.md "Pad, take-off and landing"): the checks across keys
// and the pad in the world before it is built, the carrier's start on the pad,
// the engagement's turn at each pilot period (what it is handed from the
// target feed and the controller) and its word after the end rules. Flight
// owns one; without carrier.start: pad it holds no engagement and does nothing.
#include <memory>

#include "rmpcatch/control/envelope.hpp"
#include "rmpcatch/estimation/target_feed.hpp"
#include "rmpcatch/flight/engagement.hpp"
#include "rmpcatch/flight/load_release.hpp"
#include "rmpcatch/flight/outcome_rules.hpp"
#include "rmpcatch/flight/params.hpp"
#include "rmpcatch/sim/world.hpp"

namespace rmpcatch::flight {

class PadMission {
 public:
  /// Before the world is built: the checks across keys (ParamError), and the
  /// pad in params.world when the flight starts on it.
  static void prepare(FlightParams& params, bool camera_on, bool net_physics);
  /// After the world: the carrier at rest on the pad's centre
  /// (params.carrier_start) and the engagement with the airframe's top speed.
  void init(FlightParams& params, const sim::World& world, const AccelerationEnvelope& envelope);

  /// The engagement (null unless params.mission.start_on_pad).
  const Engagement* engagement() const { return engagement_.get(); }
  bool active() const { return engagement_ != nullptr; }
  /// On the pad: motors idle, the `lost` rule does not apply.
  bool onPad() const { return engagement_ && engagement_->onPad(); }
  void reset(double yaw_rad) {
    if (engagement_) engagement_->reset(yaw_rad);
    carried_.reset();
    distress_.reset();
  }
  void onNetEntry() {
    if (engagement_) engagement_->onNetEntry();
  }

  /// The engagement's turn at a pilot period.
  struct Turn {
    bool steers = false;       ///< it, not the pilot, flies this period (`plan`: its reference, empty on the pad)
    bool handed_over = false;  ///< the pilot takes over now (reset it with the carrier's state)
    bool launched = false;     ///< it left the pad now (counts as a valid detection, as the start does)
  };
  /// Step 2 with an engagement: `flown` is the trajectory the controller flies now.
  Turn steer(double t_s, const CarrierState& carrier, const estimation::TargetFeed& feed, const Trajectory& flown,
             Trajectory& plan);
  /// After the end rules: with the return home, `caught` starts it (the flight
  /// goes on; `bounced`, `collision`, `crashed` still end it), and touching the
  /// pad while landing ends the flight `landed` (`released` after a release).
  Outcome judge(Outcome o, double t_s, const sim::World& world);
  /// After each physics step that did not end the flight: while the target is
  /// carried home, the release rule (docs/FLIGHT.md "Release") on the rotors'
  /// thrust after the step, its drag model and the measured (odometry) state `measured`; true
  /// once the carried mass is beyond what the collective limit lifts: the
  /// engagement records the release and the flight lets the load go.
  /// Or (the distress rule, CarryDistress) once the carrier has sunk or tipped
  /// with its controller saturated (`saturated`: its last output) for
  /// net.release_distress_s.
  bool cannotCarry(double t_s, const sim::World& world, const CarrierState& measured, bool saturated);

 private:
  std::unique_ptr<Engagement> engagement_;
  CarriedMassEstimate carried_;
  CarryDistress distress_;
  double liftable_kg_ = 0.0;  ///< the collective limit over g
  double dt_s_ = 0.0;         ///< the physics step
  sim::AeroParams aero_;      ///< the airframe's drag model (vehicle.aerodynamics)
};

}  // namespace rmpcatch::flight
