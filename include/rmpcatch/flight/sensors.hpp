#pragma once
// The carrier's sensors, each a small object with one call, measure(in, out),
// on the truth at the start of a tick (in the spirit of RotorPy's sensor
// plug-ins): its odometry, the upward camera (detector, association among
// decoys, noise, dropouts, latency) and an external designation of the target
// (a cue, decoys.designation_std_m). They are made for each flight from its
// seed, draw from their own seed streams (common/seed_streams.hpp), and know
// nothing of the flight's loop; the flight hands their readings on
// (estimation::TargetFeed, pilots, observers).
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "rmpcatch/common/rng.hpp"
#include "rmpcatch/common/types.hpp"
#include "rmpcatch/estimation/target_feed.hpp"
#include "rmpcatch/flight/clock.hpp"
#include "rmpcatch/flight/params.hpp"
#include "rmpcatch/perception/noise.hpp"
#include "rmpcatch/perception/odometry.hpp"
#include "rmpcatch/render/detector.hpp"
#include "rmpcatch/sim/target_scene.hpp"
#include "rmpcatch/sim/world.hpp"

namespace rmpcatch::flight {

/// What a sensor may look at in tick `tick`: the truth at the tick's start,
/// and (for readings stamped with the carrier's pose) what the carrier believes
/// of itself, its odometry (null before the odometry has measured).
struct SensorInput {
  std::uint64_t tick = 0;
  double t_s = 0.0;
  const CarrierState& carrier;  ///< the true carrier state
  const sim::World& world;
  const sim::TargetScene& scene;
  const CarrierState* odometry = nullptr;
  /// Where the carrier believes the target is (world), for a pointed camera;
  /// null: no belief yet (the gimbal holds its pointing).
  const Vec3* aim_world = nullptr;
};

/// One sensor: a reading of the tick, when it gives one then.
template <class Reading>
class Sensor {
 public:
  virtual ~Sensor() = default;
  /// False: no reading this tick (`out` unchanged).
  virtual bool measure(const SensorInput& in, Reading& out) = 0;
};

/// The carrier's own state as it knows it: the truth, or with odometry.noise
/// white noise plus bias walks (perception::OdometryNoise), every tick.
class OdometrySensor : public Sensor<CarrierState> {
 public:
  OdometrySensor(const perception::OdometryNoiseParams& params, double timestep_s, std::uint64_t flight_seed);
  /// Always a reading. The first call starts the bias walks (no time has passed).
  bool measure(const SensorInput& in, CarrierState& out) override;

 private:
  std::optional<perception::OdometryNoise> noise_;  // empty: the truth
  double dt_s_;
  bool first_ = true;
};

/// A report of the target's position by an external sensor (a ground radar).
struct DesignationReport {
  double t_s = 0.0;
  Vec3 p_world = Vec3::Zero();
};

/// The designation: the target's true position plus white noise of
/// designation_std_m per axis, at t = 0 and then every designation_period_s
/// (rounded to ticks, at least one; 0 = only at t = 0).
class DesignationSensor : public Sensor<DesignationReport> {
 public:
  DesignationSensor(const DecoyParams& params, double timestep_s, std::uint64_t flight_seed);
  bool measure(const SensorInput& in, DesignationReport& out) override;

 private:
  double std_m_;
  std::uint64_t period_ticks_;  // 0: one report
  std::uint64_t next_tick_ = 0;
  Rng rng_;
};

/// The ground cue sensor (CueParams; docs/FLIGHT.md "The cue sensor"): scans on
/// its own clock (cue.rate_hz, the first at t = 0), each measured on the truth
/// of its tick (the target, the false targets it simulates itself, clutter) and
/// delivered cue.latency_s later (rounded up to a tick), stamped with its
/// measurement time. One stream of randomness (SeedStream::kCue).
class CueSensor : public Sensor<estimation::CueScan> {
 public:
  /// `target_start`: the target's start (for the hand-over point and the false targets).
  CueSensor(const CueParams& params, double timestep_s, std::uint64_t flight_seed, const Vec3& target_start);
  /// Measures a scan when one is due at this tick; true when a scan is delivered now.
  bool measure(const SensorInput& in, estimation::CueScan& out) override;
  /// Where the alarm put the intruder at t = 0 (the target's start plus N(0, handover_std_m² I)).
  const Vec3& handover() const { return handover_; }
  /// The false targets' true positions now (as of the last scan).
  const std::vector<Vec3>& falseTargets() const { return birds_; }
  /// A report of the point `p` (truth) with the noise of its range.
  estimation::CueReport report(const Vec3& p, int truth_id);

