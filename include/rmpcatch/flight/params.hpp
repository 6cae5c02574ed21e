#pragma once
// Everything one flight needs, as plain structs: no YAML, no files. The
// experiments layer fills them from the configuration (experiments/scenario.cpp);
// tests, benchmarks and the Python module may fill them from code.
#include <any>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "rmpcatch/common/types.hpp"
#include "rmpcatch/control/controller_params.hpp"
#include "rmpcatch/estimation/cue_tracker.hpp"
#include "rmpcatch/estimation/params.hpp"
#include "rmpcatch/flight/load_release.hpp"
#include "rmpcatch/perception/gimbal.hpp"
#include "rmpcatch/perception/noise.hpp"
#include "rmpcatch/perception/odometry.hpp"
#include "rmpcatch/planner/params.hpp"
#include "rmpcatch/render/detector.hpp"
#include "rmpcatch/render/video.hpp"
#include "rmpcatch/sim/target_path.hpp"
#include "rmpcatch/sim/target_scene.hpp"
#include "rmpcatch/sim/wind.hpp"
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

/// The outcome rules (SPEC "The experiments"; the net rule is ours, issue 10).
struct OutcomeParams {
  /// box: SPEC, caught inside catch_horizontal_m x catch_vertical_m around the
  /// carrier's centre, the target touches nothing. net: caught when the
  /// target's centre passes down through the net ring (sim::NetRing) at most
  /// capture_speed_max_mps relative to the carrier; faster, or any contact of
  /// the target with the carrier's body, ends the flight as `collision`.
  enum class CatchRule { kBox, kNet };
  CatchRule catch_rule = CatchRule::kBox;
  double capture_speed_max_mps = 3.0;
  double lost_after_s = 1.0;        ///< no valid detection this long → lost
  double catch_horizontal_m = 0.6;  ///< caught: horizontal centre distance below this ...
  double catch_vertical_m = 0.25;   ///< ... and vertical distance below this
  double max_distance_m = 1000.0;   ///< diverged: carrier farther than this from the origin
  double max_speed_mps = 100.0;     ///< diverged: carrier faster than this
  /// Net physics (world.net_physics): caught once the target has stayed in the
  /// pocket this long; bounced once it is this far outside the ring or above it.
  double net_hold_s = 1.0;
  double net_escape_m = 0.3;
};

/// When camera frames are taken and when their detections reach the pilot.
struct CameraTiming {
  double rate_hz = 30.0;    ///< frames on the first tick at or after k / rate_hz
  double latency_s = 0.0;   ///< a frame's detection is delivered this much later (rounded up to a tick)
};

/// The camera, its detector, its noise and the videos.
struct PerceptionParams {
  CameraIntrinsics intrinsics;              ///< nominal camera
  CameraTiming timing;
  perception::NoiseParams noise;
  perception::DropoutParams dropouts;       ///< frames lost at random (after the detector and noise)
  perception::ExposureParams exposure;      ///< exposure blur (off by default)
  perception::GimbalParams gimbal;          ///< camera.gimbal: a pointed camera (off: fixed upward)
  enum class Detector { kRendered, kAnalytic };
  Detector detector = Detector::kRendered;
  render::RenderedDetectorParams rendered;  ///< includes intrinsics and detection size
  render::AnalyticWorldDetectorParams analytic;
  render::VideoParams video;
  /// render.backend: the GL context pictures are drawn in (render/gl_context.hpp).
  render::Backend render_backend = render::Backend::kOsmesa;

  const char* detectorName() const { return detector == Detector::kRendered ? "rendered" : "analytic"; }
  /// fovy for sim::WorldParams::camera_fovy_deg.
  double fovyDeg() const;
  /// Smallest off-screen buffer the renderer needs for detection (+ videos when
  /// `with_video`): for sim::WorldParams::offscreen_width_px/height_px.
  int offscreenWidth(bool with_video) const;
  int offscreenHeight(bool with_video) const;
};

