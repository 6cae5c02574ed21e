#include "rmpcatch/planner/interceptor.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>

#include "rmpcatch/planner/planner.hpp"
#include "rmpcatch/rmp/rmp.hpp"

namespace rmpcatch::planner {

namespace {

constexpr double kAccelHorizonS = 2.0;  // the target's estimated acceleration acts at most this long

// v scaled down, direction kept, to a norm of at most `limit`.
void clampNorm(Eigen::Vector2d& v, double limit) {
  const double n = v.norm();
  if (n > limit) v *= limit / n;
}

// The tangents of the camera's half fields of view along image x and y.
Eigen::Vector2d halfFieldTangents(const CameraIntrinsics& k) {
  return {0.5 * k.width_px / k.fx_px, 0.5 * k.height_px / k.fy_px};
}

void require(bool ok, const std::string& field, const std::string& range) {
  if (!ok) throw std::invalid_argument("planner.interceptor." + field + ": must be in " + range);
}

}  // namespace

const std::vector<InterceptorField>& interceptorFields() {
  using P = InterceptorParams;
  static const std::vector<InterceptorField> kFields = {
      {"follow_height_m", &P::follow_height_m, Range::closed(0.5, 30.0)},
      {"time_to_go_min_s", &P::time_to_go_min_s, Range::closed(0.1, 10.0)},
      {"closing_speed_base_mps", &P::closing_speed_base_mps, Range::openClosed(0.0, 30.0)},
      {"closing_speed_gain", &P::closing_speed_gain, Range::closed(0.0, 5.0)},
      {"velocity_gain_per_s", &P::velocity_gain_per_s, Range::openClosed(0.0, 50.0)},
      {"target_accel_feedforward", &P::target_accel_feedforward, Range::closed(0.0, 1.0)},
      {"lead_max_s", &P::lead_max_s, Range::closed(0.0, 10.0)},
      {"capture_speed_mps", &P::capture_speed_mps, Range::openClosed(0.0, 10.0)},
      {"capture_speed_margin_mps", &P::capture_speed_margin_mps, Range::closed(0.0, 5.0)},
      {"final_climb_fast_mps", &P::final_climb_fast_mps, Range::closed(0.0, 10.0)},
      {"final_brake_mps2", &P::final_brake_mps2, Range::openClosed(0.0, 20.0)},
      {"final_capture_gap_m", &P::final_capture_gap_m, Range::closed(0.0, 10.0)},
      {"final_enter_radius_m", &P::final_enter_radius_m, Range::openClosed(0.0, 5.0)},
      {"final_exit_radius_m", &P::final_exit_radius_m, Range::openClosed(0.0, 10.0)},
      {"final_velocity_gain_per_s", &P::final_velocity_gain_per_s, Range::openClosed(0.0, 50.0)},
      {"final_view_slow", &P::final_view_slow, Range::closed(0.0, 2.0)},
      {"final_view_open", &P::final_view_open, Range::closed(0.0, 2.0)},
      {"final_view_tolerance_m", &P::final_view_tolerance_m, Range::closed(0.0, 2.0)},
      {"final_stage_gap_m", &P::final_stage_gap_m, Range::closed(0.0, 5.0)},
      {"final_stage_gain_per_s", &P::final_stage_gain_per_s, Range::openClosed(0.0, 50.0)},
      {"final_commit_radius_m", &P::final_commit_radius_m, Range::openClosed(0.0, 2.0)},
      {"final_abort_radius_m", &P::final_abort_radius_m, Range::openClosed(0.0, 5.0)},
      {"final_commit_band_m", &P::final_commit_band_m, Range::closed(0.0, 5.0)},
      {"final_commit_gain_per_s", &P::final_commit_gain_per_s, Range::openClosed(0.0, 50.0)},
      {"disturbance_tau_s", &P::disturbance_tau_s, Range::closed(0.0, 100.0)},
      {"disturbance_limit_mps2", &P::disturbance_limit_mps2, Range::closed(0.0, 20.0)},
      {"disturbance_residual_limit_mps2", &P::disturbance_residual_limit_mps2, Range::closed(0.0, 20.0)},
      {"view_margin", &P::view_margin, Range::open(0.0, 1.0)},
      {"view_gain_per_s2", &P::view_gain_per_s2, Range::closed(0.0, 100.0)},
      {"view_metric", &P::view_metric, Range::closed(0.0, 1000.0)},
      {"ground_band_m", &P::ground_band_m, Range::closed(0.0, 20.0)},
      {"ground_decel_mps2", &P::ground_decel_mps2, Range::openClosed(0.0, 9.0)},
      {"ground_lookahead_s", &P::ground_lookahead_s, Range::closed(0.0, 10.0)},
      {"ground_gain_per_s", &P::ground_gain_per_s, Range::openClosed(0.0, 50.0)},
      {"ground_metric", &P::ground_metric, Range::closed(0.0, 1e4)},
      {"strike_horizon_s", &P::strike_horizon_s, Range::closed(0.0, 5.0)},
      {"strike_min_s", &P::strike_min_s, Range::closed(0.05, 5.0)},
      {"strike_step_s", &P::strike_step_s, Range::closed(0.01, 1.0)},
      {"strike_gap_m", &P::strike_gap_m, Range::closed(0.0, 5.0)},
      {"strike_rise_mps", &P::strike_rise_mps, Range::closed(0.0, 10.0)},
      {"memory_s", &P::memory_s, Range::closed(0.0, 600.0)},
      {"memory_min_age_s", &P::memory_min_age_s, Range::closed(0.1, 60.0)},
      {"memory_match_m", &P::memory_match_m, Range::openClosed(0.0, 20.0)},
      {"memory_match_mps", &P::memory_match_mps, Range::openClosed(0.0, 20.0)},
      {"watch_window_s", &P::watch_window_s, Range::closed(0.0, 60.0)},
      {"watch_speed_min_mps", &P::watch_speed_min_mps, Range::closed(0.0, 50.0)},
      {"watch_view_fraction", &P::watch_view_fraction, Range::openClosed(0.0, 1.0)},
      {"watch_depth_max_m", &P::watch_depth_max_m, Range::closed(0.5, 50.0)},
      {"watch_accel_max_mps2", &P::watch_accel_max_mps2, Range::openClosed(0.0, 20.0)},
      {"watch_cone_fraction", &P::watch_cone_fraction, Range::closed(0.0, 1.0)},
      {"strike_horizon_free_s", &P::strike_horizon_free_s, Range::closed(0.0, 5.0)},
      {"envelope_margin", &P::envelope_margin, Range::openClosed(0.0, 1.0)},
  };
  return kFields;
}

void validate(const InterceptorParams& p) {
  for (const InterceptorField& f : interceptorFields()) require(f.range.contains(p.*f.member), f.key, f.range.str());
  require(p.final_exit_radius_m >= p.final_enter_radius_m, "final_exit_radius_m",
          "[final_enter_radius_m, 10]");
  require(p.final_view_open == 0.0 || p.final_view_open > p.final_view_slow, "final_view_open",
          "0 (off) or (final_view_slow, 2]");
  require(p.final_abort_radius_m >= p.final_commit_radius_m, "final_abort_radius_m",
          "[final_commit_radius_m, 5]");
  require(p.capture_speed_margin_mps < p.capture_speed_mps, "capture_speed_margin_mps", "[0, capture_speed_mps)");
  require(kLookaheadSamples.contains(p.ground_lookahead_samples), "ground_lookahead_samples",
          "integers " + kLookaheadSamples.str());
  require(p.strike_horizon_s == 0.0 || p.strike_horizon_s >= p.strike_min_s, "strike_horizon_s",
          "0 (off) or [strike_min_s, 5]");
  require(p.num_points >= 2 && p.num_points <= 100000, "num_points", "integers [2, 100000]");
  require(p.dt_s > 0.0 && p.dt_s <= 1.0, "dt_s", "(0, 1]");
}

Vec3 TargetPrediction::positionAt(double t) const {
  const double tau = std::max(0.0, t - t_s);
  if (replaying()) {
    Vec3 p, v;
    memory->at(replay.t_s + std::min(tau, replay.span_s), p, v);
    return p + replay.offset + v * std::max(0.0, tau - replay.span_s);
  }
  const double ta = std::min(tau, kAccelHorizonS);  // constant acceleration, then constant velocity
  return p_world + v_world * tau + a_world * (ta * (tau - 0.5 * ta));
}

Vec3 TargetPrediction::velocityAt(double t) const {
  const double tau = std::max(0.0, t - t_s);
  if (replaying()) {
    Vec3 p, v;
    memory->at(replay.t_s + std::min(tau, replay.span_s), p, v);
    return v;
  }
  return v_world + a_world * std::min(tau, kAccelHorizonS);
}

Vec3 TargetPrediction::accelerationAt(double t) const {
  if (replaying()) return (velocityAt(t + 0.05) - velocityAt(std::max(t_s, t - 0.05))) / 0.1;
  return t - t_s < kAccelHorizonS ? a_world : Vec3::Zero();
}

const char* phaseName(InterceptPhase p) {
  switch (p) {
    case InterceptPhase::kNoTarget: return "no_target";
    case InterceptPhase::kApproach: return "approach";
    case InterceptPhase::kFinal: return "final";
    case InterceptPhase::kStrike: return "strike";
  }
  return "?";
}

InterceptorPlanner::InterceptorPlanner(const InterceptorParams& params, const CameraIntrinsics& camera,
                                       const AccelerationEnvelope& envelope, bool catching)
    : p_(params), camera_(camera), catching_(catching),
      memory_(TrackMemoryParams{params.memory_s, params.memory_min_age_s, params.memory_match_m,
                                params.memory_match_mps, 0.1}) {
  validate(p_);
  setEnvelope(envelope);
}

void InterceptorPlanner::setEnvelope(const AccelerationEnvelope& envelope) {
  // Headroom for the tracking controller: the plan stays within a fraction of
  // the thrust range above hover and of the tilt limit.
  envelope_ = envelope;
  const double hover_n = envelope.mass_kg * envelope.gravity_mps2;
  envelope_.thrust_max_n = hover_n + p_.envelope_margin * (envelope.thrust_max_n - hover_n);
  envelope_.thrust_min_n = hover_n - p_.envelope_margin * (hover_n - envelope.thrust_min_n);
  envelope_.max_tilt_rad = p_.envelope_margin * envelope.max_tilt_rad;
}

double InterceptorPlanner::clearanceAhead(const Vec3& p, const Vec3& v) const {
  const int n = p_.ground_lookahead_samples;
  double z_max = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; ++k) {
    const double tau = n > 1 ? p_.ground_lookahead_s * k / (n - 1) : 0.0;
    const double z = terrainAt(p.x() + v.x() * tau, p.y() + v.y() * tau);
    if (std::isfinite(z)) z_max = std::max(z_max, z);
  }
  return p.z() - z_max;  // +inf without terrain information
}