 private:
  void scan(const SensorInput& in);
  CueParams params_;
  Rng rng_;
  EventClock clock_;
  std::uint64_t latency_ticks_;
  Vec3 handover_ = Vec3::Zero();
  std::vector<Vec3> birds_;
  std::vector<double> bird_heading_;
  double last_scan_s_ = 0.0;
  bool scanned_ = false;
  std::deque<std::pair<std::uint64_t, estimation::CueScan>> queue_;  // (delivery tick, scan)
};

/// The track manager's parameters of a flight with the cue: its site and hand-over point.
estimation::CueTrackerParams cueTrackerParams(const CueParams& params, const Vec3& handover);

/// A camera frame: what the detector saw (with decoys, the candidate the
/// association took) and the frame as measured (noised, maybe dropped).
struct CameraFrame {
  Detection raw;
  Detection measured;
};

/// The camera pipeline: frames on the camera clock (camera.rate_hz); each one
/// detected (with decoys: every candidate, one taken by `association`), noised
/// (SPEC Gauss–Markov), maybe dropped (camera.dropout_*), and delivered
/// camera.latency_s later (rounded up to a tick) with the carrier's pose at
/// the frame time.
class CameraSensor : public Sensor<CameraFrame> {
 public:
  /// `detector` and `association` (null: no decoys) must outlive the sensor.
  /// `mount_error`: the camera's unknown mounting error (body <- camera, the
  /// domain randomisation's tilt), composed with a gimbal's known turn.
  CameraSensor(const PerceptionParams& params, double timestep_s, std::uint64_t flight_seed, render::Detector& detector,
               estimation::TargetFeed* association, const Quat& mount_error = Quat::Identity());
  /// Every tick: a gimbal turns towards in.aim_world. The frame due at this
  /// tick is queued for delivery with the pose in.odometry (which must be set;
  /// turned by the gimbal's known mount); false when none is due.
  bool measure(const SensorInput& in, CameraFrame& out) override;

  struct Delivery {
    Detection det;
    /// The camera at the frame time, as the carrier's odometry had it: the
    /// carrier's pose, its attitude turned by the gimbal's known mount.
    CarrierState pose;
    Quat mount = Quat::Identity();  ///< body <- camera of the frame (the gimbal's; identity when fixed)
  };
  /// The gimbal (null: a fixed camera).
  const perception::Gimbal* gimbal() const { return gimbal_ ? &*gimbal_ : nullptr; }
  /// The oldest frame whose latency has passed by `tick`; false when none is.
  bool deliver(std::uint64_t tick, Delivery& out);
  long frames() const { return frames_; }

 private:
  Detection detect(const SensorInput& in, const CarrierState& camera_pose);
  render::Detector& detector_;
  estimation::TargetFeed* association_;
  bool exposure_;
  EventClock clock_;
  std::uint64_t latency_ticks_;
  perception::GaussMarkovNoise noise_;
  perception::Dropouts dropouts_;
  std::deque<std::pair<std::uint64_t, Delivery>> queue_;  // (delivery tick, frame)
  std::vector<Detection> candidates_;
  std::vector<Vec3> decoy_velocities_;
  long frames_ = 0;
  std::optional<perception::Gimbal> gimbal_;
  Quat mount_error_;
  double dt_s_;
};

/// Where a pointed camera aims (camera.gimbal): the target estimate predicted
/// to t_s (the camera track, else the cue's or the designation's); false
/// while there is none.
bool gimbalAim(const estimation::TargetFeed& feed, double t_s, Vec3& aim_world);

/// The flight's detector (perception.detector, with its exposure); `renderer`
/// for the rendered one. ParamError when `randomize` tilts a camera it cannot tilt.
std::unique_ptr<render::Detector> makeDetector(const PerceptionParams& params, const RandomizeParams& randomize,
                                               render::Renderer* renderer);

/// The target feed's parameters for a flight: the estimator's noise model is
/// the perception noise of the flight (with the noise off, the estimator keeps
/// its SPEC model: conservative) and its odometry's pose noise.
estimation::TargetFeedParams targetFeedParams(const FlightParams& params, bool run_estimator, bool designation);

}  // namespace rmpcatch::flight