/// Who makes the carrier's reference trajectory (flight/pilot_registry.cpp).
struct PilotParams {
  std::string kind = "rmp";  ///< a name of the pilot registry (flight::pilotKinds())
  /// Each pilot's own settings (its section pilot.<kind>) as its loader read
  /// them, by kind; read with flight::pilotSettings<T>. A pilot without an
  /// entry flies its defaults.
  std::map<std::string, std::any> settings;
  /// pilot.python: the import path "module:Class" of a Python pilot (kind
  /// "python"; docs/PYTHON.md), empty for every other kind.
  std::string python;
};

/// Domain randomisation (issue 10; docs/DYNAMICS.md): per flight seed, the
/// airframe differs from the model within these bounds, each drawn uniformly;
/// the controller, the pilots and the estimator keep the nominal values.
struct RandomizeParams {
  bool enabled = false;
  double mass_fraction = 0.1;          ///< mass × U[1 − f, 1 + f]
  double inertia_fraction = 0.1;       ///< each principal inertia × U[1 − f, 1 + f]
  double thrust_coeff_fraction = 0.05; ///< each rotor's k_T × U[1 − f, 1 + f]
  double motor_tau_fraction = 0.2;     ///< both motor time constants × U[1 − f, 1 + f]
  double camera_tilt_max_rad = 2.0 * M_PI / 180.0;  ///< mounting tilt U[0, max], direction U[0, 2π)
};

/// What one flight drew (the identity when randomisation is off).
struct RandomDraw {
  sim::PhysicalVariation physics;
  double camera_tilt_rad = 0.0;
  double camera_tilt_azimuth_rad = 0.0;
  Quat cameraMount() const;  ///< body ← camera rotation of the drawn tilt
};

/// Decoys (issue 10; docs/DYNAMICS.md): of the kinds in turn (by default a
/// bird, a second drone and a balloon), coloured close to the target, started
/// around the target's start.
struct DecoyParams {
  int count = 0;                 ///< 0 = none
  double distance_min_m = 2.0;   ///< from the target's start, U[min, max], random direction
  double distance_max_m = 8.0;
  std::vector<sim::DecoyKindParams> kinds = sim::defaultDecoyKinds();  ///< decoys.kinds
  /// Designation by an external sensor (a ground radar tracking the target):
  /// the target's true position plus white noise of this per-axis standard
  /// deviation, m, at t = 0 and then every designation_period_s (0 = only at
  /// t = 0), tracked by estimation::DesignationTrack (initial velocity σ
  /// designation_speed_std_mps, white acceleration designation_accel_std_mps2).
  /// Before any camera track, candidates are matched to its prediction; a
  /// camera track that disagrees with it at a report (chi-square 3 dof,
  /// 99.9 %) is dropped and the target re-acquired. 0 = no designation: the
  /// candidate that looks closest is taken (docs/DYNAMICS.md).
  double designation_std_m = 0.0;
  double designation_period_s = 0.5;
  double designation_speed_std_mps = 5.0;
  double designation_accel_std_mps2 = 2.0;
};