double InterceptorPlanner::finalClimbScale(const Vec3& target_p, const Vec3& p) const {
  if (p_.final_view_open <= 0.0) return 1.0;
  const double dz = std::max(target_p.z() - p.z(), 0.05);
  const double e = std::max(0.0, (target_p - p).head<2>().norm() - p_.final_view_tolerance_m);
  const double n_lim = halfFieldTangents(camera_).minCoeff();
  const double n = e / dz;
  const double lo = p_.final_view_slow * n_lim, hi = p_.final_view_open * n_lim;
  return 1.0 - 2.0 * std::clamp((n - lo) / (hi - lo), 0.0, 1.0);
}

double InterceptorPlanner::finalClimbSpeed(double dz) const {
  const double c = plannedCaptureSpeed();
  if (p_.final_climb_fast_mps <= c) return c;
  const double room = std::max(0.0, dz - p_.final_capture_gap_m);
  return std::min(p_.final_climb_fast_mps, std::sqrt(c * c + 2.0 * p_.final_brake_mps2 * room));
}

double InterceptorPlanner::finalStageSpeed(double dz, double* slope) const {
  // Linear near the stage gap (gain k), a braking profile sqrt(2 b d) above it,
  // joined where they meet (d0 = 2 b / k²), at most the fast climb (c when fast ≤ c).
  const double d = dz - stageHeight();
  const double k = p_.final_stage_gain_per_s, b = p_.final_brake_mps2;
  const double d0 = 2.0 * b / (k * k);
  double w = 0.0, dw = 0.0;
  if (d <= d0) {
    w = k * d, dw = k;
  } else {
    w = std::sqrt(2.0 * b * d), dw = b / w;
  }
  const double w_max = std::max(p_.final_climb_fast_mps, plannedCaptureSpeed());  // as finalClimbSpeed
  if (w > w_max) w = w_max, dw = 0.0;
  if (slope) *slope = dw;
  return w;
}

