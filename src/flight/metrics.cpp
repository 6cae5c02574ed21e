#include "rmpcatch/flight/metrics.hpp"

#include <algorithm>
#include <cmath>

#include "rmpcatch/common/camera_model.hpp"
#include "rmpcatch/control/rotor_power.hpp"
#include "rmpcatch/planner/planner.hpp"

namespace rmpcatch::flight {

namespace {
constexpr double kLagsS[2] = {0.5, 1.0};
}

MetricsObserver::MetricsObserver(bool keep_series) : keep_series_(keep_series) {}
MetricsObserver::~MetricsObserver() = default;

void MetricsObserver::onStart(const Flight& f) {
  m_ = FlightMetrics{};
  sums_ = Sums{};
  issued_.clear();
  truth_.reset();
  const FlightParams& p = f.params();
  m_.detector = f.detectorName();
  m_.mode_names = f.pilot().modeNames();
  m_.time_in_mode_s.assign(m_.mode_names.size(), 0.0);
  // The rendered detector is compared frame by frame with the analytic one (noise-free).
  if (f.cameraOn() && p.perception.detector == PerceptionParams::Detector::kRendered) {
    truth_ = std::make_unique<render::AnalyticWorldDetector>(p.perception.intrinsics, p.perception.analytic);
  }
  series_ticks_ = periodTicks(10.0, f.timestep_s(), "series rate");
  for (int i = 0; i < 2; ++i) lag_ticks_[i] = static_cast<std::uint64_t>(std::llround(kLagsS[i] / f.timestep_s()));
  m_.envelope_up_accel_mps2 = f.envelope().up_max_mps2();
  m_.envelope_horizontal_accel_mps2 = f.envelope().horizontal_max_mps2();
  m_.rotor_failures = f.rotorFailures();
  recordPlan(f, f.activeTrajectory(), false);  // the hold until the pilot's first plan
  loop_start_ = std::chrono::steady_clock::now();
}

void MetricsObserver::onCameraFrame(const Flight& f, const Detection& raw, const Detection& measured) {
  if (truth_) {
    const Detection ref = truth_->detect(f.world(), raw.t_s);
    if (raw.valid && ref.valid) {
      const double dpx = std::hypot(raw.u_px - ref.u_px, raw.v_px - ref.v_px);
      const double dd = std::fabs(raw.d_m - ref.d_m);
      sums_.diff_px += dpx, sums_.diff_d += dd, ++sums_.n_both;
      sums_.diff_px_max = std::max(sums_.diff_px_max, dpx), sums_.diff_d_max = std::max(sums_.diff_d_max, dd);
    }
  }
  if (measured.valid) {
    ++sums_.n_valid;
    sums_.pix += std::hypot(measured.u_px, measured.v_px);
    ++sums_.n_pix;
  }
}

void MetricsObserver::recordPlan(const Flight& f, const Trajectory& tr, bool from_pilot) {
  issued_.push_back({f.tick(), tr});
  if (!from_pilot) return;
  for (const TrajectoryPoint& pt : tr.points) {
    const double a = pt.a_world.norm();
    if (!(m_.max_planned_accel_mps2 >= a)) m_.max_planned_accel_mps2 = a;
    if (!(m_.max_planned_up_accel_mps2 >= pt.a_world.z())) m_.max_planned_up_accel_mps2 = pt.a_world.z();
    ++sums_.planned_points;
    sums_.planned_outside += f.envelope().contains(pt.a_world, 1e-6) ? 0 : 1;
  }
}

void MetricsObserver::onPilotCall(const Flight& f, const PilotCall& call) {
  ++m_.replans;
  sums_.replan_us += call.wall_us;
  if (call.new_trajectory) recordPlan(f, *call.trajectory, true);
}

void MetricsObserver::onControl(const Flight& f, const control::ControlOutput& u) {
  const CarrierState& s = f.trueCarrier();
  const double t = f.time_s();
  sums_.sq_err += (s.p_world - u.reference.p_world).squaredNorm();
  ++sums_.n_ctrl;
  if (u.saturated()) m_.time_at_limit_s += f.timestep_s() * static_cast<double>(f.controlPeriodTicks());
  // The acceleration achieved over the last control period against what was
  // asked for at its start.
  if (sums_.have_prev_ctrl && t > sums_.prev_ctrl_t) {
    const Vec3 achieved = (s.v_world - sums_.prev_v) / (t - sums_.prev_ctrl_t);
    sums_.cmd_sq += (sums_.prev_cmd - achieved).squaredNorm();
    sums_.ref_sq += (sums_.prev_ref - achieved).squaredNorm();
    ++sums_.n_accel;
  }
  sums_.have_prev_ctrl = true;
  sums_.prev_ctrl_t = t;
  sums_.prev_v = s.v_world;
  sums_.prev_cmd = u.accel_cmd_world;
  sums_.prev_ref = u.reference.a_world;
}

void MetricsObserver::planErrors(const Flight& f) {
  const std::uint64_t k = f.tick();
  const double t = f.time_s();
  for (int i = 0; i < 2; ++i) {
    if (k < lag_ticks_[i]) continue;
    const std::uint64_t at = k - lag_ticks_[i];
    // The newest plan issued at or before t - lag.
    const Issued* plan = nullptr;
    for (auto it = issued_.rbegin(); it != issued_.rend(); ++it) {
      if (it->tick <= at) {
        plan = &*it;
        break;
      }
    }
    if (!plan || plan->trajectory.empty()) continue;
    sums_.plan_sq[i] += (f.trueCarrier().p_world - plan->trajectory.sample(t).p_world).squaredNorm();
    ++sums_.plan_n[i];
  }
  // Keep only what the longest lag can still need: the newest plan at or
  // before t - 1 s, and everything after it.
  const std::uint64_t keep_from = k >= lag_ticks_[1] ? k - lag_ticks_[1] : 0;
  while (issued_.size() > 1 && issued_[1].tick <= keep_from) issued_.pop_front();
}

void MetricsObserver::sample(const Flight& f) {
  const bool log_now = f.isAt(f.logPeriodTicks());
  const bool series_now = keep_series_ && f.isAt(series_ticks_);
  if (!log_now && !series_now) return;
  const sim::World& world = f.world();
  const CarrierState& state = f.trueCarrier();
  const double clearance = world.groundClearance();
  m_.min_ground_clearance_m = std::min(m_.min_ground_clearance_m, clearance);
  m_.max_speed_mps = std::max(m_.max_speed_mps, state.v_world.norm());
  const Vec3 tp = f.targetPosition();
  const double dist = (tp - state.p_world).norm();
  const double horiz = (tp - state.p_world).head<2>().norm();
  if (log_now) {
    sums_.dist += dist, sums_.horiz += horiz;
    ++sums_.n_dist;
    planErrors(f);
  }
  if (series_now) {
    const FlightParams& p = f.params();
    SeriesSample smp;
    smp.t_s = f.time_s();
    smp.mode = f.pilot().mode();
    // Pixel error: the truth as the real, tilted camera images it (noise-free),
    // like the thesis's "pixel error on the actual image".
    const Vec3 p_cam = cameraFromWorld(state, tp);
    if (p_cam.z() > p.planner.min_target_height_m) smp.pixel_error_px = projectPinhole(p.perception.intrinsics, p_cam).norm();
    // u, v: the zero-tilt projection the mode switches use (SPEC).
    bool in_front = false;
    const Eigen::Vector2d uv = planner::projectZeroTilt(state.p_world, planner::yawOf(state.q_world_body), tp,
                                                        p.perception.intrinsics, p.planner.min_target_height_m,
                                                        &in_front);
    if (in_front) smp.u_px = uv.x(), smp.v_px = uv.y();
    smp.horizontal_error_m = horiz;
    smp.distance_m = dist;
    smp.altitude_m = clearance;
    smp.target_clearance_m = tp.z() - world.terrainHeight(tp.x(), tp.y());
    m_.series.push_back(smp);
  }
}

void MetricsObserver::onTick(const Flight& f) {
  {
    static const control::RotorPowerModel kRotorPower;
    double p_w = 0.0;
    for (double th : f.world().rotorThrusts()) p_w += kRotorPower.power_w(th);
    m_.rotor_energy_j += p_w * f.timestep_s();
    m_.peak_rotor_power_w = std::max(m_.peak_rotor_power_w, p_w);
  }
  if (!m_.rotor_failures.empty() && f.tick() >= m_.rotor_failures.front().tick) {
    const CarrierState& s = f.carrier();
    if (f.tick() == m_.rotor_failures.front().tick) {
      sums_.failure_z0_m = s.p_world.z();
      m_.failure_altitude_loss_m = m_.failure_max_tilt_deg = m_.failure_max_yaw_rate_radps = 0.0;
    }
    const double cos_tilt = std::clamp(s.q_world_body.toRotationMatrix()(2, 2), -1.0, 1.0);
    m_.failure_altitude_loss_m = std::max(m_.failure_altitude_loss_m, sums_.failure_z0_m - s.p_world.z());
    m_.failure_max_tilt_deg = std::max(m_.failure_max_tilt_deg, std::acos(cos_tilt) * 180.0 / M_PI);
    m_.failure_max_yaw_rate_radps = std::max(m_.failure_max_yaw_rate_radps, std::fabs(s.omega_body.z()));
  }
  if (f.cameraOn()) {
    m_.max_detection_gap_s = std::max(m_.max_detection_gap_s, f.time_s() - f.lastValidDetection_s());
    const int mode = f.pilot().mode();
    if (mode >= 0 && mode < static_cast<int>(m_.time_in_mode_s.size())) {
      m_.time_in_mode_s[static_cast<std::size_t>(mode)] += f.timestep_s();
    }
    if (const estimation::CueTracker* cue = f.targetFeed().cue(); cue && f.isAt(f.logPeriodTicks())) cueSample(f, *cue);
    if (f.targetEstimator() && f.isAt(f.logPeriodTicks())) {
      const estimation::TargetTrack tr = f.targetTrackMean(f.time_s());
      if (tr.valid()) {
        sums_.est_p_sq += (tr.p_world - f.targetPosition()).squaredNorm();
        sums_.est_v_sq += (tr.v_world - f.targetVelocity()).squaredNorm();
        ++sums_.n_est;
      }
    }
  }
  sample(f);
}

// The designated cue track against the truth (the label of its last report).
void MetricsObserver::cueSample(const Flight& f, const estimation::CueTracker& cue) {
  const estimation::CueTrack* d = cue.designated();
  if (d) {
    ++sums_.cue_samples;
    if (d->truth_id == 0) ++sums_.cue_target_samples;
    if (std::isnan(m_.cue_first_designation_s)) m_.cue_first_designation_s = f.time_s();
  }
  if (!sums_.cue_handover_seen && !std::isnan(m_.cue_first_designation_s) &&
      f.lastValidDetection_s() > m_.cue_first_designation_s) {
    sums_.cue_handover_seen = true;
    m_.cue_target_at_handover = d ? (d->truth_id == 0 ? 1 : 0) : -1;
  }
}

namespace {

/// The relative state at the catch (net rule: the capture event; box rule: the
/// final states) or at a collision, from the flight's end state `fin`.
void recordCapture(const Flight& f, const CarrierState& fin, FlightMetrics& m) {
  const CaptureEvent& cap = f.capture();
  const bool caught =
      f.outcome() == Outcome::kCaught || f.outcome() == Outcome::kLanded || f.outcome() == Outcome::kReleased;
  if (caught && cap.happened) {  // net rule
    m.capture_relative_velocity_mps = cap.relative_velocity_world;
    m.capture_relative_speed_mps = cap.relative_velocity_world.norm();
    m.capture_horizontal_miss_m = cap.miss_m;
    m.capture_vertical_offset_m = cap.point_body.z();
  } else if (f.outcome() == Outcome::kCaught) {  // box rule
    const Vec3 d = f.world().targetPosition() - fin.p_world;
    m.capture_relative_velocity_mps = f.targetVelocity() - fin.v_world;
    m.capture_relative_speed_mps = m.capture_relative_velocity_mps.norm();
    m.capture_horizontal_miss_m = d.head<2>().norm();
    m.capture_vertical_offset_m = d.z();
  } else if (f.outcome() == Outcome::kCollision) {
    m.collision_relative_speed_mps = cap.relative_velocity_world.norm();
    m.collision_contact = cap.contact;
  }
  m.net_physics = f.netPhysics();
  if (const NetCapture& nc = f.netCapture(); f.netPhysics() && nc.entered) {
    m.net_entry_time_s = nc.entry_t_s;
    m.capture_impulse_ns = nc.impulse_ns;
    m.capture_peak_force_n = nc.peak_force_n;
    m.capture_altitude_loss_m = nc.altitude_loss_m;
    m.capture_peak_tilt_deg = nc.peak_tilt_rad * 180.0 / M_PI;
    m.net_retention_s = nc.retention_s;
  }
}

}  // namespace

void MetricsObserver::onEnd(const Flight& f) {
  if (const render::Renderer* r = f.drewWith()) {
    m_.render_backend = render::backendName(r->backend());
    m_.render_device = r->device();
  }
  m_.loop_wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_start_).count();
  m_.outcome = f.outcome();
  m_.sim_time_s = f.simTime_s();
  m_.physics_steps = f.physicsSteps();
  m_.time_to_catch_s = f.timeToCatch_s();
  if (const Engagement* e = f.engagement()) {
    m_.engagement = true;
    m_.engagement_record = e->record();
    m_.engagement_phase = engagementPhaseName(e->phase());
    if (f.outcome() == Outcome::kLanded || f.outcome() == Outcome::kReleased) m_.time_to_catch_s = e->record().capture_s;
  }
  if (const planner::Feasibility* b = f.feasibility()) {
    m_.feasibility_known = true;
    m_.feasible = b->feasible;
    m_.earliest_feasible_s = b->earliest_s;
  }
  // The tick that found the target lost counts its gap.
  if (f.outcome() == Outcome::kLost) {
    m_.max_detection_gap_s = std::max(m_.max_detection_gap_s, f.simTime_s() - f.lastValidDetection_s());
  }
  const sim::World& world = f.world();
  const CarrierState fin = world.carrierState();
  m_.decoy_frames = f.decoyFrames();
  m_.reacquisitions = f.reacquisitions();
  if (const estimation::CueTracker* cue = f.targetFeed().cue()) {
    m_.cue = true;
    const double log_dt = static_cast<double>(f.logPeriodTicks()) * f.timestep_s();
    m_.cue_designated_s = static_cast<double>(sums_.cue_samples) * log_dt;
    if (sums_.cue_samples) {
      m_.cue_designated_target_fraction =
          static_cast<double>(sums_.cue_target_samples) / static_cast<double>(sums_.cue_samples);
    }
    m_.cue_tracks_born = cue->tracksBorn();
    m_.cue_tracks_confirmed = cue->tracksConfirmed();
    m_.cue_designations = cue->designations();
  }
  m_.randomized = f.params().randomize.enabled;
  m_.random_draw = f.randomDraw();
  recordCapture(f, fin, m_);
  m_.final_distance_m = (world.targetPosition() - fin.p_world).norm();
  m_.min_ground_clearance_m = std::min(m_.min_ground_clearance_m, world.groundClearance());
  m_.tracking_rms_vs_active_plan_m = sums_.n_ctrl ? std::sqrt(sums_.sq_err / static_cast<double>(sums_.n_ctrl)) : 0.0;
  m_.mean_distance_m = sums_.n_dist ? sums_.dist / static_cast<double>(sums_.n_dist) : 0.0;
  m_.mean_horizontal_error_m = sums_.n_dist ? sums_.horiz / static_cast<double>(sums_.n_dist) : 0.0;
  m_.mean_pixel_error_px = sums_.n_pix ? sums_.pix / static_cast<double>(sums_.n_pix) : kNaN;
  m_.camera_frames = f.cameraFrames();
  m_.detection_rate_hz = m_.sim_time_s > 0 ? static_cast<double>(m_.camera_frames) / m_.sim_time_s : 0.0;
  m_.valid_detection_fraction =
      m_.camera_frames ? static_cast<double>(sums_.n_valid) / static_cast<double>(m_.camera_frames) : 0.0;
  if (sums_.n_both) {
    m_.mean_render_analytic_diff_px = sums_.diff_px / static_cast<double>(sums_.n_both);
    m_.max_render_analytic_diff_px = sums_.diff_px_max;
    m_.mean_render_analytic_diff_d_m = sums_.diff_d / static_cast<double>(sums_.n_both);
    m_.max_render_analytic_diff_d_m = sums_.diff_d_max;
  }
  if (sums_.n_est) {
    m_.estimate_rmse_position_m = std::sqrt(sums_.est_p_sq / static_cast<double>(sums_.n_est));
    m_.estimate_rmse_velocity_m_s = std::sqrt(sums_.est_v_sq / static_cast<double>(sums_.n_est));
  }
  m_.estimate_ticks = sums_.n_est;
  m_.mean_replan_us = m_.replans ? sums_.replan_us / static_cast<double>(m_.replans) : 0.0;
  for (int i = 0; i < 2; ++i) {
    const double v = sums_.plan_n[i] ? std::sqrt(sums_.plan_sq[i] / static_cast<double>(sums_.plan_n[i])) : kNaN;
    (i == 0 ? m_.plan_error_0p5s_m : m_.plan_error_1s_m) = v;
  }
  if (sums_.n_accel) {
    m_.accel_cmd_vs_achieved_rms_mps2 = std::sqrt(sums_.cmd_sq / static_cast<double>(sums_.n_accel));
    m_.accel_ref_vs_achieved_rms_mps2 = std::sqrt(sums_.ref_sq / static_cast<double>(sums_.n_accel));
  }
  if (sums_.planned_points) {
    m_.planned_outside_envelope_fraction =
        static_cast<double>(sums_.planned_outside) / static_cast<double>(sums_.planned_points);
  }
}

}  // namespace rmpcatch::flight
