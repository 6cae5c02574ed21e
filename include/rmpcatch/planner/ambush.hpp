#pragma once
// The ambush law (docs/PLANNER.md "The ambush pilot"): the offline probe's
// causal pilot (scripts/probe_causal_intercept.py) in C++, for a target that
// repeats its path. It keeps the target's estimated states (a track memory),
// loiters under the centre of the recent track, and at every call looks for
// the earliest time T in [min_s, horizon] for which the minimum-energy cubic
// per axis from the carrier's state to the capture state (the net's plane at
// the predicted target, matched in velocity, rising `rise_mps` relative)
// keeps its end accelerations within the planning limits; it then flies the
// cubic's initial acceleration (the zero-effort-miss / zero-effort-velocity
// law of optimal guidance). The prediction is the memory's replay of the last
// lap after its best match, blended into constant acceleration from the
// present estimate below short_s (constant velocity when there is no match).
// Maths only (Eigen), no MuJoCo; allocates only while the memory fills.
#include <vector>

#include "rmpcatch/common/range.hpp"
#include "rmpcatch/common/types.hpp"
#include "rmpcatch/planner/feasibility.hpp"
#include "rmpcatch/planner/track_memory.hpp"

namespace rmpcatch::planner {

struct AmbushParams {
  // --- the strike's search ---
  double horizon_s = 2.5;       ///< latest T with a memory match, s
  double horizon_free_s = 1.5;  ///< latest T without one, s
  double min_s = 0.3;           ///< earliest T, s
  double step_s = 0.05;         ///< spacing of the T tried, s
  double final_s = 0.2;         ///< a strike counting down never plans T below half this, s
  double short_s = 1.0;         ///< below this T the prediction blends into constant acceleration, s
  /// The replay's skill (docs/PLANNER.md "The replay's skill"): when > 0, the
  /// blend's horizon is this instead of short_s while the memory's replay has
  /// predicted the target skill_lead_s ahead better than constant acceleration
  /// from the estimate did (their errors' running means over skill_tau_s; it
  /// switches back once the replay's exceeds the other's, and forth once it is
  /// below skill_ratio of it). A path that repeats exactly (a patrol polygon)
  /// then flies on its replay; a racing lap that does not, on the estimate. s
  double short_skilled_s = 0.0;
  double skill_lead_s = 0.5;    ///< how far ahead the two predictions are scored, s
  double skill_tau_s = 2.0;     ///< time constant of the errors' running means, s
  double skill_ratio = 0.5;     ///< the replay's mean error below this of the other's: skilled
  double rise_mps = 1.0;        ///< rising this fast relative to the target at T, m/s
  double accel_h_mps2 = 11.0;   ///< the cubic's end accelerations: horizontal at most this, m/s²
  double accel_up_mps2 = 10.0;  ///< ... vertical at most this up, m/s²
  double accel_down_mps2 = 8.0; ///< ... and this down, m/s²
  /// The cubic's end acceleration within this fraction of the three limits
  /// above (its initial one within the limits themselves). A strike that ends
  /// accelerating hard curves into the target from its side; 1: no difference.
  double end_accel_scale = 1.0;
  double target_accel_weight = 1.0;  ///< weight of the estimate's acceleration in the short prediction
  /// The cubic's horizontal end acceleration within this of the predicted
  /// target's (by central differences over ±0.05 s), m/s² (0: no such bound).
  /// Near its end the carrier then moves with the target horizontally and
  /// closes from below, instead of sweeping in beside it.
  double end_match_h_mps2 = 0.0;
  /// A strike is begun only where the predicted target's horizontal
  /// acceleration at T (central differences over ±0.05 s) is at most this,
  /// m/s² (0: anywhere). A target met while it turns or brakes hard tips the
  /// carrier in the net: the carrier is tilted to follow it, and the
  /// acceleration the two do not share becomes the catch's impact.
  double strike_target_accel_max_mps2 = 0.0;
  // --- the strike's terminal phase ---
  /// A strike whose T counts down to this flies its end on a fixed-gain
  /// tracker under the target instead of the cubic (mode kTerminal), s (0: the
  /// cubic to the end). The cubic's gains grow as 6/T², so that near its end
  /// any lag or prediction error saturates it and the strike is dropped beside
  /// the target; the tracker aligns under the target and rises only once
  /// within terminal_align_m of its axis.
  double terminal_s = 0.0;
  double terminal_kp = 16.0;       ///< position gain, 1/s²
  double terminal_kd = 8.0;        ///< velocity gain, 1/s
  double terminal_align_m = 0.25;  ///< rise (at rise_mps) only this close to the target's axis, m
  double terminal_hold_m = 0.5;    ///< ... else hold this far below the capture height, m
  double terminal_exit_m = 2.0;    ///< leave the terminal phase this far from the axis, m
  double terminal_max_s = 1.5;     ///< ... or after this long in it, s
  // --- the loiter (no strike fits) ---
  double watch_window_s = 7.0;  ///< loiter under the centre of this much of the recent track, s
  double depth_m = 2.5;         ///< ... this far below it, m
  double loiter_speed_mps = 6.0;  ///< wanted speed towards the loiter point at most this, m/s
  double loiter_gain_per_s = 3.0;  ///< acceleration per m/s of velocity error
  // --- the track memory (planner/track_memory.hpp) ---
  double memory_s = 60.0;        ///< how much of the target's past is kept, s
  double memory_min_age_s = 3.0; ///< a matched past state is at least this old, s
  double memory_match_m = 4.0;   ///< position radius of a match, m
  double memory_match_mps = 4.0; ///< velocity radius of a match, m/s
  // --- the diagnostic (setTruth) ---
  /// With a truth given: the truth only this far ahead, then constant velocity
  /// from its state there, s (how far ahead a perfect prediction is needed).
  double truth_horizon_s = 100.0;
};

/// Every parameter with its key (pilot.ambush.<key>) and allowed range, stated
/// once: the pilot's loader reads the YAML against it, validate() checks
/// values set from code.
struct AmbushField {
  const char* key;
  double AmbushParams::*member;
  Range range;
};
const std::vector<AmbushField>& ambushFields();

/// Throws std::invalid_argument naming the field and its allowed range
/// (and horizon_s, horizon_free_s ≥ min_s).
void validate(const AmbushParams& p);

/// Per row: the accelerations at τ = 0 and τ = T of the minimum-energy
/// (cubic) path from (p0, v0) to (p1, v1) in time T > 0 (linear in between).
void cubicEndAccelerations(const Vec3& p0, const Vec3& v0, const Vec3& p1, const Vec3& v1, double T, Vec3& a0,
                           Vec3& a1);

enum class AmbushMode { kNoTarget = 0, kLoiter, kStrike, kTerminal };

class AmbushLaw {
 public:
  explicit AmbushLaw(const AmbushParams& p = {});
  const AmbushParams& params() const { return p_; }
  void reset();
  /// The acceleration set point at t_s for the carrier at (pc, vc), the target
  /// estimated at (po, vo, ao); capture_height_m is the net's plane above the
  /// carrier's origin. Without a valid estimate: brake to rest.
  Vec3 command(double t_s, const Vec3& pc, const Vec3& vc, bool valid, const Vec3& po, const Vec3& vo,
               const Vec3& ao, double capture_height_m);
  /// The target's predicted state τ ≥ 0 after the last command (the memory's
  /// replay when it matched, blended below short_s; the truth when given).
  void predict(double tau, Vec3& p, Vec3& v) const;
  /// A diagnostic: predict from the target's true future (samples in time
  /// order, on the clock of command's t_s; linear between them, the first and
  /// last held) instead of the estimate and the memory, for the strike's
  /// search and countdown. The estimate still feeds the memory, the terminal
  /// phase and the loiter. Null: the estimate.
  void setTruth(const std::vector<TargetSample>* future) { truth_ = future; }