// The final approach's attractor: horizontally onto the target's predicted
// position, vertically the staged or committed climb relative to the target.
Vec3 InterceptorPlanner::finalAttractor(double t, const Vec3& p, const Vec3& v, const TargetPrediction& target,
                                        InterceptLeaves& lv) const {
  const Vec3 pt = target.positionAt(t);
  Vec3 a_att;
  const double t_go = p_.time_to_go_min_s * 0.5;
  // (aim − p)/t_go = v_target + (p_target − p)/t_go for a constant-velocity target.
  const Vec3 aim = target.positionAt(t + t_go);
  Vec3 v_des = (aim - p) / t_go;
  // The view guard scales the climb; it opens the gap at the capture speed.
  const double dz = pt.z() - p.z();
  const double s = finalClimbScale(pt, p);
  const Vec3 vt = target.velocityAt(t);
  const double c = plannedCaptureSpeed();
  if (committed()) {
    const double climb = finalClimbSpeed(dz);
    v_des.z() = vt.z() + (s >= 0.0 ? s * climb : s * c);
    a_att = p_.final_velocity_gain_per_s * (v_des - v);
    if (staging()) a_att.z() = p_.final_commit_gain_per_s * (v_des.z() - v.z());
    // Braking feed-forward: d/dt of the profile sqrt(c² + 2 b (Δz − gap)) is
    // (b / climb) dΔz/dt, with dΔz/dt = v_target,z − v_z.
    if (s > 0.0 && climb > c && climb < p_.final_climb_fast_mps)
      a_att.z() += s * p_.final_brake_mps2 / climb * (vt.z() - v.z());
    lv.time_to_go_s = std::max(0.0, dz) / climb;
  } else {
    // Stage: close to the stage gap and hold there (the view guard may
    // still hold or open it); the same feed-forward along the profile.
    double slope = 0.0;
    const double w = finalStageSpeed(dz, &slope);
    // A carrier closer than the stage gap backs off whatever the guard says;
    // a guard that opens the gap opens it at least at c.
    const double scale = s >= 0.0 ? (w >= 0.0 ? s : 1.0) : (w < s * c ? 1.0 : 0.0);
    v_des.z() = vt.z() + (scale > 0.0 ? scale * w : s * c);
    a_att = p_.final_velocity_gain_per_s * (v_des - v);
    a_att.z() += scale * slope * (vt.z() - v.z());
    lv.time_to_go_s = std::max(0.0, dz) / c;
  }
  lv.goal_world = pt;
  return a_att;
}

