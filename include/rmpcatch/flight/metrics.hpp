#pragma once
// The standard metrics of a flight, computed by an observer (docs/METRICS.md
// says how each number is computed). Campaigns keep them per flight in
// results.csv; `rmpcatch run` writes them to summary.json.
#include <array>
#include <chrono>
#include <cstdint>
#include <deque>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "rmpcatch/flight/flight.hpp"
#include "rmpcatch/flight/observer.hpp"
#include "rmpcatch/planner/params.hpp"

namespace rmpcatch::flight {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A 10 Hz sample of the quantities the campaign plots show over time.
struct SeriesSample {
  double t_s = 0.0;
  int mode = -1;                   ///< the pilot's mode, an index into FlightMetrics::mode_names; -1 without one
  double pixel_error_px = kNaN;    ///< |u, v| of the true target in the real (tilted) camera, noise-free
  double horizontal_error_m = 0.0; ///< carrier-target horizontal distance
  double distance_m = 0.0;
  double altitude_m = 0.0;         ///< carrier clearance above terrain
  double target_clearance_m = 0.0; ///< target height above terrain
  double u_px = kNaN, v_px = kNaN; ///< zero-tilt (A.12) image position of the truth, as the mode switches see it
};

struct FlightMetrics {
  Outcome outcome = Outcome::kRunning;
  std::string error;               ///< outcome error: what went wrong
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  double real_time_factor = 0.0;   ///< sim time / wall time
  double loop_wall_time_s = 0.0;   ///< wall time of the stepping loop alone (no model load, no file output)
  double min_ground_clearance_m = std::numeric_limits<double>::infinity();
  double max_speed_mps = 0.0;      ///< the carrier's largest true ground speed over log samples
  /// Rotor energy (docs/METRICS.md "Rotor energy"): the six rotors' shaft power
  /// by momentum theory (control::RotorPowerModel) on their thrusts after the
  /// motor lag, summed over every physics step of the flight, J; and its peak, W.
  double rotor_energy_j = 0.0;
  double peak_rotor_power_w = 0.0;
  double time_to_catch_s = kNaN;
  /// The feasibility bound (catching flights; METRICS.md): whether a point mass
  /// of the airframe knowing the target's future could reach a capture state
  /// before the flight's end, and the earliest time it could (NaN if none).
  bool feasibility_known = false;
  bool feasible = false;
  double earliest_feasible_s = kNaN;
  /// At the catch (caught flights only): |v_target − v_carrier| and the target
  /// centre's horizontal and vertical offsets from the carrier's centre. Box
  /// rule: world-frame offsets at the catch; net rule: where the target's
  /// centre crossed the ring plane, in the carrier frame (horizontal = distance
  /// from the ring's axis, vertical = the ring's height).
  double capture_relative_speed_mps = kNaN;
  double capture_horizontal_miss_m = kNaN;
  double capture_vertical_offset_m = kNaN;
  Vec3 capture_relative_velocity_mps = Vec3::Constant(kNaN);  ///< target − carrier velocity at the catch (world)
  /// Net physics (docs/METRICS.md "Net physics"): from the target's first
  /// contact with the net (entry) to the flight's end; nan without an entry.
  bool net_physics = false;
  double net_entry_time_s = kNaN;
  double capture_impulse_ns = kNaN;       ///< ∫ |net contact force on the target| dt (mj_contactForce), N s
  double capture_peak_force_n = kNaN;     ///< largest net contact force on the target, N
  double capture_altitude_loss_m = kNaN;  ///< carrier height at entry minus its lowest since, m
  double capture_peak_tilt_deg = kNaN;    ///< the carrier's largest tilt since entry, deg
  double net_retention_s = kNaN;          ///< time with the target's centre in the pocket since entry, s
  /// Outcome collision only: |v_target − v_carrier| when the target hit the
  /// carrier or passed the ring too fast, and whether it was a body contact.
  double collision_relative_speed_mps = kNaN;
  bool collision_contact = false;
  /// Decoys: camera frames in which the association chose a decoy (nan-free: 0 without decoys).
  long decoy_frames = 0;
  long reacquisitions = 0;  ///< tracks dropped by a disagreeing designation
  /// The ground cue sensor (cue.enabled; docs/METRICS.md "Cue"): over log
  /// samples, time with a designated track, the fraction of it on which that
  /// track was the real target (its last report came from the target; NaN
  /// when never designated), when it was first designated, and whether the
  /// designated track was the target at the camera's hand-over (the first log
  /// sample with a valid detection delivered after the first designation;
  /// -1 unknown: no such sample or no designated track then, 0 no, 1 yes).
  bool cue = false;
  double cue_designated_s = 0.0;
  double cue_designated_target_fraction = kNaN;
  double cue_first_designation_s = kNaN;
  int cue_target_at_handover = -1;
  long cue_tracks_born = 0, cue_tracks_confirmed = 0, cue_designations = 0;
  /// The engagement from the pad (carrier.start: pad; docs/METRICS.md
  /// "Engagement"): its record and the phase it ended in.
  bool engagement = false;
  EngagementRecord engagement_record;
  std::string engagement_phase;
  /// Domain randomisation: whether it was on, and what the flight drew.
  bool randomized = false;
  RandomDraw random_draw;
  double mean_distance_m = 0.0;       ///< carrier-target distance, mean over log samples
  double final_distance_m = 0.0;
  double mean_pixel_error_px = kNaN;  ///< mean |u, v| of the valid detections (real camera)
  double mean_horizontal_error_m = 0.0;
  /// The pilot's own modes (Pilot::modeNames) and the time spent in each,
  /// ticks × timestep with the camera on (empty for a pilot without modes).
  std::vector<std::string> mode_names;
  std::vector<double> time_in_mode_s;
  std::uint64_t physics_steps = 0;

