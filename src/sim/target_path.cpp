#include "rmpcatch/sim/target_path.hpp"

#include "rmpcatch/common/camera_model.hpp"
#include "rmpcatch/common/names.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rmpcatch::sim {

const std::vector<std::string>& pathKindNames() {
  static const std::vector<std::string> names = {"stationary", "linear", "random", "scripted", "zigzag", "turn", "recorded", "evader"};
  return names;
}

const char* pathKindName(PathKind kind) { return pathKindNames()[static_cast<std::size_t>(kind)].c_str(); }

PathKind parsePathKind(const std::string& name) {
  return static_cast<PathKind>(nameIndex(pathKindNames(), name, "target path kind"));
}

TargetPath::TargetPath(const TargetPathParams& params, const Vec3& start, std::uint64_t seed, HeightFn h)
    : p_params_(params),
      bounded_(params.max_accel_mps2 > 0.0 && params.kind != PathKind::kScripted && params.kind != PathKind::kRecorded),
      height_(std::move(h)),
      rng_(seed),
      p_(start),
      start_(start) {
  if (p_params_.kind == PathKind::kRecorded) {  // draws nothing
    initRecorded();
    return;
  }
  phi_ = rng_.uniform(p_params_.phi_min_rad, p_params_.phi_max_rad);
  theta_ = rng_.uniform(p_params_.theta_min_rad, p_params_.theta_max_rad);
  // Evasive paths draw more (after the shared draws, so the other kinds keep their streams).
  if (p_params_.kind == PathKind::kZigzag) heading_offset_rad_ = rng_.uniform(0.0, 1.0) < 0.5 ? -p_params_.zigzag_angle_rad : p_params_.zigzag_angle_rad;
  if (p_params_.kind == PathKind::kTurn) turn_sign_ = rng_.uniform(0.0, 1.0) < 0.5 ? -1.0 : 1.0;
  updateVelocity();
  if (bounded()) v_ = v_path_;  // it starts moving at the path's velocity
}

void TargetPath::updateVelocity() {
  const PathKind k = p_params_.kind;
  if (k == PathKind::kLinear || k == PathKind::kRandom || k == PathKind::kZigzag || k == PathKind::kTurn) {
    const double s = p_params_.speed_mps;
    const double psi = phi_ + heading_offset_rad_;
    (bounded() ? v_path_ : v_) = Vec3(s * std::sin(theta_) * std::cos(psi), s * std::sin(theta_) * std::sin(psi), s * std::cos(theta_));
  } else if (k == PathKind::kScripted && leg_ < p_params_.waypoints.size()) {
    const auto& wp = p_params_.waypoints[leg_];
    const Vec3 d = wp.p_world - p_;
    const double n = d.norm();
    v_ = n > 1e-9 ? Vec3(d * (wp.speed_mps / n)) : Vec3::Zero();
  } else {
    v_.setZero();
  }
}

void TargetPath::reflectOffFloor() {
  const double ground = height_ ? height_(p_.x(), p_.y()) : 0.0;
  if (p_.z() - ground < p_params_.floor_clearance_m && std::cos(theta_) < 0.0) {
    theta_ = M_PI - theta_;  // mirror the descent into a climb of the same angle
    updateVelocity();
  }
}

void TargetPath::followPathVelocity(double dt) {
  const Vec3 dv = v_path_ - v_;
  const double n = dv.norm();
  const double most = p_params_.max_accel_mps2 * dt;
  if (n > most) {
    v_ += dv * (most / n);
  } else {
    v_ = v_path_;
  }
}

void TargetPath::advance(double dt) {
  switch (p_params_.kind) {
    case PathKind::kStationary:
    case PathKind::kEvader: return;
    case PathKind::kRecorded: advanceRecorded(dt); return;
    case PathKind::kScripted: advanceScripted(dt); return;
    case PathKind::kRandom: walk(dt); break;
    case PathKind::kZigzag: zigzag(dt); break;
    case PathKind::kTurn: turn(dt); break;
    case PathKind::kLinear: break;
  }
  if (bounded()) followPathVelocity(dt);
  p_ += v_ * dt;
  reflectOffFloor();
}

void TargetPath::advanceScripted(double dt) {
  double left = dt;
  while (left > 0.0 && leg_ < p_params_.waypoints.size()) {
    const auto& wp = p_params_.waypoints[leg_];
    const double dist = (wp.p_world - p_).norm();
    const double step = wp.speed_mps * left;
    if (step >= dist) {
      p_ = wp.p_world;
      left -= wp.speed_mps > 0 ? dist / wp.speed_mps : left;
      ++leg_;
    } else {
      p_ += (wp.p_world - p_) * (step / dist);
      left = 0.0;
    }
    updateVelocity();
  }
}