// The approach's attractor: to the intercept point `follow_height_m` below the
// target, closing at most at the scheduled closing speed relative to it.
Vec3 InterceptorPlanner::approachAttractor(double t, const Vec3& p, const Vec3& v, const TargetPrediction& target,
                                           double z_floor, InterceptLeaves& lv) const {
  if (watch_.active) {
    // Watch: to the fixed goal under the track's centre, at most the closing speed.
    Vec3 goal = watch_.goal;
    goal.z() = std::max(goal.z(), z_floor);
    const double range = (goal - p).norm();
    const double v_close = p_.closing_speed_base_mps + p_.closing_speed_gain * target.v_world.norm();
    const double t_go = std::max(p_.time_to_go_min_s, range / v_close);
    lv.goal_world = goal;
    lv.time_to_go_s = t_go;
    return p_.velocity_gain_per_s * ((goal - p) / t_go - v);
  }
  const Vec3 pt = target.positionAt(t);
  const double speed = target.v_world.norm();  // scheduled from the estimate, never from the scenario
  const double v_close = p_.closing_speed_base_mps + p_.closing_speed_gain * speed;
  Vec3 goal = pt - Vec3(0, 0, p_.follow_height_m);
  goal.z() = std::max(goal.z(), z_floor);
  const double range = (goal - p).norm();
  const double t_go = std::max(p_.time_to_go_min_s, range / v_close);
  // The intercept point: where the goal will be after t_go; the velocity
  // that gets there in t_go, which equals v_target + (goal − p)/t_go for a
  // constant-velocity target.
  const double lead = p_.lead_max_s > 0.0 ? std::min(t_go, p_.lead_max_s) : t_go;
  Vec3 aim = target.positionAt(t + lead) - Vec3(0, 0, p_.follow_height_m);
  aim.z() = std::max(aim.z(), z_floor);
  const Vec3 v_des = (aim - p) / t_go;
  lv.goal_world = aim;
  lv.time_to_go_s = t_go;
  return p_.velocity_gain_per_s * (v_des - v);
}

