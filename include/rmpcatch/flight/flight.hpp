#pragma once
// One closed-loop flight: the MuJoCo world (carrier + target + scene), the
// target's path, the upward camera with its detector, noise and latency, a
// pilot and the tracking controller, on one integer time base (clock.hpp).
// It knows nothing of files or campaigns: metrics, logs and videos are
// observers (observer.hpp, metrics.hpp, csv_log.hpp, video_observer.hpp).
//
// One tick k (t = k * timestep), in this order:
//   0. rotor failures due at k: applied to the world; detected at k: the
//      controller re-allocates and the pilot is told the reduced envelope;
//   1. camera (pilots that use it): a frame due at k is detected and noised and
//      queued; frames whose latency has passed are delivered; no valid
//      detection for outcome.lost_after_s → `lost`, the flight ends here;
//   2. pilot, every pilot period: sees the freshest delivered detection and
//      may replace the controller's trajectory;
//   3. controller, every control period: rotor commands from the state at k
//      (a rate pilot's set point through the rate loop only: Pilot::fliesRates);
//   4. observers' onTick;
//   5. physics step, target step; then the end rules on the new state:
//      diverged, crashed, caught (pilots that use the camera, catching on).
// At the time limit: `timeout` for a catching flight, `followed` otherwise.
// A recorded target path (target.path recorded) whose recording ends first,
// checked after those rules: `escaped` for a catching flight, `followed`
// otherwise (the recording's end plays the time limit's part).
#include <cstdint>
#include <deque>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "rmpcatch/common/rng.hpp"
#include "rmpcatch/control/envelope.hpp"
#include "rmpcatch/control/tracking_controller.hpp"
#include "rmpcatch/estimation/designation_track.hpp"
#include "rmpcatch/estimation/target_estimator.hpp"
#include "rmpcatch/flight/clock.hpp"
#include "rmpcatch/flight/observer.hpp"
#include "rmpcatch/flight/params.hpp"
#include "rmpcatch/flight/pilot.hpp"
#include "rmpcatch/planner/feasibility.hpp"
#include "rmpcatch/render/detector.hpp"
#include "rmpcatch/render/renderer.hpp"
#include "rmpcatch/sim/compiled_scene.hpp"
#include "rmpcatch/sim/target_path.hpp"
#include "rmpcatch/sim/world.hpp"

namespace rmpcatch::flight {

/// A parameter that does not fit the loaded model (e.g. thrust limits below the
/// airframe's weight); `key` is its configuration key, what() says the allowed range.
class ParamError : public std::invalid_argument {
 public:
  ParamError(std::string key, const std::string& message) : std::invalid_argument(message), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

/// How a flight ended (summary.json "outcome").
enum class Outcome { kRunning, kFollowed, kCaught, kLost, kCrashed, kTimeout, kDiverged, kError, kCollision, kEscaped };

/// The moment the target met the net or the carrier (net catch rule).
struct CaptureEvent {
  bool happened = false;
  double t_s = 0.0;
  /// Where the target's centre crossed the ring plane, in the carrier frame
  /// (for a contact: the target's centre at the contact), m.
  Vec3 point_body = Vec3::Zero();
  double miss_m = 0.0;                     ///< distance of that point from the ring's axis, m
  Vec3 relative_velocity_world = Vec3::Zero();  ///< target minus carrier velocity, m/s
  bool contact = false;                    ///< ended by a contact with the carrier's body
};
const char* outcomeName(Outcome o);

/// A configured rotor failure on the flight's clock (FlightParams::rotor_failures).
struct ScheduledRotorFailure {
  sim::RotorFailure failure;
  std::uint64_t tick = 0;           ///< the world applies it at the start of this tick
  std::uint64_t detected_tick = 0;  ///< controller and pilot envelope learn of it here
  double at_s = 0.0;                ///< tick x timestep
  double detected_s = 0.0;          ///< detected_tick x timestep
};

/// Kept across flights by a worker: compiling a scene costs ~25 ms and making a
/// render context 0.2–0.5 s, so each worker compiles each scene once (the cache
/// hands out read-only models) and re-binds one renderer to each flight's model.
struct FlightResources {
  FlightResources();
  ~FlightResources();
  FlightResources(const FlightResources&) = delete;
  FlightResources& operator=(const FlightResources&) = delete;
  sim::SceneCache scenes;
  std::unique_ptr<render::Renderer> renderer;
};

/// The camera of a flight: detector output → noise → delivery after the latency.
struct CameraPipeline;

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
  void attach(FlightObserver& observer);
  void detach(FlightObserver& observer);

