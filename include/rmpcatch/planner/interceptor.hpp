#pragma once
// The interceptor planner (planner.profile: interceptor; docs/PLANNER.md,
// "The interceptor"). Still RMPs and still 2 s trajectories, but designed from
// the thesis planner's measured failures:
//   - an attractor to the predicted intercept point below the target, with a
//     time-to-go from range and a closing-speed limit scheduled from the
//     target's estimated speed, damping the velocity *relative to the target*;
//   - a final approach from below at a bounded relative speed
//     (capture_speed_mps) once horizontally aligned, flown on the prediction
//     (the target leaves the camera's view in the last half-metre);
//   - a keep-in-view leaf in normalised image coordinates (x/z, y/z), limits
//     from the intrinsics, so any camera behaves the same;
//   - a terrain barrier on the clearance along the planned path (the terrain
//     under the carrier's position 0–2 s ahead, not only straight down), which
//     bounds the descent rate so that the carrier can always stop above the
//     safety band;
//   - every planned acceleration clamped into the airframe's envelope (read
//     from the vehicle model and the controller's thrust limits).
// It never reads target.speed_mps or planner.target_speed_mps. No MuJoCo, no
// I/O; it allocates only when the output trajectory must grow.
#include <functional>
#include <vector>

#include "rmpcatch/common/envelope.hpp"
#include "rmpcatch/common/range.hpp"
#include "rmpcatch/common/types.hpp"
#include "rmpcatch/planner/strike.hpp"
#include "rmpcatch/planner/track_memory.hpp"
#include "rmpcatch/rmp/rmp.hpp"