// Keep in view: normalised image coordinates n = b / Δz (zero tilt); a
// sideways leaf beyond view_margin of the half field of view.
void InterceptorPlanner::addViewLeaf(double t, const Vec3& p, const Vec3& v, double yaw_rad,
                                     const TargetPrediction& target, rmp::MetricSum<3>& sum,
                                     InterceptLeaves& lv) const {
  const Vec3 pt = target.positionAt(t);
  const double dz = pt.z() - p.z();
  if (dz > 0.5) {
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    const Vec3 d = pt - p;
    const Eigen::Vector2d n((d.x() * c + d.y() * s) / dz, (-d.x() * s + d.y() * c) / dz);
    const Eigen::Vector2d n_max = halfFieldTangents(camera_);
    rmp::Jac<2, 3> J;
    J << -c / dz, -s / dz, n.x() / dz, s / dz, -c / dz, n.y() / dz;
    const Eigen::Vector2d n_dot = J * (v - target.velocityAt(t));
    // The pullback sees only the horizontal columns: a target drifting to the
    // edge is followed sideways, never by descending (the thesis's recover
    // mode dives because its image leaf pulls along z; SPEC, issue 9).
    J.col(2).setZero();
    rmp::Rmp<2> leaf;
    for (int i = 0; i < 2; ++i) {
      const double edge = p_.view_margin * n_max(i);
      const double excess = std::fabs(n(i)) - edge;
      if (!(excess > 0.0)) continue;
      const double sgn = n(i) > 0.0 ? 1.0 : -1.0;
      const double outward_rate = std::max(0.0, sgn * n_dot(i));
      // In metres: the lateral excess times the gain, the outward drift damped.
      leaf.f(i) = -sgn * (p_.view_gain_per_s2 * excess + 2.0 * outward_rate);
      const double w = std::min(4.0, excess / ((1.0 - p_.view_margin) * n_max(i)));
      leaf.A(i, i) = p_.view_metric * w * w * dz * dz;  // ×Δz² so JᵀAJ is on the attractor's scale
      lv.view_active = true;
    }
    if (lv.view_active) {
      sum.add<2>(leaf, J);
      lv.a_view = rmp::pulledAcceleration<2, 3>(leaf, J);
    }
  }
}

// Terrain barrier: bound the descent rate over the clearance ahead.
void InterceptorPlanner::addGroundLeaf(double clearance, const Vec3& v, rmp::MetricSum<3>& sum,
                                       InterceptLeaves& lv) const {
  const double room = clearance - p_.ground_band_m;
  const double v_min = room > 0.0 ? -std::sqrt(2.0 * p_.ground_decel_mps2 * room) : std::min(2.0, -room);
  const double violation = v_min - v.z();  // > 0: descending faster than allowed
  const double ramp = std::clamp((violation + 1.0) / 1.0, 0.0, 1.0);  // starts 1 m/s before the bound
  if (ramp > 0.0) {
    rmp::Rmp<1> leaf;
    leaf.f(0) = std::max(0.0, p_.ground_gain_per_s * violation);
    leaf.A(0, 0) = p_.ground_metric * ramp * ramp;
    rmp::Jac<1, 3> J;
    J << 0.0, 0.0, 1.0;
    sum.add<1>(leaf, J);
    lv.a_ground = Vec3(0, 0, leaf.f(0));
    lv.ground_active = true;
  }
}

Vec3 InterceptorPlanner::acceleration(InterceptPhase phase, double t, const Vec3& p, const Vec3& v,
                                      double yaw_rad, const TargetPrediction& target,
                                      InterceptLeaves* leaves) const {
  InterceptLeaves lv;
  rmp::MetricSum<3> sum;
  const double clearance = clearanceAhead(p, v);
  const double z_floor = p.z() - clearance + p_.ground_band_m;  // lowest height a goal may have
  lv.clearance_ahead_m = clearance;

  // Attractor: to the intercept point, damping the velocity relative to the target.
  Vec3 a_att = -p_.velocity_gain_per_s * v;  // no target: brake to rest
  if (target.valid && phase != InterceptPhase::kNoTarget) {
    a_att = phase == InterceptPhase::kFinal ? finalAttractor(t, p, v, target, lv)
                                            : approachAttractor(t, p, v, target, z_floor, lv);
    if (watch_.active && phase != InterceptPhase::kFinal) {
      // The watch holds its own goal: no feed-forward of the target's manoeuvres.
    } else if (target.replaying()) {
      a_att += p_.target_accel_feedforward * target.accelerationAt(t);
    } else if (t - target.t_s < kAccelHorizonS) {
      a_att += p_.target_accel_feedforward * target.a_world;
    }
  }
  sum.add(rmp::Rmp<3>{a_att, rmp::Mat<3>::Identity()});
  lv.a_attractor = a_att;

  // Watching, the depth keeps the track in view: no sideways pull toward the target.
  if (target.valid && phase == InterceptPhase::kApproach && p_.view_metric > 0.0 && !watch_.active)
    addViewLeaf(t, p, v, yaw_rad, target, sum, lv);
  if (std::isfinite(clearance) && p_.ground_metric > 0.0) addGroundLeaf(clearance, v, sum, lv);

  Vec3 a_raw = sum.resolve(1e-9);
  if (watch_.active && p_.watch_cone_fraction > 0.0 && target.valid && phase == InterceptPhase::kApproach &&
      a_raw.allFinite())
    a_raw = watchViewClamp(t, p, yaw_rad, target, a_raw);
  Vec3 a = envelope_.clamp(a_raw.allFinite() ? a_raw : Vec3::Zero());
  lv.clamped = (a - a_raw).norm() > 1e-12;
  lv.a_sum = a;
  if (leaves) *leaves = lv;
  return a;
}