  // Tracking: how well the carrier did what it was told (docs/METRICS.md).
  /// RMS of |p(t) - plan(t)| where plan is the trajectory issued at or before
  /// t - 0.5 s (t - 1 s): what the plan then said the carrier would be now.
  double plan_error_0p5s_m = kNaN;
  double plan_error_1s_m = kNaN;
  /// The carrier against the reference of the trajectory it is flying, over
  /// control updates. Every new plan starts at the measured state, so this
  /// restarts near zero at each replanning: a controller-only figure.
  double tracking_rms_vs_active_plan_m = 0.0;
  /// RMS of the controller's acceleration command (reference) minus the
  /// acceleration achieved over the following control period.
  double accel_cmd_vs_achieved_rms_mps2 = kNaN;
  double accel_ref_vs_achieved_rms_mps2 = kNaN;
  double time_at_limit_s = 0.0;       ///< control periods with the tilt, collective or a rotor limit active
  /// The pilots' plans against the airframe's envelope.
  double max_planned_accel_mps2 = kNaN;     ///< largest |a| of any planned point
  double max_planned_up_accel_mps2 = kNaN;  ///< largest a_z of any planned point
  double planned_outside_envelope_fraction = kNaN;  ///< planned points the airframe cannot fly
  double envelope_up_accel_mps2 = kNaN;     ///< T_max/m - g
  double envelope_horizontal_accel_mps2 = kNaN;

