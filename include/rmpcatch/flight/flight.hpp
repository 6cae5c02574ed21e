#pragma once
// One closed-loop flight: the scheduler, on one integer time base (clock.hpp),
// of objects in files of their own: the MuJoCo world (sim/world.hpp), the
// target scene (sim/target_scene.hpp: path, wind drift, decoys), the sensors
// (sensors.hpp) feeding what the carrier knows of the target
// (estimation/target_feed.hpp), a pilot (pilot.hpp), the tracking controller,
// rotor failures (rotor_failures.hpp), the end rules (outcome_rules.hpp) and the
// engagement from a pad (pad_mission.hpp). Metrics, logs and videos are
// observers (observer.hpp); no files, no campaigns. Steps 1 and 2 are written in
// flight_sensing.cpp and flight_pilots.cpp, the rest in flight.cpp.
//
// One tick k (t = k * timestep), in this order:
//   0. odometry measures the carrier; rotor failures due at k: applied to the
//      world; detected at k: the controller re-allocates and the pilot is told
//      the reduced envelope;
//      (a pilot that reads the policy observation, pilot.hpp, gets it taken
//      here, at a pilot tick, before the sensing)
//   1. sensing (pilots that use the camera): a designation report due at k
//      goes into the target feed, a cue scan delivered at k into its track
//      manager (cue.enabled); a camera frame due at k is measured and
//      queued; frames whose latency has passed are delivered (to the feed);
//      no valid detection for outcome.lost_after_s (and no fresh designation
//      or designated cue track; not on the pad) → `lost`, the flight ends here;
//   2. every pilot period: the engagement's turn (carrier.start: pad), which
//      may fly this period itself; else the pilot (none after a net capture):
//      it sees the freshest delivered detection and the feed's target track,
//      and may replace the controller's trajectory;
//   3. controller, every control period: rotor commands from the state at k
//      (a rate pilot's set point through the rate loop only: Pilot::fliesRates);
//   4. observers' onTick;
//   5. physics step, target scene and wind step; then the end rules on the new
//      state: diverged, crashed, caught (pilots that use the camera, catching on),
//      and the engagement's word on them (landed, the return home).
// At the time limit: `timeout` for a catching flight, `followed` otherwise.
// A recorded target path (target.path recorded) whose recording ends first,
// checked after those rules: `escaped` for a catching flight, `followed`
// otherwise (the recording's end plays the time limit's part).
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "rmpcatch/control/envelope.hpp"
#include "rmpcatch/control/tracking_controller.hpp"
#include "rmpcatch/estimation/target_feed.hpp"
#include "rmpcatch/flight/clock.hpp"
#include "rmpcatch/flight/observer.hpp"
#include "rmpcatch/flight/outcome_rules.hpp"
#include "rmpcatch/flight/pad_mission.hpp"
#include "rmpcatch/flight/params.hpp"
#include "rmpcatch/flight/pilot.hpp"
#include "rmpcatch/flight/resources.hpp"
#include "rmpcatch/flight/rotor_failures.hpp"
#include "rmpcatch/flight/sensors.hpp"
#include "rmpcatch/planner/feasibility.hpp"
#include "rmpcatch/render/detector.hpp"
#include "rmpcatch/sim/target_scene.hpp"
#include "rmpcatch/sim/world.hpp"

namespace rmpcatch::flight {

class Flight {
 public:
  /// Builds the world (loads the scene), the pilot (params.pilot.kind), the
  /// controller and the camera. `resources` (kept by the caller across flights)
  /// may be null: the flight then owns its renderer. Throws sim::ModelError for
  /// a bad model and std::invalid_argument for parameters out of range.
  explicit Flight(const FlightParams& params, FlightResources* resources = nullptr);
  /// The same with a pilot of the caller's (not from the registry), e.g. a test's or Python's.
  Flight(const FlightParams& params, std::unique_ptr<Pilot> pilot, FlightResources* resources = nullptr);
  ~Flight();
  Flight(const Flight&) = delete;
  Flight& operator=(const Flight&) = delete;

  /// Attach before reset()/run(); not owned: it must outlive the flight or be
  /// detached first.
  void attach(FlightObserver& observer) { observers_.push_back(&observer); }
  void detach(FlightObserver& observer);

  /// Starts the flight again from t = 0 with `seed` (target start, path, noise).
  void reset(std::uint64_t seed);
  void reset() { reset(params_.seed); }
  /// One physics tick (resets first if never reset). False once the flight has ended.
  bool step();
  /// Steps until the flight ends.
  void run() {
    while (step()) {
    }
  }

  // --- What observers, tests and front ends read -----------------------------
  const FlightParams& params() const { return params_; }
  std::uint64_t seed() const { return seed_; }
  bool ended() const { return outcome_ != Outcome::kRunning; }
  Outcome outcome() const { return outcome_; }
  /// The tick being flown (during observer calls) or the next one.
  std::uint64_t tick() const { return tick_; }
  double timestep_s() const { return dt_; }
  double time_s() const { return static_cast<double>(tick_) * dt_; }
  /// Simulated time reached: after the last physics step, or the time of the tick that ended the flight.
  double simTime_s() const { return sim_time_s_; }
  std::uint64_t physicsSteps() const { return physics_steps_; }
  double timeToCatch_s() const {
    return outcome_ == Outcome::kCaught ? sim_time_s_ : std::numeric_limits<double>::quiet_NaN();
  }
  /// Outcome error: the MuJoCo error that ended the flight.
  const std::string& error() const { return error_; }