namespace rmpcatch::planner {

/// Parameters (config/planner.yaml `interceptor:`); defaults are ours, tuned on
/// seeds 1000–1999 only. How each was chosen: docs/PLANNER.md.
struct InterceptorParams {
  // --- intercept attractor ---
  double follow_height_m = 4.0;        ///< standoff below the target while approaching / following
  double time_to_go_min_s = 0.8;       ///< t_go = max(this, range / closing speed): the attractor's gain is 1/t_go
  double closing_speed_base_mps = 3.0;  ///< closing-speed limit: base + gain · |v̂_target|
  double closing_speed_gain = 0.5;
  double velocity_gain_per_s = 3.0;    ///< k_v: acceleration per m/s of error to the desired velocity
  double target_accel_feedforward = 1.0;  ///< weight of the estimated target acceleration (0 = none)
  /// The approach predicts the target at most this far ahead: the aim is the
  /// prediction at t + min(t_go, lead_max_s) (0: no cap, the prediction at t + t_go).
  double lead_max_s = 0.0;
  // --- final approach (catching) ---
  double capture_speed_mps = 1.5;      ///< bound on the relative speed at capture (the net's)
  double capture_speed_margin_mps = 0.1;  ///< the last gap is planned this much below the bound (tracking allowance)
  // Final climb profile: with c = capture_speed_mps − capture_speed_margin_mps
  // and Δz the target's height above the carrier, the climb's speed relative to
  // the target is min(fast, sqrt(c² + 2 b max(0, Δz − gap))): the last `gap`
  // metres at c, braking at b before them. fast ≤ c: c all the way.
  double final_climb_fast_mps = 3.0;   ///< fastest relative climb far below the target, m/s
  double final_brake_mps2 = 2.0;       ///< b: braking from the fast climb to c
  double final_capture_gap_m = 0.5;    ///< the last gap flown at c
  double final_enter_radius_m = 0.5;   ///< horizontally within this of the target: final approach
  double final_exit_radius_m = 2.5;    ///< ... and back to approach beyond this, m
  double final_velocity_gain_per_s = 4.0;  ///< k_v in the final approach
  // View guard of the final climb: with n = max(0, e_h − tolerance) / Δz (the
  // target's off-axis tangent, the ring's tolerance taken off) and n_lim the
  // smaller half-field tangent, the climb runs at capture speed up to
  // slow·n_lim and turns linearly into an opening descent at −capture speed at
  // open·n_lim. open = 0: off (the climb ignores the view).
  double final_view_slow = 0.9;        ///< fraction of n_lim where the climb starts to slow
  double final_view_open = 1.2;        ///< fraction of n_lim where it opens the gap at capture speed (0: off)
  double final_view_tolerance_m = 0.05;  ///< horizontal error the guard ignores, m
  // Stage and commit (docs/PLANNER.md "Stage and commit"): the final climb
  // first closes until the target is `final_stage_gap_m` above the capture
  // height (the net's plane, PilotSetup::capture_height_m) and holds there until
  // the predicted miss at contact, |e_h + u_h Δz / c|, is under the commit
  // radius; then it climbs to the capture as above. Beyond the abort radius it
  // falls back to the stage gap. 0: off (the climb goes straight on).
  double final_stage_gap_m = 0.1;      ///< hold this far above the capture height until aligned, m (0: off)
  double final_stage_gain_per_s = 4.0; ///< relative climb per metre of height error near the stage gap
  double final_commit_radius_m = 0.2;  ///< commit to the capture when the predicted miss is under this
  double final_abort_radius_m = 0.3;   ///< ... and fall back to the stage gap when it exceeds this
  double final_commit_band_m = 0.2;    ///< commit only within this height above the stage height
  double final_commit_gain_per_s = 10.0;  ///< vertical velocity gain once committed (with staging on)
  // --- disturbance (docs/PLANNER.md "A steady push") ---
  // The horizontal acceleration the carrier gets beyond what it was planned to
  // get (wind on its drag): at each replanning the velocity it reached minus
  // the one the previous plan predicted for now, over the time between (the
  // residual, at most its limit), is folded into d̂ with gain Δt/τ; plans then
  // ask for a − d̂ (within the envelope) and predict what that gives with d̂.
  double disturbance_tau_s = 2.0;        ///< time constant of d̂, s (0: off)
  double disturbance_limit_mps2 = 3.0;   ///< |d̂| at most this
  double disturbance_residual_limit_mps2 = 1.0;  ///< each residual at most this (a manoeuvre's lag is not a push)
  // --- keep in view ---
  double view_margin = 0.6;            ///< the leaf acts beyond this fraction of the half field of view
  double view_gain_per_s2 = 6.0;       ///< acceleration per unit of normalised excess, times depth
  double view_metric = 4.0;            ///< metric at the field's edge (grows quadratically from the margin)
  // --- terrain ---
  double ground_band_m = 2.5;          ///< never plan below this clearance over the terrain ahead
  double ground_decel_mps2 = 3.0;      ///< descent-rate bound v_z ≥ −sqrt(2 b (clearance − band))
  double ground_lookahead_s = 2.0;     ///< terrain sampled along the path this far ahead ...
  int ground_lookahead_samples = 5;    ///< ... at this many points (≥ 1; 1 = straight down only)
  double ground_gain_per_s = 4.0;      ///< acceleration per m/s of descent-rate violation
  double ground_metric = 50.0;         ///< metric of the barrier when active
  // --- strike (docs/PLANNER.md "Strike"): intercept-point re-planning ---
  // At each replanning, the earliest T in [strike_min_s, strike_horizon_s]
  // (every strike_step_s) at which a minimum-jerk primitive from the carrier's
  // state reaches the capture state below the predicted target inside the
  // planning envelope; when there is one, the plan is that primitive.
  double strike_horizon_s = 0.0;   ///< latest T, s (0: off)
  double strike_min_s = 0.3;       ///< earliest T, s
  double strike_step_s = 0.05;     ///< spacing of the T tried, s
  double strike_gap_m = 0.3;       ///< the target this far above the capture height at T, m
  double strike_rise_mps = 1.0;    ///< rising this fast relative to the target at T, m/s
  // --- track memory (docs/PLANNER.md "Track memory"): the target's past as its prediction ---
  double memory_s = 0.0;           ///< how much of the target's past is kept, s (0: off)
  double memory_min_age_s = 3.0;   ///< a matched past state is at least this old, s
  double memory_match_m = 1.5;     ///< position radius of a match, m
  double memory_match_mps = 2.0;   ///< velocity radius of a match, m/s
  // --- watch (docs/PLANNER.md "Watch"): hold below the target's recent track ---
  // With watch_window_s > 0 the approach does not chase a target whose track
  // over the last watch_window_s is fast (mean speed above watch_speed_min_mps):
  // it holds under the centre of that track, deep enough that the whole track
  // fills at most watch_view_fraction of the half field of view (at least
  // follow_height_m, at most watch_depth_max_m below the track's mean height),
  // and leaves the catch to the strike.
  double watch_window_s = 0.0;       ///< the track the watch is centred on, s (0: off, the approach chases)
  double watch_speed_min_mps = 4.0;  ///< watch only a track whose mean speed is above this, m/s
  double watch_view_fraction = 0.7;  ///< the track's spread fills at most this of the half field
  double watch_depth_max_m = 12.0;   ///< the deepest watch below the track's mean height, m
  double watch_accel_max_mps2 = 2.0; ///< inside the view cone, the watch's horizontal acceleration at most this, m/s²
  /// The view cone on the thrust direction keeps the target within this
  /// fraction of the half field (0: no cone, for a track that does not need
  /// the camera, e.g. the cue's designation).
  double watch_cone_fraction = 0.7;
  /// Without the track memory's replay the strike looks at most this far ahead, s.
  double strike_horizon_free_s = 5.0;
  // --- envelope ---
  double envelope_margin = 0.9;        ///< plan within this fraction of the thrust and tilt limits
  // --- trajectory ---
  int num_points = 200;
  double dt_s = 0.01;
};

/// Every real-valued parameter with its key (config/planner.yaml `interceptor:`)
/// and allowed range, stated once: the loader checks the YAML against it and
/// validate() checks values set from code. final_exit_radius_m must also be at
/// least final_enter_radius_m; ground_lookahead_samples is an integer in kLookaheadSamples.
struct InterceptorField {
  const char* key;
  double InterceptorParams::*member;
  Range range;
};
const std::vector<InterceptorField>& interceptorFields();
inline const Range kLookaheadSamples = Range::closed(1.0, 50.0);

/// Throws std::invalid_argument naming the field and the allowed range.
void validate(const InterceptorParams& p);

/// What the planner knows of the target: the estimate at `t_s` and its motion
/// model (constant acceleration `a` over the horizon, held at zero when absent).
struct TargetPrediction {
  bool valid = false;
  double t_s = 0.0;
  Vec3 p_world = Vec3::Zero();
  Vec3 v_world = Vec3::Zero();
  Vec3 a_world = Vec3::Zero();
  /// When `replay.found`: the track memory's replay of the matched past
  /// (planner/track_memory.hpp) for replay.span_s, constant velocity after it.
  const TrackMemory* memory = nullptr;
  TrackMatch replay;
  /// The predicted target at time t (≥ t_s; the acceleration acts for at most 2 s).
  Vec3 positionAt(double t) const;
  Vec3 velocityAt(double t) const;
  /// The predicted acceleration at t (the replay's: by central differences over ±0.05 s).
  Vec3 accelerationAt(double t) const;
  bool replaying() const { return memory != nullptr && replay.found; }
};

enum class InterceptPhase { kNoTarget = 0, kApproach, kFinal, kStrike };
const char* phaseName(InterceptPhase p);

/// The acceleration at one point and where it came from, for the log.
struct InterceptLeaves {
  Vec3 a_attractor = Vec3::Zero();
  Vec3 a_view = Vec3::Zero();
  Vec3 a_ground = Vec3::Zero();
  Vec3 a_sum = Vec3::Zero();       ///< after the envelope clamp
  Vec3 goal_world = Vec3::Zero();  ///< the intercept point the attractor aims at
  double time_to_go_s = 0.0;
  double clearance_ahead_m = 0.0;  ///< height over the highest terrain ahead
  bool view_active = false;
  bool ground_active = false;
  bool clamped = false;            ///< the envelope clamp changed the acceleration
};

class InterceptorPlanner {
 public:
  using TerrainFn = std::function<double(double x_m, double y_m)>;