  /// Starts the flight again from t = 0 with `seed` (target start, path, noise).
  void reset(std::uint64_t seed);
  void reset() { reset(params_.seed); }
  /// One physics tick (resets first if never reset). False once the flight has ended.
  bool step();
  /// Steps until the flight ends.
  void run();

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
  double timeToCatch_s() const;
  /// Outcome error: the MuJoCo error that ended the flight.
  const std::string& error() const { return error_; }

  const sim::World& world() const { return *world_; }
  /// The carrier at the start of the current tick as pilot, controller and
  /// estimator saw it (the odometry: the truth unless odometry noise is on).
  const CarrierState& carrier() const { return state_; }
  /// The true carrier state at the start of the current tick (for metrics).
  const CarrierState& trueCarrier() const { return truth_; }
  Vec3 targetPosition() const { return world_->targetPosition(); }
  /// The target's true velocity (its path's, plus the wind's push when the wind is on).
  Vec3 targetVelocity() const;
  /// The wind now (zero in still air).
  Vec3 wind() const { return wind_ ? wind_->velocity() : Vec3::Zero(); }
  /// Decoys: their true positions, and the camera frames in which the
  /// association chose a decoy over the target.
  int decoyCount() const { return static_cast<int>(decoy_paths_.size()); }
  long decoyFrames() const { return decoy_frames_; }
  /// Tracks dropped because a designation disagreed with them (decoys.designation_std_m).
  long reacquisitions() const { return reacquisitions_; }
  /// Domain randomisation: what this flight drew (identity when off).
  const RandomDraw& randomDraw() const { return draw_; }
  /// Net catch rule: the capture or collision that ended the flight.
  const CaptureEvent& capture() const { return capture_; }
  /// The feasibility bound of this flight (flight/feasibility.hpp), computed at
  /// reset for catching flights; null otherwise.
  const planner::Feasibility* feasibility() const { return feasibility_known_ ? &feasibility_ : nullptr; }
  const sim::TargetPath& targetPath() const { return *target_; }
  const Pilot& pilot() const { return *pilot_; }
  Pilot& mutablePilot() { return *pilot_; }
  const control::TrackingController& controller() const { return *controller_; }
  const control::ControlOutput& control() const { return controller_->output(); }
  /// The envelope the pilot was last told (changes when a rotor failure is detected).
  const AccelerationEnvelope& envelope() const { return envelope_; }
  /// The configured rotor failures in the order of their ticks.
  const std::vector<ScheduledRotorFailure>& rotorFailures() const { return rotor_failures_; }
  /// Does the pilot fly body rates (Pilot::fliesRates)?
  bool fliesRates() const { return rates_; }
  /// The trajectory the controller flies now.
  const Trajectory& activeTrajectory() const { return controller_->trajectory(); }
  /// Camera: does it run in this flight, the last frame as measured (noisy),
  /// frames taken, and the freshest delivered detection.
  bool cameraOn() const { return camera_on_; }
  const Detection& lastFrame() const { return last_frame_; }
  /// The newest detection delivered to the carrier (after the latency; what
  /// the pilot is handed at its next call); valid false before the first.
  const Detection& lastDelivered() const { return last_delivered_; }
  /// Time of the last delivered valid detection (the start counts as one).
  double lastValidDetection_s() const { return last_valid_t_s_; }
  long cameraFrames() const;
  const char* detectorName() const;
  /// The target estimator (fed by every delivered detection with the carrier
  /// pose of its frame time); null when the camera is off or no one needs it
  /// (estimator.run: auto and a pilot that does not read it, without decoys).
  const estimation::TargetEstimator* targetEstimator() const { return estimator_.get(); }
  /// The estimate predicted to t_s, what pilots get: the camera estimator's
  /// track or, while it has no valid one, the designation track (when fresh;
  /// decoys.designation_std_m); status kNone without a track or estimator.
  estimation::TargetTrack targetTrack(double t_s) const;
  /// The same without the full covariance (TargetEstimator::trackMean): what the
  /// metrics sample at 100 Hz.
  estimation::TargetTrack targetTrackMean(double t_s) const;
  bool isAt(std::uint64_t period_ticks) const { return period_ticks && tick_ % period_ticks == 0; }
  std::uint64_t logPeriodTicks() const { return log_ticks_; }
  std::uint64_t controlPeriodTicks() const { return ctrl_ticks_; }
  std::uint64_t pilotPeriodTicks() const { return pilot_ticks_; }
  /// The worker's renderer (made on first use), for the detector and the videos.
  render::Renderer& renderer();