  // Camera and detector.
  std::string detector = "analytic";
  /// The render backend the flight drew with (osmesa | egl; none: it drew
  /// nothing) and its GL_RENDERER (render::GlContext::device; empty for none).
  std::string render_backend = "none";
  std::string render_device;
  long camera_frames = 0;
  double detection_rate_hz = 0.0;     ///< camera frames per simulated second
  double valid_detection_fraction = 0.0;
  double max_detection_gap_s = 0.0;   ///< longest time without a valid detection
  /// Rendered detector only: rendered minus analytic (noise-free) over frames
  /// where both are valid.
  double mean_render_analytic_diff_px = kNaN, max_render_analytic_diff_px = kNaN;
  double mean_render_analytic_diff_d_m = kNaN, max_render_analytic_diff_d_m = kNaN;
  /// Target estimator against the true target (docs/METRICS.md): RMS of the
  /// position and velocity errors of the estimate predicted to the tick, over
  /// the log-rate ticks (100 Hz) where a track exists and is not lost; NaN
  /// without such ticks. estimate_ticks: how many.
  double estimate_rmse_position_m = kNaN;
  double estimate_rmse_velocity_m_s = kNaN;
  long estimate_ticks = 0;
  /// Rotor failures (FlightParams::rotor_failures; docs/METRICS.md): the schedule
  /// as flown, and from the tick the first one is applied to the end: the
  /// largest drop of the carrier below its altitude at that tick, the largest
  /// tilt of body z from world z and the largest |yaw rate|. NaN without failures.
  std::vector<ScheduledRotorFailure> rotor_failures;
  double failure_altitude_loss_m = kNaN;
  double failure_max_tilt_deg = kNaN;
  double failure_max_yaw_rate_radps = kNaN;
  long replans = 0;                   ///< pilot calls
  double mean_replan_us = 0.0;        ///< wall time of one pilot call
  int video_frames = 0;
  std::vector<SeriesSample> series;   ///< 10 Hz samples (MetricsObserver keep_series)
};

/// Fills FlightMetrics while it watches a flight; metrics() is complete after
/// the flight's end (onEnd).
class MetricsObserver : public FlightObserver {
 public:
  explicit MetricsObserver(bool keep_series = false);
  ~MetricsObserver() override;
  const FlightMetrics& metrics() const { return m_; }
  FlightMetrics& metrics() { return m_; }

  void onStart(const Flight& f) override;
  void onCameraFrame(const Flight& f, const Detection& raw, const Detection& measured) override;
  void onPilotCall(const Flight& f, const PilotCall& call) override;
  void onControl(const Flight& f, const control::ControlOutput& u) override;
  void onTick(const Flight& f) override;
  void onEnd(const Flight& f) override;

 private:
  struct Issued {
    std::uint64_t tick;
    Trajectory trajectory;
  };
  void recordPlan(const Flight& f, const Trajectory& tr, bool from_pilot);
  void sample(const Flight& f);
  void planErrors(const Flight& f);
  void cueSample(const Flight& f, const estimation::CueTracker& cue);

  bool keep_series_;
  FlightMetrics m_;
  std::unique_ptr<render::AnalyticWorldDetector> truth_;
  std::chrono::steady_clock::time_point loop_start_;
  std::uint64_t series_ticks_ = 50;
  std::uint64_t lag_ticks_[2] = {0, 0};
  // Everything accumulated over one flight (reset by onStart).
  struct Sums {
    double sq_err = 0.0, dist = 0.0, horiz = 0.0, pix = 0.0;
    std::uint64_t n_ctrl = 0, n_dist = 0, n_pix = 0;
    long n_valid = 0, n_both = 0;
    double diff_px = 0, diff_px_max = 0, diff_d = 0, diff_d_max = 0;
    double replan_us = 0.0;
    double plan_sq[2] = {0, 0};
    std::uint64_t plan_n[2] = {0, 0};
    std::uint64_t planned_points = 0, planned_outside = 0;
    bool have_prev_ctrl = false;
    double prev_ctrl_t = 0.0;
    Vec3 prev_v = Vec3::Zero(), prev_cmd = Vec3::Zero(), prev_ref = Vec3::Zero();
    double cmd_sq = 0.0, ref_sq = 0.0;
    std::uint64_t n_accel = 0;
    double est_p_sq = 0.0, est_v_sq = 0.0;
    long n_est = 0;
    double failure_z0_m = 0.0;  // altitude at the first rotor failure
    long cue_samples = 0, cue_target_samples = 0;
    bool cue_handover_seen = false;
  } sums_;
  // Plans issued, newest last, kept as long as a lag needs them.
  std::deque<Issued> issued_;
};

}  // namespace rmpcatch::flight