void InterceptorPlanner::plan(double t_s, const CarrierState& carrier, const TargetPrediction& estimate,
                              Trajectory& out) {
  // The track memory: keep the estimate, and predict by the matched past when there is one.
  TargetPrediction target = estimate;
  if (memory_.enabled() && estimate.valid) {
    memory_.add(estimate.t_s, estimate.p_world, estimate.v_world);
    target.memory = &memory_;
    target.replay = memory_.match(estimate.t_s, estimate.p_world, estimate.v_world);
  }
  last_target_ = target;
  updateWatch(t_s, yawOf(carrier.q_world_body), target);
  updatePhase(t_s, carrier, target);
  searchStrike(t_s, carrier, target);
  if (strike_.found) phase_ = InterceptPhase::kStrike;

  const bool estimate_push = p_.disturbance_tau_s > 0.0;
  if (estimate_push) updateDisturbance(t_s, carrier);
  const Vec3 d(disturbance_.x(), disturbance_.y(), 0.0);

  const double yaw = yawOf(carrier.q_world_body);
  out.t_start_s = t_s;
  out.dt_s = p_.dt_s;
  out.points.resize(static_cast<std::size_t>(p_.num_points));
  Vec3 p = carrier.p_world, v = carrier.v_world;
  if (phase_ == InterceptPhase::kStrike) {
    for (TrajectoryPoint& tp : out.points) tp.yaw_rad = yaw;
    writeStrike(out, d, estimate_push);
  }
  for (int i = 0; phase_ != InterceptPhase::kStrike && i < p_.num_points; ++i) {
    const double t = t_s + i * p_.dt_s;
    InterceptLeaves* lv = i == 0 ? &first_ : nullptr;
    const Vec3 a = acceleration(phase_, t, p, v, yaw, target, lv);
    TrajectoryPoint& tp = out.points[static_cast<std::size_t>(i)];
    tp.p_world = p;
    tp.v_world = v;
    // Ask for a − d̂ (within the envelope), expect what that gives with d̂.
    tp.a_world = estimate_push ? envelope_.clamp(a - d) : a;
    tp.yaw_rad = yaw;
    // Semi-implicit Euler.
    v += p_.dt_s * (estimate_push ? Vec3(tp.a_world + d) : a);
    p += p_.dt_s * v;
  }
  // Kept for the next replanning: the disturbance residual reads its
  // velocities, the strike its acceleration now.
  if (estimate_push || p_.strike_horizon_s > 0.0) {
    prev_plan_t0_s_ = t_s;
    prev_plan_ = out.points;
  }
}

// Phase switches, once per replanning, with hysteresis on the horizontal
// error; in the final approach, stage and commit.
void InterceptorPlanner::updatePhase(double t_s, const CarrierState& carrier, const TargetPrediction& target) {
  if (!target.valid) {
    phase_ = InterceptPhase::kNoTarget;
  } else {
    const Vec3 pt = target.positionAt(t_s);
    const double e_h = (pt - carrier.p_world).head<2>().norm();
    // Watching, the final approach starts only from the follow height (the strike brings it there).
    const bool above = pt.z() > carrier.p_world.z() - 0.3 &&
                       (!watch_.active || pt.z() - carrier.p_world.z() < p_.follow_height_m + 1.0);
    if (phase_ != InterceptPhase::kFinal) {
      phase_ = catching_ && above && e_h < p_.final_enter_radius_m ? InterceptPhase::kFinal : InterceptPhase::kApproach;
    } else if (!above || e_h > p_.final_exit_radius_m) {
      phase_ = InterceptPhase::kApproach;
    }
    if (phase_ == InterceptPhase::kFinal && staging()) {
      // Stage and commit: the predicted miss when the centres are level, if
      // both kept their velocities and the carrier climbed at capture speed.
      const Vec3 d = pt - carrier.p_world;
      const Vec3 u = target.velocityAt(t_s) - carrier.v_world;
      const double t_contact = std::max(0.0, d.z()) / plannedCaptureSpeed();
      const double miss = (d + u * t_contact).head<2>().norm();
      if (!committed_) {
        committed_ = d.z() <= stageHeight() + p_.final_commit_band_m && e_h < p_.final_commit_radius_m &&
                     miss < p_.final_commit_radius_m;
      } else if (miss > p_.final_abort_radius_m) {
        committed_ = false;
      }
    }
  }
  if (phase_ != InterceptPhase::kFinal) committed_ = false;
}