  InterceptorPlanner(const InterceptorParams& params, const CameraIntrinsics& camera,
                     const AccelerationEnvelope& envelope, bool catching);

  /// The airframe's envelope changed (a rotor failure): plans from now on stay
  /// inside it, shrunk by envelope_margin as at construction.
  void setEnvelope(const AccelerationEnvelope& envelope);

  /// Height above the carrier's origin at which a target counts as caught (the
  /// net's plane); the stage gap is measured above it. Default 0.25 m (SPEC box).
  void setCaptureHeight(double h_m) { capture_height_m_ = h_m; }
  /// Where the staged climb holds: the capture height plus final_stage_gap_m.
  double stageHeight() const { return capture_height_m_ + p_.final_stage_gap_m; }

  /// Terrain height below a world point; default flat ground at z = 0.
  void setTerrain(TerrainFn terrain) { terrain_ = std::move(terrain); }

  /// One replanning at t_s from the carrier state and the target prediction.
  /// Without a valid prediction only the terrain barrier and a brake to rest
  /// act. Always writes num_points points into `out`.
  void plan(double t_s, const CarrierState& carrier, const TargetPrediction& target, Trajectory& out);

  /// The final climb's speed as a fraction of capture_speed_mps (docs/PLANNER.md "View guard").
  double finalClimbScale(const Vec3& target_p, const Vec3& p) const;
  /// The final climb's speed relative to the target at height dz below it, before the view guard.
  double finalClimbSpeed(double dz) const;
  /// Before the commit: the relative climb at height dz below the target that
  /// brings the carrier to the stage gap (negative closer than it), and its
  /// derivative in dz (for the braking feed-forward).
  double finalStageSpeed(double dz, double* slope = nullptr) const;
  /// Stage and commit is on (final_stage_gap_m > 0).
  bool staging() const { return p_.final_stage_gap_m > 0.0; }
  /// Whether the final climb has committed to the capture (always true with staging off).
  bool committed() const { return committed_ || !staging(); }
  /// c = capture_speed_mps − capture_speed_margin_mps: the last gap's climb (and the view guard's opening).
  double plannedCaptureSpeed() const { return p_.capture_speed_mps - p_.capture_speed_margin_mps; }
  /// The acceleration at (p, v) at time t with phase `phase` (what plan() integrates).
  Vec3 acceleration(InterceptPhase phase, double t, const Vec3& p, const Vec3& v, double yaw_rad,
                    const TargetPrediction& target, InterceptLeaves* leaves = nullptr) const;