/// The ground cue sensor (issue 24; docs/FLIGHT.md "The cue sensor"): a
/// sensor at `site` (a ground radar) scanning at rate_hz; each scan measures
/// the truth at its tick and is delivered latency_s later (rounded up to a
/// tick). Within max_range_m each object is reported with probability
/// detection_probability as range / azimuth / elevation from the site with
/// white Gaussian noise whose std grows with range: σ = σ0 + k · range / 1 km.
/// False targets (birds, seen by the cue only) start around the target's
/// start and fly level at their speed with a random-walk heading; clutter
/// reports (Poisson, mean clutter_per_scan) are uniform in range [0, max],
/// azimuth and elevation [0, 45°]. The scans feed estimation::CueTracker,
/// whose designated track is what the pilot gets while the camera has no
/// target, and keeps the flight from `lost` while it lives.
struct CueParams {
  bool enabled = false;
  Vec3 site = Vec3(-30, 0, 2);
  double rate_hz = 2.0;
  double latency_s = 0.2;
  double detection_probability = 0.95;
  double max_range_m = 1500.0;
  double range_std_m = 1.0;          ///< σ0 of range, m
  double range_std_per_km_m = 2.0;   ///< k of range, m per km of range
  double azimuth_std_rad = 0.5 * M_PI / 180.0;
  double azimuth_std_per_km_rad = 0.5 * M_PI / 180.0;
  double elevation_std_rad = 0.5 * M_PI / 180.0;
  double elevation_std_per_km_rad = 0.5 * M_PI / 180.0;
  int false_targets = 0;             ///< birds
  double false_distance_min_m = 10.0;  ///< from the target's start, U[min, max], random direction, ±5 m in height
  double false_distance_max_m = 60.0;
  double false_speed_mps = 8.0;
  double false_turn_std_rad_per_sqrt_s = 20.0 * M_PI / 180.0;  ///< heading random walk
  double clutter_per_scan = 0.0;
  /// Until the cue's first designation, at most until this time, the flight is
  /// not `lost` for want of a detection (the cue confirms a track in a few scans), s.
  double acquire_timeout_s = 5.0;
  /// Designation: kHandover = the confirmed track nearest the hand-over point
  /// (the target's start plus N(0, handover_std_m² I), drawn from the cue's
  /// stream: where the alarm put the intruder), within tracker.handover_radius_m
  /// (+ handover_speed_mps per second since); kFirst = the first confirmed track.
  enum class Designate { kHandover, kFirst };
  Designate designate = Designate::kHandover;
  double handover_std_m = 3.0;
  estimation::CueTrackerParams tracker;  ///< site and hand-over are set by the flight
};

/// The engagement from a pad (issue 24 item 2; docs/FLIGHT.md "Pad, take-off
/// and landing"): with start_on_pad (carrier.start: pad) the carrier starts at
/// rest on the pad (world.pad) with its motors idle, takes off on the cue's
/// first designation (or at launch_at_s >= 0), climbs takeoff_height_m, flies
/// out at cruise_speed_mps (0: the drag-limited top speed, levelTopSpeed_mps)
/// to standoff_m under the designated track and hands over to the pilot once
/// the camera has the target or within handover_range_m of that aim point.
/// With return_home (needs net physics) it flies the caught target back at
/// return_speed_mps, return_height_m over the pad, and lands at landing_speed_mps.
struct MissionParams {
  bool start_on_pad = false;
  double launch_at_s = -1.0;       ///< < 0: on the cue's first designation
  double takeoff_height_m = 3.0;   ///< climbed straight up over the pad first
  double cruise_speed_mps = 0.0;   ///< 0 = auto: the drag-limited top speed
  double accel_max_mps2 = 4.0;
  double climb_speed_mps = 3.0;
  double standoff_m = 4.0;
  double handover_range_m = 10.0;
  double floor_m = 3.0;  ///< mission.floor_m: the outward flight and the return stay this high over the pad's resting point
  bool return_home = false;
  double return_speed_mps = 5.0;
  double return_height_m = 6.0;    ///< above the pad's top
  double landing_speed_mps = 0.5;
  /// The release of a load the carrier cannot carry (keys net.release*, with
  /// net physics and the return home; docs/FLIGHT.md "Release").
  LoadReleaseParams release;
};

struct FlightParams;
/// The target scene of a flight with `p` (target path, drift in the wind,
/// decoys); ParamError for decoys without kinds.
sim::TargetSceneParams targetSceneParams(const FlightParams& p);
/// The world a flight with `p` compiles: p.world with what the camera decides,
/// the up camera's fovy and the smallest off-screen buffer the detector (and,
/// with `with_video`, the videos) needs. The one place these are derived.
sim::WorldParams cameraWorld(const FlightParams& p, bool with_video);
/// What domain randomisation draws for a flight with `seed` (the identity when off).
RandomDraw drawRandomization(const RandomizeParams& r, std::uint64_t seed);
/// The target's start for `seed`: absolute, or relative to the carrier (distance
/// and image direction drawn from the target-start stream).
Vec3 targetStart(const FlightParams& p, std::uint64_t seed);
/// ParamError for keys that contradict each other once the pilot is known
/// (`net_rule`: the net catch rule applies, i.e. a pilot that uses the camera):
/// net physics without the net rule or with a target that cannot lift itself,
/// the decoys' designation without decoys or together with the cue.
void checkAcrossKeys(const FlightParams& p, bool net_rule);
/// ParamError unless the collective limits bracket the weight of the airframe.
void checkThrustLimits(const control::ControllerParams& c, const VehicleParams& vehicle);