 private:
  void init();
  void endWith(Outcome o, double sim_time_s);
  void finish();
  void cameraTick(std::uint64_t k, double t);
  void netRule(const CarrierState& after);
  void scheduleRotorFailures();
  void rotorFailureTick(std::uint64_t k);

  FlightParams params_;
  FlightResources local_resources_;
  FlightResources* res_;
  std::unique_ptr<sim::World> world_;
  std::unique_ptr<sim::TargetPath> target_;
  std::unique_ptr<sim::WindField> wind_;     // null in still air
  std::unique_ptr<sim::TargetDrift> drift_;  // null in still air
  bool net_rule_ = false;
  bool have_prev_rel_ = false;
  Vec3 prev_rel_body_ = Vec3::Zero();        // target relative to the carrier, carrier frame, last tick
  CaptureEvent capture_;
  planner::Feasibility feasibility_;
  bool feasibility_known_ = false;
  RandomDraw draw_;
  std::vector<std::unique_ptr<sim::TargetPath>> decoy_paths_;
  std::vector<Detection> candidates_;
  std::vector<Vec3> decoy_velocities_;  // exposure blur
  long decoy_frames_ = 0;
  // Designation (decoys.designation_std_m > 0): the reports' track, the tick
  // of the next report, and the camera tracks it dropped.
  std::unique_ptr<estimation::DesignationTrack> designation_;
  std::uint64_t designation_next_tick_ = 0;
  std::uint64_t designation_period_ticks_ = 0;
  long reacquisitions_ = 0;
  std::unique_ptr<Rng> designation_rng_;
  void designationTick(std::uint64_t k, double t);
  estimation::TargetTrack designationTrack(double t) const;
  /// targetTrack (mean_only false) or targetTrackMean (true).
  estimation::TargetTrack estimate(double t_s, bool mean_only) const;
  bool designationFresh(double t) const;
  Detection associate(double t);
  std::unique_ptr<Pilot> pilot_;
  std::unique_ptr<control::TrackingController> controller_;
  AccelerationEnvelope envelope_;
  AccelerationEnvelope nominal_envelope_;
  std::vector<ScheduledRotorFailure> rotor_failures_;  // sorted by tick
  std::size_t next_failure_applied_ = 0, next_failure_detected_ = 0;
  control::RotorVector known_efficiency_ = control::RotorVector::Ones();  // what the controller was told
  std::unique_ptr<render::Detector> detector_;
  std::unique_ptr<CameraPipeline> camera_;
  std::unique_ptr<estimation::TargetEstimator> estimator_;
  estimation::TargetTrack pilot_track_;  // what the last pilot call was given
  std::vector<FlightObserver*> observers_;

  double dt_ = 0.002;
  std::uint64_t n_ticks_ = 0, ctrl_ticks_ = 1, pilot_ticks_ = 1, log_ticks_ = 1;
  bool camera_on_ = false;
  bool catch_rule_ = false;
  bool started_ = false;
  std::uint64_t seed_ = 0;
  std::uint64_t tick_ = 0;
  std::uint64_t physics_steps_ = 0;
  double sim_time_s_ = 0.0;
  Outcome outcome_ = Outcome::kRunning;
  std::string error_;
  CarrierState state_;                 // what the carrier knows (odometry)
  CarrierState truth_;
  std::unique_ptr<perception::OdometryNoise> odometry_;  // null: state_ = truth_
  Trajectory plan_;                    // the pilot's output buffer
  bool rates_ = false;                 // the pilot flies rates: rate_cmd_, not plan_
  control::RateThrustCommand rate_cmd_;
  Detection last_frame_;
  bool have_fresh_ = false;
  Detection fresh_;                    // delivered since the last pilot call
  Detection last_delivered_;           // the newest delivered, kept across pilot calls
  double last_valid_t_s_ = 0.0;        // the start counts as a valid detection
};

}  // namespace rmpcatch::flight
