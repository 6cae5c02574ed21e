#include "rmpcatch/flight/sensors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rmpcatch/common/seed_streams.hpp"

namespace rmpcatch::flight {

OdometrySensor::OdometrySensor(const perception::OdometryNoiseParams& params, double dt, std::uint64_t seed)
    : dt_s_(dt) {
  if (params.enabled) noise_.emplace(params, streamSeed(seed, SeedStream::kOdometry));
}

bool OdometrySensor::measure(const SensorInput& in, CarrierState& out) {
  out = noise_ ? noise_->measure(in.carrier, first_ ? 0.0 : dt_s_) : in.carrier;
  first_ = false;
  return true;
}

DesignationSensor::DesignationSensor(const DecoyParams& p, double dt, std::uint64_t seed)
    : std_m_(p.designation_std_m),
      period_ticks_(p.designation_period_s > 0.0
                        ? std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(p.designation_period_s / dt)))
                        : 0),
      rng_(streamSeed(seed, SeedStream::kDesignation)) {}

bool DesignationSensor::measure(const SensorInput& in, DesignationReport& out) {
  if (in.tick < next_tick_) return false;
  next_tick_ = period_ticks_ == 0 ? std::numeric_limits<std::uint64_t>::max() : in.tick + period_ticks_;
  const double nx = rng_.normal(), ny = rng_.normal(), nz = rng_.normal();
  out.t_s = in.t_s;
  out.p_world = in.world.targetPosition() + std_m_ * Vec3(nx, ny, nz);
  return true;
}

CameraSensor::CameraSensor(const PerceptionParams& p, double dt, std::uint64_t seed, render::Detector& detector,
                           estimation::TargetFeed* association)
    : detector_(detector),
      association_(association),
      exposure_(p.exposure.enabled()),
      clock_(p.timing.rate_hz, dt),
      latency_ticks_(delayTicks(p.timing.latency_s, dt)),
      noise_(p.noise, CameraModel(p.intrinsics), streamSeed(seed, SeedStream::kCameraNoise)),
      dropouts_(p.dropouts, streamSeed(seed, SeedStream::kDropouts)) {}

Detection CameraSensor::detect(const SensorInput& in) {
  if (exposure_) {  // the blur needs the targets' motion
    in.scene.decoyVelocities(decoy_velocities_);
    detector_.setSceneMotion(in.scene.targetVelocity(), decoy_velocities_);
  }
  if (!association_ || in.scene.decoyCount() == 0) return detector_.detect(in.world, in.t_s);
  detector_.detectCandidates(in.world, in.t_s, candidates_);
  return association_->associate(candidates_, *in.odometry, in.t_s);
}

bool CameraSensor::measure(const SensorInput& in, CameraFrame& out) {
  if (!clock_.due(in.tick)) return false;
  out.raw = detect(in);
  out.measured = noise_.apply(out.raw);
  if (dropouts_.drop()) out.measured.valid = false;  // lost: as a frame without the target
  queue_.push_back({in.tick + latency_ticks_, {out.measured, *in.odometry}});
  ++frames_;
  clock_.fired(in.tick);
  return true;
}

bool CameraSensor::deliver(std::uint64_t tick, Delivery& out) {
  if (queue_.empty() || queue_.front().first > tick) return false;
  out = queue_.front().second;
  queue_.pop_front();
  return true;
}

std::unique_ptr<render::Detector> makeDetector(const PerceptionParams& p, const RandomizeParams& rz,
                                               render::Renderer* renderer) {
  std::unique_ptr<render::Detector> d;
  if (p.detector == PerceptionParams::Detector::kAnalytic) {
    d = std::make_unique<render::AnalyticWorldDetector>(p.intrinsics, p.analytic);
  } else {
    d = std::make_unique<render::RenderedDetector>(*renderer, p.rendered);
  }
  d->setExposure(p.exposure);
  if (rz.enabled && rz.camera_tilt_max_rad > 0.0 && !d->supportsMount()) {
    throw ParamError("randomize.camera_tilt_deg",
                     std::string("must be 0 with detector.kind ") + d->kind() + " (it cannot tilt its camera)");
  }
  return d;
}

estimation::TargetFeedParams targetFeedParams(const FlightParams& params, bool run_estimator, bool designation) {
  estimation::TargetFeedParams fp;
  fp.run_estimator = run_estimator;
  fp.estimator = params.estimator;
  const perception::NoiseParams& np = params.perception.noise;
  if (np.enabled) {
    fp.estimator.noise.std_px = np.std_px;
    fp.estimator.noise.size_error_px = np.size_error_px;
    fp.estimator.noise.target_size_m = np.target_size_m;
    fp.estimator.noise.correlation_time_s = np.correlation_time_s;
  }
  if (params.odometry.enabled) {  // the carrier's pose is known only as well as its odometry
    fp.estimator.noise.pose_position_std_m = params.odometry.position_std_m;
    fp.estimator.noise.pose_attitude_std_rad = params.odometry.attitude_std_rad;
  }
  fp.intrinsics = params.perception.intrinsics;
  fp.designation = designation;
  fp.designation_track.position_std_m = params.decoys.designation_std_m;
  fp.designation_track.initial_speed_std_mps = params.decoys.designation_speed_std_mps;
  fp.designation_track.accel_std_mps2 = params.decoys.designation_accel_std_mps2;
  fp.designation_fresh_s = params.outcome.lost_after_s;
  return fp;
}

}  // namespace rmpcatch::flight