  const sim::World& world() const { return *world_; }
  /// The target's side of the truth: its path, its drift, the decoys.
  const sim::TargetScene& scene() const { return *scene_; }
  /// The same, for a front end that commands an evader (rmpcatch's PursuitEvasionEnv).
  sim::TargetScene& mutableScene() { return *scene_; }
  const sim::TargetPath& targetPath() const { return scene_->targetPath(); }
  /// The carrier at the start of the current tick as pilot, controller and
  /// estimator saw it (the odometry: the truth unless odometry noise is on).
  const CarrierState& carrier() const { return state_; }
  /// The true carrier state at the start of the current tick (for metrics).
  const CarrierState& trueCarrier() const { return truth_; }
  Vec3 targetPosition() const { return world_->targetPosition(); }
  /// The target's true velocity (its path's, plus the wind's push when the wind
  /// is on; under net physics the target body's).
  Vec3 targetVelocity() const { return net_physics_ ? world_->targetBodyVelocity() : scene_->targetVelocity(); }
  /// The wind now (zero in still air).
  Vec3 wind() const { return wind_ ? wind_->velocity() : Vec3::Zero(); }
  /// Decoys, the camera frames in which the association chose a decoy over the
  /// target, and the tracks dropped because a designation disagreed with them.
  int decoyCount() const { return scene_->decoyCount(); }
  long decoyFrames() const { return feed_->decoyFrames(); }
  long reacquisitions() const { return feed_->reacquisitions(); }
  /// The ground cue sensor (null without it) and its track manager (TargetFeed::cue).
  const CueSensor* cueSensor() const { return cue_.get(); }
  /// Domain randomisation: what this flight drew (identity when off).
  const RandomDraw& randomDraw() const { return draw_; }
  /// Net catch rule: the capture or collision that ended the flight.
  const CaptureEvent& capture() const { return rules_->capture(); }
  /// Net physics (world.net_physics): the target body in the net, since it met it.
  bool netPhysics() const { return net_physics_; }
  const NetCapture& netCapture() const { return rules_->netCapture(); }
  /// Since the target met the net (net physics): no pilot calls, the controller holds.
  bool afterCapture() const { return after_capture_; }
  /// The feasibility bound of this flight (flight/feasibility.hpp), computed at
  /// reset for catching flights; null otherwise.
  const planner::Feasibility* feasibility() const { return feasibility_known_ ? &feasibility_ : nullptr; }
  /// The engagement from the pad (carrier.start: pad; engagement.hpp), null otherwise.
  const Engagement* engagement() const { return mission_.engagement(); }
  const Pilot& pilot() const { return *pilot_; }
  Pilot& mutablePilot() { return *pilot_; }
  const control::TrackingController& controller() const { return *controller_; }
  const control::ControlOutput& control() const { return controller_->output(); }
  /// The envelope the pilot was last told (changes when a rotor failure is detected).
  const AccelerationEnvelope& envelope() const { return envelope_; }
  /// The configured rotor failures in the order of their ticks.
  const std::vector<ScheduledRotorFailure>& rotorFailures() const { return failures_.failures(); }
  /// Does the pilot fly body rates (Pilot::fliesRates)?
  bool fliesRates() const { return rates_; }
  /// The trajectory the controller flies now.
  const Trajectory& activeTrajectory() const { return controller_->trajectory(); }
  /// Camera: does it run in this flight, the last frame as measured (noisy),
  /// and the newest detection delivered (after the latency; what the pilot is
  /// handed at its next call; valid false before the first).
  bool cameraOn() const { return camera_on_; }
  const Detection& lastFrame() const { return last_frame_; }
  const Detection& lastDelivered() const { return last_delivered_; }
  /// Time of the last delivered valid detection (the start counts as one).
  double lastValidDetection_s() const { return last_valid_t_s_; }
  long cameraFrames() const { return camera_ ? camera_->frames() : 0; }
  const char* detectorName() const { return camera_on_ ? params_.perception.detectorName() : "none"; }
  /// What the carrier knows of the target (estimation/target_feed.hpp).
  const estimation::TargetFeed& targetFeed() const { return *feed_; }
  /// The camera's target estimator; null when the camera is off or no one
  /// needs it (estimator.run: auto and a pilot that does not read it, without decoys).
  const estimation::TargetEstimator* targetEstimator() const { return feed_->estimator(); }
  /// The estimate predicted to t_s, what pilots get (TargetFeed::track), and
  /// the same without the full covariance, what the metrics sample at 100 Hz.
  estimation::TargetTrack targetTrack(double t_s) const { return feed_->track(t_s); }
  estimation::TargetTrack targetTrackMean(double t_s) const { return feed_->trackMean(t_s); }
  bool isAt(std::uint64_t period_ticks) const { return period_ticks && tick_ % period_ticks == 0; }
  std::uint64_t logPeriodTicks() const { return log_ticks_; }
  std::uint64_t controlPeriodTicks() const { return ctrl_ticks_; }
  std::uint64_t pilotPeriodTicks() const { return pilot_ticks_; }
  /// The worker's renderer (made on first use), for the detector and the videos.
  render::Renderer& renderer() {  // pictures: the full model, in a context of render.backend
    render::Renderer& r = res_->rendererFor(world_->renderModel(), params_.perception.render_backend);
    drew_with_ = &r;
    return r;
  }
  /// The renderer this flight drew with (null when it drew nothing: analytic
  /// detector, no video), for summary.json's render record.
  const render::Renderer* drewWith() const { return drew_with_; }