  AmbushMode mode() const { return mode_; }
  bool replaying() const { return match_.found; }
  /// The blend's horizon in use: short_s, or short_skilled_s while the replay is skilled.
  double shortHorizon() const { return skilled_ ? p_.short_skilled_s : p_.short_s; }
  /// The running mean errors of the replay's and of constant acceleration's
  /// predictions skill_lead_s ahead, m (negative: none scored yet).
  double replayError() const { return err_replay_; }
  double estimateError() const { return err_estimate_; }
  double strikeTime() const { return strike_T_; }  ///< the strike's T (0: none)
  const Vec3& goal() const { return goal_; }       ///< the strike's end point or the loiter point
  int strikes() const { return strikes_; }         ///< strikes begun since reset
  /// The mean estimated speed over the watch window (0 with fewer than 2 states).
  double recentSpeed() const { return recent_speed_; }

 private:
  /// The strike's terminal phase at the capture point `capture` (the net's
  /// plane under the target): its acceleration in a, or false when it ends.
  bool terminal(double t_s, const Vec3& pc, const Vec3& vc, const Vec3& capture, const Vec3& vo, Vec3& a);
  /// The memory's replay alone (no blend): the match's path, or constant velocity without one.
  void replay(double tau, Vec3& p, Vec3& v) const;
  /// The present estimate's constant acceleration τ ahead (what the blend and the skill use).
  void extrapolate(double tau, Vec3& p, Vec3& v) const;
  /// Scores the predictions made skill_lead_s ago against the estimate now and
  /// files this call's, then sets skilled_ (short_skilled_s > 0 only).
  void scoreSkill(double t_s, double dt);

  /// A prediction awaiting its score: made for t_s, by the replay (if it matched) and by the estimate.
  struct Forecast {
    double t_s;
    bool replayed;
    Vec3 replay, estimate;
  };

  AmbushParams p_;
  const std::vector<TargetSample>* truth_ = nullptr;
  TrackMemory memory_;
  TrackMatch match_;
  Vec3 po_ = Vec3::Zero(), vo_ = Vec3::Zero(), ao_ = Vec3::Zero();
  Vec3 goal_ = Vec3::Zero();
  double strike_T_ = 0.0;
  bool terminal_ = false;
  double terminal_t0_s_ = 0.0;
  double last_t_s_ = 0.0;
  bool have_last_ = false;
  double recent_speed_ = 0.0;
  int strikes_ = 0;
  AmbushMode mode_ = AmbushMode::kNoTarget;
  std::vector<Forecast> forecasts_;  ///< a ring of pending forecasts (reserved once)
  std::size_t fc_head_ = 0, fc_size_ = 0;
  double err_replay_ = -1.0, err_estimate_ = -1.0;
  bool skilled_ = false;
};

}  // namespace rmpcatch::planner