  InterceptPhase phase() const { return phase_; }
  const InterceptLeaves& firstLeaves() const { return first_; }
  const InterceptorParams& params() const { return p_; }
  /// The envelope the plans are kept inside (the airframe's, shrunk by envelope_margin).
  const AccelerationEnvelope& planningEnvelope() const { return envelope_; }
  /// The watch's goal now (valid when watching(): the track is fast and watch is on).
  bool watching() const { return watch_.active; }
  const Vec3& watchGoal() const { return watch_.goal; }
  void reset() {
    watch_ = Watch{};
    watch_track_.clear();
    phase_ = InterceptPhase::kNoTarget;
    committed_ = false;
    disturbance_.setZero();
    prev_plan_.clear();
    strike_ = Strike{};
    memory_.clear();
  }
  /// The prediction the last replanning flew on (the estimate, with the track memory's replay).
  const TargetPrediction& lastTarget() const { return last_target_; }
  /// The horizontal disturbance estimate d̂ (zero with disturbance_tau_s = 0).
  const Eigen::Vector2d& disturbance() const { return disturbance_; }

 private:
  double terrainAt(double x, double y) const { return terrain_ ? terrain_(x, y) : 0.0; }
  double clearanceAhead(const Vec3& p, const Vec3& v) const;
  // The stages of acceleration(), each adding its part (docs/PLANNER.md "Leaves").
  Vec3 finalAttractor(double t, const Vec3& p, const Vec3& v, const TargetPrediction& target,
                      InterceptLeaves& lv) const;
  Vec3 approachAttractor(double t, const Vec3& p, const Vec3& v, const TargetPrediction& target, double z_floor,
                         InterceptLeaves& lv) const;
  void addViewLeaf(double t, const Vec3& p, const Vec3& v, double yaw_rad, const TargetPrediction& target,
                   rmp::MetricSum<3>& sum, InterceptLeaves& lv) const;
  void addGroundLeaf(double clearance, const Vec3& v, rmp::MetricSum<3>& sum, InterceptLeaves& lv) const;

  InterceptorParams p_;
  CameraIntrinsics camera_;
  AccelerationEnvelope envelope_;
  bool catching_;
  TerrainFn terrain_;
  InterceptPhase phase_ = InterceptPhase::kNoTarget;
  bool committed_ = false;  ///< stage and commit: the climb to the capture has begun
  double capture_height_m_ = 0.25;
  Eigen::Vector2d disturbance_ = Eigen::Vector2d::Zero();
  /// Looks for a strike at t_s (strike_horizon_s > 0, catching, a valid target).
  void updatePhase(double t_s, const CarrierState& carrier, const TargetPrediction& target);
  void updateDisturbance(double t_s, const CarrierState& carrier);
  void searchStrike(double t_s, const CarrierState& carrier, const TargetPrediction& target);
  /// Writes the strike's primitive (then the target's velocity plus the rise) into `out`.
  void writeStrike(Trajectory& out, const Vec3& d, bool estimate_push);

  /// The watch: its goal from the target's recent track (updated once per replanning).
  struct Watch {
    bool active = false;
    Vec3 goal = Vec3::Zero();
  };
  struct TrackPoint {
    double t_s;
    Vec3 p, v;
  };
  void updateWatch(double t_s, double yaw_rad, const TargetPrediction& target);
  Vec3 watchViewClamp(double t, const Vec3& p, double yaw_rad, const TargetPrediction& target, const Vec3& a) const;
  Watch watch_;
  std::vector<TrackPoint> watch_track_;  ///< the estimates of the last watch_window_s, every 0.1 s
  std::vector<TrajectoryPoint> prev_plan_;  ///< the previous plan (disturbance residual; the strike's start acceleration)
  Strike strike_;
  TrackMemory memory_;
  TargetPrediction last_target_;  ///< the last plan's prediction (with its replay)
  double prev_plan_t0_s_ = 0.0;
  InterceptLeaves first_;
};

}  // namespace rmpcatch::planner