 private:
  void init();
  void rotorFailureTick(std::uint64_t k);
  // Step 1 (flight_sensing.cpp): the sensors made at each reset; false when the target is lost.
  void resetSensors(std::uint64_t seed, const Vec3& target0);
  bool sense(const SensorInput& in);
  // Step 2 (flight_pilots.cpp): the engagement's turn, else the pilot's.
  PilotSetup pilotSetup(double t_s) const;
  void resetPilot(const Vec3& target0, std::uint64_t seed);
  void pilotPeriod(double t);
  void pilotCall(double t);
  void notifyPilotCall(double t, bool new_trajectory, double wall_us);
  void controlCall(double t);
  bool physicsStep(std::uint64_t k);
  void endWith(Outcome o, double sim_time_s);
  void onNetEntry();
  sim::TargetPath::HeightFn terrain() const {
    return [w = world_.get()](double x, double y) { return w->terrainHeight(x, y); };
  }
  void finish() { endWith(rules_->atTimeLimit(), sim_time_s_); }

  FlightParams params_;
  FlightResources local_resources_;
  FlightResources* res_;
  const render::Renderer* drew_with_ = nullptr;
  std::unique_ptr<sim::World> world_;
  std::unique_ptr<sim::TargetScene> scene_;
  std::unique_ptr<sim::WindField> wind_;  // null in still air
  std::unique_ptr<EndRules> rules_;
  RotorFailureSchedule failures_;
  planner::Feasibility feasibility_;
  std::vector<planner::TargetSample> target_future_;  ///< for a pilot that reads it (a diagnostic)
  bool feasibility_known_ = false;
  RandomDraw draw_;
  std::unique_ptr<Pilot> pilot_;
  PadMission mission_;  // the engagement from the pad (idle unless params.mission.start_on_pad)
  std::unique_ptr<control::TrackingController> controller_;
  AccelerationEnvelope envelope_, nominal_envelope_;
  // Sensors, made at each reset from the seed, and what they feed.
  std::unique_ptr<render::Detector> detector_;
  std::unique_ptr<OdometrySensor> odometry_;
  std::unique_ptr<CameraSensor> camera_;          // null when the camera is off
  std::unique_ptr<DesignationSensor> designation_;  // null without a designation
  std::unique_ptr<CueSensor> cue_;                  // null without the cue (cue.enabled, a camera pilot)
  estimation::CueScan cue_scan_;                    // the delivery buffer
  std::unique_ptr<estimation::TargetFeed> feed_;
  estimation::TargetTrack pilot_track_;  // what the last pilot call was given
  std::vector<FlightObserver*> observers_;

  double dt_ = 0.002;
  std::uint64_t n_ticks_ = 0, ctrl_ticks_ = 1, pilot_ticks_ = 1, log_ticks_ = 1;
  bool camera_on_ = false, net_rule_ = false, started_ = false;
  bool net_physics_ = false, after_capture_ = false;
  std::uint64_t seed_ = 0, tick_ = 0, physics_steps_ = 0;
  double sim_time_s_ = 0.0;
  Outcome outcome_ = Outcome::kRunning;
  std::string error_;
  CarrierState state_;  // what the carrier knows (odometry)
  CarrierState truth_;
  Trajectory plan_;     // the pilot's output buffer
  bool rates_ = false;  // the pilot flies rates: rate_cmd_, not plan_
  control::RateThrustCommand rate_cmd_;
  Detection last_frame_;
  bool have_fresh_ = false;
  Detection fresh_;           // delivered since the last pilot call
  Quat fresh_mount_ = Quat::Identity();  // its frame's camera mount (a gimbal's turn)
  Detection last_delivered_;  // the newest delivered, kept across pilot calls
  double last_valid_t_s_ = 0.0;  // the start counts as a valid detection
  bool policy_obs_on_ = false;    // the pilot reads PilotInput::observation
  PolicyObservation policy_obs_{};  // taken at the pilot tick's start, before sensing
  // estimator.oracle: the target's true acceleration, by differences of its
  // velocity over each physics step (the path's own, the drift's and a net
  // body's alike).
  Vec3 oracle_v_prev_ = Vec3::Zero(), oracle_a_ = Vec3::Zero();
};

}  // namespace rmpcatch::flight
