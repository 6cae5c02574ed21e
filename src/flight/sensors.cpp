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

namespace {
// Poisson draw (Knuth; the means here are small).
int poisson(Rng& rng, double mean) {
  if (!(mean > 0.0)) return 0;
  const double l = std::exp(-mean);
  int k = 0;
  double p = rng.uniform01();
  while (p > l && k < 10000) {
    ++k;
    p *= rng.uniform01();
  }
  return k;
}
}  // namespace

CueSensor::CueSensor(const CueParams& p, double dt, std::uint64_t seed, const Vec3& target_start)
    : params_(p),
      rng_(streamSeed(seed, SeedStream::kCue)),
      clock_(p.rate_hz, dt),
      latency_ticks_(delayTicks(p.latency_s, dt)) {
  const double hx = rng_.normal(), hy = rng_.normal(), hz = rng_.normal();
  handover_ = target_start + p.handover_std_m * Vec3(hx, hy, hz);
  for (int i = 0; i < p.false_targets; ++i) {
    const double d = rng_.uniform(p.false_distance_min_m, p.false_distance_max_m);
    const double a = rng_.uniform(0.0, 2.0 * M_PI);
    const double h = rng_.uniform(-5.0, 5.0);
    birds_.push_back(target_start + Vec3(d * std::cos(a), d * std::sin(a), h));
    bird_heading_.push_back(rng_.uniform(0.0, 2.0 * M_PI));
  }
}

estimation::CueReport CueSensor::report(const Vec3& p, int truth_id) {
  const Vec3 d = p - params_.site;
  const double r = d.norm();
  const double km = r / 1000.0;
  estimation::CueReport rep;
  rep.range_std_m = params_.range_std_m + params_.range_std_per_km_m * km;
  rep.azimuth_std_rad = params_.azimuth_std_rad + params_.azimuth_std_per_km_rad * km;
  rep.elevation_std_rad = params_.elevation_std_rad + params_.elevation_std_per_km_rad * km;
  const double nr = rng_.normal(), na = rng_.normal(), ne = rng_.normal();
  rep.range_m = std::max(0.0, r + rep.range_std_m * nr);
  rep.azimuth_rad = std::atan2(d.y(), d.x()) + rep.azimuth_std_rad * na;
  rep.elevation_rad = std::atan2(d.z(), std::hypot(d.x(), d.y())) + rep.elevation_std_rad * ne;
  rep.truth_id = truth_id;
  return rep;
}

// One scan at the tick's truth: the target, then each false target (moved
// since the last scan), each seen with the detection probability within the
// maximum range; then the clutter.
void CueSensor::scan(const SensorInput& in) {
  const double dt = scanned_ ? in.t_s - last_scan_s_ : 0.0;
  scanned_ = true;
  last_scan_s_ = in.t_s;
  estimation::CueScan sc;
  sc.t_s = in.t_s;
  auto observe = [&](const Vec3& p, int id) {
    const bool seen = rng_.uniform01() < params_.detection_probability;
    if (seen && (p - params_.site).norm() <= params_.max_range_m) sc.reports.push_back(report(p, id));
  };
  observe(in.world.targetPosition(), 0);
  for (std::size_t i = 0; i < birds_.size(); ++i) {
    if (dt > 0.0) {
      bird_heading_[i] += params_.false_turn_std_rad_per_sqrt_s * std::sqrt(dt) * rng_.normal();
      birds_[i] += params_.false_speed_mps * dt * Vec3(std::cos(bird_heading_[i]), std::sin(bird_heading_[i]), 0.0);
    }
    observe(birds_[i], static_cast<int>(i) + 1);
  }
  const int n = poisson(rng_, params_.clutter_per_scan);
  for (int i = 0; i < n; ++i) {
    estimation::CueReport rep;
    rep.range_m = rng_.uniform(0.0, params_.max_range_m);
    rep.azimuth_rad = rng_.uniform(-M_PI, M_PI);
    rep.elevation_rad = rng_.uniform(0.0, M_PI / 4.0);
    const double km = rep.range_m / 1000.0;
    rep.range_std_m = params_.range_std_m + params_.range_std_per_km_m * km;
    rep.azimuth_std_rad = params_.azimuth_std_rad + params_.azimuth_std_per_km_rad * km;
    rep.elevation_std_rad = params_.elevation_std_rad + params_.elevation_std_per_km_rad * km;
    rep.truth_id = -1;
    sc.reports.push_back(rep);
  }
  queue_.push_back({in.tick + latency_ticks_, std::move(sc)});
}