void TargetPath::walk(double dt) {
  // The walk ticks at its own fixed rate, whatever the caller's step.
  walk_clock_s_ += dt;
  while (walk_clock_s_ >= p_params_.random_step_s - 1e-12) {
    walk_clock_s_ -= p_params_.random_step_s;
    phi_ += rng_.uniform(-p_params_.random_dphi_rad, p_params_.random_dphi_rad);
    theta_ += rng_.uniform(-p_params_.random_dtheta_rad, p_params_.random_dtheta_rad);
    theta_ = std::clamp(theta_, 0.0, M_PI);
    updateVelocity();
  }
}

void TargetPath::zigzag(double dt) {
  const double a = p_params_.zigzag_amplitude_m;
  // Where the lateral offset is heading: unbounded, the offset itself (the
  // velocity reverses at once); bounded, where the target would stop if it
  // reversed now (offset + w|w| / 2 a_max), so that it stays within ±a.
  double reach = 0.0;
  if (bounded()) {
    const Vec3 side(-std::sin(phi_), std::cos(phi_), 0.0);
    const double w = v_.dot(side);
    reach = (p_ - start_).dot(side) + w * std::abs(w) / (2.0 * p_params_.max_accel_mps2);
  } else {
    lateral_m_ += p_params_.speed_mps * std::sin(theta_) * std::sin(heading_offset_rad_) * dt;
    reach = lateral_m_;
  }
  if ((heading_offset_rad_ > 0.0 && reach >= a) || (heading_offset_rad_ < 0.0 && reach <= -a)) {
    heading_offset_rad_ = -heading_offset_rad_;
    updateVelocity();
  }
}

void TargetPath::turn(double dt) {
  clock_s_ += dt;
  if (!turned_ && clock_s_ >= p_params_.turn_after_s - 1e-12) {
    turned_ = true;
    phi_ += turn_sign_ * p_params_.turn_angle_rad;
    updateVelocity();
  }
}

void TargetPath::initRecorded() {
  const auto& r = p_params_.recorded;
  if (!r) throw std::invalid_argument("target path recorded: no recording given");
  if (!(p_params_.recorded_time_scale > 0.0)) throw std::invalid_argument("target path recorded: time_scale must be > 0");
  if (!(p_params_.recorded_time_offset_s >= 0.0) || !(p_params_.recorded_time_offset_s < r->duration())) {
    throw std::invalid_argument("target path recorded: time_offset_s must be in [0, " + std::to_string(r->duration()) + ")");
  }
  rec_t0_ = r->startTime() + p_params_.recorded_time_offset_s;
  rec_p0_ = r->position(rec_t0_);
  rec_yaw_ = Quat(Eigen::AngleAxisd(p_params_.recorded_yaw_rad, Vec3::UnitZ()));
  has_attitude_ = r->hasAttitude();
  rec_clock_s_ = 0.0;
  advanceRecorded(0.0);
}

void TargetPath::advanceRecorded(double dt) {
  const auto& r = *p_params_.recorded;
  rec_clock_s_ += dt;
  double tau = rec_t0_ + p_params_.recorded_time_scale * rec_clock_s_;
  if (tau >= r.endTime()) {
    tau = r.endTime();
    ended_ = true;
  }
  p_ = start_ + rec_yaw_ * (r.position(tau) - rec_p0_);
  v_ = ended_ ? Vec3::Zero() : Vec3(p_params_.recorded_time_scale * (rec_yaw_ * r.velocity(tau)));
  phi_ = std::atan2(v_.y(), v_.x());
  theta_ = v_.norm() > 1e-12 ? std::acos(std::clamp(v_.z() / v_.norm(), -1.0, 1.0)) : M_PI / 2.0;
}

Quat TargetPath::attitude() const {
  if (!has_attitude_) return Quat::Identity();
  const auto& r = *p_params_.recorded;
  const double tau = std::min(rec_t0_ + p_params_.recorded_time_scale * rec_clock_s_, r.endTime());
  return (rec_yaw_ * r.attitude(tau)).normalized();
}

Vec3 relativeStart(const Vec3& carrier_p, double yaw, double d, double e, double angle, const CameraIntrinsics& cam) {
  // At zero tilt the camera is the world frame turned by the yaw about z, which
  // adds the yaw to the image direction.
  return carrier_p + backProjectPolar(cam, e, angle + yaw, d);
}

}  // namespace rmpcatch::sim