struct FlightParams {
  std::string name = "demo";
  std::uint64_t seed = 1;
  double duration_s = 40.0;
  PilotParams pilot;
  /// Catching on: the catch rule ends the flight (pilots that use the camera),
  /// and the rmp pilot may switch to catch (this overrides planner.catching_enabled;
  /// the YAML key is planner.switches.catching_enabled).
  bool catch_enabled = true;

  Vec3 carrier_start = Vec3(0, 0, 10);
  double carrier_yaw_rad = 0.0;
  double cruise_speed_mps = 3.0;     ///< waypoints pilot
  double hold_s = 1.0;               ///< waypoints pilot: hold at each waypoint
  std::vector<Vec3> carrier_waypoints;

  enum class TargetStart { kRelative, kAbsolute };
  TargetStart target_start = TargetStart::kRelative;
  double target_distance_min_m = 5.0;
  double target_distance_max_m = 15.0;
  double target_pixel_error_px = 200.0;
  Vec3 target_position = Vec3(3, 0, 16);
  sim::TargetPathParams target_path;
  /// Net physics: what the target body does once it has met the net.
  sim::TargetBehaviour target_after_capture = sim::TargetBehaviour::kCut;
  /// target.path: evader (target.evader.*): its cruise speed is target_path.speed_mps.
  sim::EvaderParams target_evader;

  sim::WorldParams world;
  /// The air (issue 10; docs/DYNAMICS.md): the wind acts on the carrier through
  /// world.aero and displaces the target from its path (target_wind) when on.
  sim::WindParams wind;
  sim::TargetWindResponse target_wind;
  /// What the carrier knows of itself: controller, pilot and target estimator
  /// see the true state through this (off: the truth, as in the SPEC).
  perception::OdometryNoiseParams odometry;
  RandomizeParams randomize;
  DecoyParams decoys;
  CueParams cue;
  MissionParams mission;
  double motors_off_at_s = -1.0;  ///< failure injection; negative = never
  /// Rotor failures (docs/DYNAMICS.md "Rotor failure"): the world applies each
  /// on the first tick at or after at_s; the controller and the pilot's
  /// envelope learn of it rotor_failure_detect_delay_s later (rounded up to a
  /// tick; 0 = perfect fault detection). Empty = every rotor whole.
  std::vector<sim::RotorFailure> rotor_failures;
  double rotor_failure_detect_delay_s = 0.0;  ///< in kRotorFailureDetectDelay
  static inline const Range kRotorFailureDetectDelay = Range::closed(0.0, 10.0);
  double planner_rate_hz = 10.0;  ///< pilot rate; must divide the physics rate
  double log_rate_hz = 100.0;     ///< log and running metrics; must divide the physics rate
  OutcomeParams outcome;
  control::ControllerParams controller;
  planner::PlannerParams planner;
  PerceptionParams perception;
  /// The target estimator fed by every delivered detection (pilots that use the
  /// camera). Its sensor-noise model is taken from perception.noise when the
  /// flight starts (docs/ESTIMATION.md); no pilot of the thesis profile reads it.
  estimation::EstimatorParams estimator;
  /// estimator.run: false (auto) = the estimator runs only when the pilot reads
  /// it (Pilot::readsTargetEstimate) or decoys are present (association, the
  /// designation's gate); true (always) = in every flight with the camera, for
  /// its estimate metrics with any pilot.
  bool estimator_always = false;
  /// estimator.oracle: the pilots are handed the target's true position,
  /// velocity and acceleration instead of the estimate, whenever the estimator
  /// has a track (an ablation: what the pilot would do with a perfect
  /// estimate; the estimator, the camera's `lost` rule and the metrics are
  /// unchanged). Off by default.
  bool estimator_oracle = false;
};

}  // namespace rmpcatch::flight