// The disturbance estimate: what the carrier's velocity did beyond the previous
// plan's prediction.
void InterceptorPlanner::updateDisturbance(double t_s, const CarrierState& carrier) {
  if (!prev_plan_.empty()) {
    const double dt = t_s - prev_plan_t0_s_;
    const double k = std::round(dt / p_.dt_s);  // ≥ 1: at least one plan step since
    if (k >= 1.0 && k < static_cast<double>(prev_plan_.size())) {
      const Vec3& v_pred = prev_plan_[static_cast<std::size_t>(k)].v_world;
      Eigen::Vector2d r = (carrier.v_world - v_pred).head<2>() / dt;
      // A steady push changes slowly; a large residual is the carrier's own lag in a manoeuvre.
      clampNorm(r, p_.disturbance_residual_limit_mps2);
      disturbance_ += std::min(1.0, dt / p_.disturbance_tau_s) * r;
      clampNorm(disturbance_, p_.disturbance_limit_mps2);
    }
  }
}

void InterceptorPlanner::searchStrike(double t_s, const CarrierState& carrier, const TargetPrediction& target) {
  const Strike before = strike_;
  strike_ = Strike{};
  // The strike brings the carrier under the target; the final approach takes the last gap.
  if (!catching_ || !target.valid || !(p_.strike_horizon_s > 0.0) || phase_ == InterceptPhase::kFinal) return;
  // The strike starts from the acceleration the previous plan asks for now.
  Vec3 a0 = Vec3::Zero();
  if (!prev_plan_.empty()) {
    const double k = std::round((t_s - prev_plan_t0_s_) / p_.dt_s);
    if (k >= 0.0 && k < static_cast<double>(prev_plan_.size())) a0 = prev_plan_[static_cast<std::size_t>(k)].a_world;
  }
  const double clearance = clearanceAhead(carrier.p_world, carrier.v_world);
  const double z_floor = std::isfinite(clearance) ? carrier.p_world.z() - clearance + p_.ground_band_m
                                                  : -std::numeric_limits<double>::infinity();
  const TargetFuture future = [&target](double t, Vec3& p, Vec3& v, Vec3& a) {
    p = target.positionAt(t);
    v = target.velocityAt(t);
    a = target.accelerationAt(t);
  };
  StrikeSettings s;
  s.horizon_s = target.replaying() ? p_.strike_horizon_s : std::min(p_.strike_horizon_s, p_.strike_horizon_free_s);
  if (s.horizon_s < p_.strike_min_s) return;
  s.min_s = p_.strike_min_s;
  // Striking already: keep to its time of capture (the search may end sooner
  // than strike_min_s), so that the capture comes instead of receding.
  if (before.found) {
    const double left = before.primitive.T - (t_s - before.t0_s);
    s.min_s = std::clamp(left - 2.0 * p_.strike_step_s, p_.strike_step_s, p_.strike_min_s);
  }
  s.step_s = p_.strike_step_s;
  s.gap_m = p_.strike_gap_m;
  s.rise_mps = p_.strike_rise_mps;
  strike_ = findStrike(t_s, carrier.p_world, carrier.v_world, a0, future, capture_height_m_, z_floor, envelope_, s);
  // Watching, a strike under way is flown to its end when the new prediction
  // has no strike of its own (the track memory's replay jumps between laps);
  // the final approach takes the last gap.
  if (!strike_.found && before.found && watch_.active) {
    const double left = before.primitive.T - (t_s - before.t0_s);
    if (left > p_.strike_step_s) strike_ = before;
  }
}