bool CueSensor::measure(const SensorInput& in, estimation::CueScan& out) {
  if (clock_.due(in.tick)) {
    scan(in);
    clock_.fired(in.tick);
  }
  if (queue_.empty() || queue_.front().first > in.tick) return false;
  out = std::move(queue_.front().second);
  queue_.pop_front();
  return true;
}

estimation::CueTrackerParams cueTrackerParams(const CueParams& p, const Vec3& handover) {
  estimation::CueTrackerParams tp = p.tracker;
  tp.site = p.site;
  tp.handover = p.designate == CueParams::Designate::kHandover;
  tp.handover_p = handover;
  tp.handover_t_s = 0.0;
  return tp;
}

CameraSensor::CameraSensor(const PerceptionParams& p, double dt, std::uint64_t seed, render::Detector& detector,
                           estimation::TargetFeed* association, const Quat& mount_error)
    : detector_(detector),
      association_(association),
      exposure_(p.exposure.enabled()),
      clock_(p.timing.rate_hz, dt),
      latency_ticks_(delayTicks(p.timing.latency_s, dt)),
      noise_(p.noise, CameraModel(p.intrinsics), streamSeed(seed, SeedStream::kCameraNoise)),
      dropouts_(p.dropouts, streamSeed(seed, SeedStream::kDropouts)),
      mount_error_(mount_error),
      dt_s_(dt) {
  if (p.gimbal.enabled) gimbal_.emplace(p.gimbal);
}

Detection CameraSensor::detect(const SensorInput& in, const CarrierState& camera_pose) {
  if (exposure_) {  // the blur needs the targets' motion
    in.scene.decoyVelocities(decoy_velocities_);
    detector_.setSceneMotion(in.scene.targetVelocity(), decoy_velocities_);
  }
  if (!association_ || in.scene.decoyCount() == 0) return detector_.detect(in.world, in.t_s);
  detector_.detectCandidates(in.world, in.t_s, candidates_);
  return association_->associate(candidates_, camera_pose, in.t_s);
}

bool CameraSensor::measure(const SensorInput& in, CameraFrame& out) {
  if (gimbal_ && in.aim_world) gimbal_->point(in.odometry->q_world_body, *in.aim_world - in.odometry->p_world, dt_s_);
  if (!clock_.due(in.tick)) return false;
  CarrierState pose = *in.odometry;
  Quat mount = Quat::Identity();
  if (gimbal_) {
    mount = gimbal_->mount();
    pose.q_world_body = pose.q_world_body * mount;  // what the carrier knows: its odometry and the gimbal's angles
    detector_.setMount(mount * mount_error_);       // what the camera really looks through
  }
  out.raw = detect(in, pose);
  out.measured = noise_.apply(out.raw);
  if (dropouts_.drop()) out.measured.valid = false;  // lost: as a frame without the target
  queue_.push_back({in.tick + latency_ticks_, {out.measured, pose, mount}});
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

bool gimbalAim(const estimation::TargetFeed& feed, double t_s, Vec3& aim_world) {
  const estimation::TargetTrack tr = feed.trackMean(t_s);
  if (tr.status == estimation::TrackStatus::kNone) return false;
  aim_world = tr.p_world;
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
  if (p.gimbal.enabled && !d->supportsMount()) {
    throw ParamError("camera.gimbal.enabled", std::string("must be false with detector.kind ") + d->kind() +
                                                  " (it cannot turn its camera)");
  }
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