// The watch's view cone: the thrust direction a + g e_z tilts the upward
// camera; per camera axis the target's angle from the optical axis, atan(d_i /
// Δz) − atan(a_i / (g + a_z)), is kept within watch_cone_fraction of the half
// field (one-axis tilts; exact for each axis alone), and inside it the
// horizontal acceleration is at most watch_accel_max_mps2.
Vec3 InterceptorPlanner::watchViewClamp(double t, const Vec3& p, double yaw_rad, const TargetPrediction& target,
                                        const Vec3& a) const {
  const Vec3 d = target.positionAt(t) - p;
  if (!(d.z() > 0.5)) return a;
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  const double g = std::max(1.0, envelope_.gravity_mps2 + a.z());
  Eigen::Vector2d a_cam(a.x() * c + a.y() * s, -a.x() * s + a.y() * c);
  clampNorm(a_cam, p_.watch_accel_max_mps2);
  const double d_cam[2] = {d.x() * c + d.y() * s, -d.x() * s + d.y() * c};
  const Eigen::Vector2d n_lim = halfFieldTangents(camera_);
  constexpr double kMaxAngle = 1.4;  // rad: the interval's ends stay finite
  for (int i = 0; i < 2; ++i) {
    const double phi = std::atan2(d_cam[i], d.z());
    const double theta = p_.watch_cone_fraction * std::atan(n_lim[i]);
    const double lo = g * std::tan(std::clamp(phi - theta, -kMaxAngle, kMaxAngle));
    const double hi = g * std::tan(std::clamp(phi + theta, -kMaxAngle, kMaxAngle));
    a_cam(i) = std::clamp(a_cam(i), lo, hi);
  }
  return Vec3(a_cam.x() * c - a_cam.y() * s, a_cam.x() * s + a_cam.y() * c, a.z());
}

void InterceptorPlanner::updateWatch(double t_s, double yaw_rad, const TargetPrediction& target) {
  watch_.active = false;
  if (!(p_.watch_window_s > 0.0)) return;
  if (!target.valid) {
    watch_track_.clear();
    return;
  }
  if (watch_track_.empty() || t_s >= watch_track_.back().t_s + 0.1 - 1e-9)
    watch_track_.push_back({target.t_s, target.p_world, target.v_world});
  std::size_t old = 0;
  while (old < watch_track_.size() && watch_track_[old].t_s < t_s - p_.watch_window_s) ++old;
  if (old > 0) watch_track_.erase(watch_track_.begin(), watch_track_.begin() + static_cast<std::ptrdiff_t>(old));
  // The track's centre, mean height and mean speed.
  Vec3 c = Vec3::Zero();
  double speed = 0.0;
  for (const TrackPoint& k : watch_track_) c += k.p, speed += k.v.norm();
  const double n = static_cast<double>(watch_track_.size());
  c /= n;
  speed /= n;
  if (!(speed > p_.watch_speed_min_mps)) return;
  // Its spread in the camera's axes (the carrier's yaw; the plan holds it).
  const double cy = std::cos(yaw_rad), sy = std::sin(yaw_rad);
  double ex = 0.0, ey = 0.0;
  for (const TrackPoint& k : watch_track_) {
    const Vec3 d = k.p - c;
    ex = std::max(ex, std::fabs(d.x() * cy + d.y() * sy));
    ey = std::max(ey, std::fabs(-d.x() * sy + d.y() * cy));
  }
  const Eigen::Vector2d n_view = p_.watch_view_fraction * halfFieldTangents(camera_);
  const double depth = std::clamp(std::max(ex / n_view.x(), ey / n_view.y()), p_.follow_height_m,
                                  std::max(p_.follow_height_m, p_.watch_depth_max_m));
  watch_.active = true;
  watch_.goal = Vec3(c.x(), c.y(), c.z() - depth);
}

void InterceptorPlanner::writeStrike(Trajectory& out, const Vec3& d, bool estimate_push) {
  const Primitive& prim = strike_.primitive;
  const Vec3 p_end = prim.position(prim.T), v_end = prim.velocity(prim.T);
  for (std::size_t i = 0; i < out.points.size(); ++i) {
    const double tau = static_cast<double>(i) * p_.dt_s + (out.t_start_s - strike_.t0_s);  // a kept strike: on along it
    TrajectoryPoint& tp = out.points[i];
    // After T: on at the target's velocity plus the rise, through the net.
    tp.p_world = tau <= prim.T ? prim.position(tau) : Vec3(p_end + v_end * (tau - prim.T));
    tp.v_world = tau <= prim.T ? prim.velocity(tau) : v_end;
    const Vec3 a = tau <= prim.T ? prim.acceleration(tau) : Vec3::Zero();
    tp.a_world = estimate_push ? envelope_.clamp(a - d) : a;
  }
  first_ = InterceptLeaves{};
  first_.a_attractor = first_.a_sum = out.points.front().a_world;
  first_.goal_world = p_end;
  first_.time_to_go_s = prim.T - (out.t_start_s - strike_.t0_s);
}

}  // namespace rmpcatch::planner
