#pragma once
// An intruder that evades (issue 23 item 3; target.path: evader): a point
// mass with bounded speed and acceleration that cruises until it notices the
// carrier (within a range and a downward view cone, on the carrier's state one
// reaction time old) and then follows one of three strategies from the
// pursuit-evasion literature:
//   flee  — potential-field escape: straight away from the carrier, the
//           direction tilted up by `flee_up_weight` (an intruder climbs away
//           from a catcher below it), flattening under the ceiling;
//   jink  — run and tumble: runs away in a direction drawn within
//           `jink_cone_rad` of straight away, and redraws it at Poisson times
//           whose rate grows from `jink_rate_far_hz` to `jink_rate_near_hz`
//           as the carrier closes from `jink_far_m` to `jink_near_m`;
//   break — cruises on until the time to go (range over closing speed) falls
//           under `break_time_to_go_s`, then breaks hard sideways, level and
//           perpendicular to the line of sight, away from the carrier's own
//           sideways motion, for `break_duration_s`.
// Its velocity follows the strategy's at most accel_max_mps2, its speed at most
// speed_max_mps, and it never descends below floor_z_m (it brakes for it,
// critically damped; a faster dive stops on it). Deterministic for a seed.
// No MuJoCo: maths and one Rng.
#include <cstdint>
#include <deque>

#include "rmpcatch/common/rng.hpp"
#include "rmpcatch/common/types.hpp"

namespace rmpcatch::sim {

enum class EvadeStrategy { kFlee, kJink, kBreak };
const char* strategyName(EvadeStrategy s);

struct EvaderParams {
  EvadeStrategy strategy = EvadeStrategy::kFlee;
  double speed_max_mps = 5.0;     ///< (0, 50]
  double accel_max_mps2 = 5.0;    ///< (0, 100]
  double velocity_gain_per_s = 4.0;  ///< how fast its velocity follows the strategy's (then clipped to accel_max)
  double cruise_speed_mps = 2.0;  ///< before it notices the carrier (and break: until it breaks), along its start heading
  double reaction_s = 0.3;        ///< it acts on the carrier's state this old, s, [0, 5]
  double sense_range_m = 15.0;    ///< it notices the carrier within this range, m
  double sense_half_angle_rad = M_PI;  ///< ... inside this cone about straight down (π: all round)
  double flee_up_weight = 0.5;    ///< flee: upward tilt of the escape direction (0 level away, 1 = 45° up)
  double ceiling_z_m = 1e9;       ///< flee: no climbing above this height, m
  double jink_cone_rad = M_PI / 3.0;  ///< jink: runs within this angle of straight away
  double jink_rate_far_hz = 0.3;  ///< jink: redraw rate with the carrier at jink_far_m or beyond
  double jink_rate_near_hz = 2.0; ///< ... and at jink_near_m or closer
  double jink_far_m = 10.0;
  double jink_near_m = 2.0;
  double break_time_to_go_s = 1.0;  ///< break: breaks when range / closing speed is under this, s
  double break_duration_s = 1.0;    ///< ... for this long, s
  double floor_z_m = -1e9;        ///< never below this height, m
  /// In a TargetScene: floor_z_m and ceiling_z_m are these over the ground
  /// below the start (the scene sets the heights; floor = target.floor_clearance_m).
  double ceiling_above_ground_m = 120.0;
};

/// Throws std::invalid_argument naming the field (target.evader.<key>) and its range.
void validate(const EvaderParams& p);

class Evader {
 public:
  /// Starts at p0 cruising along `heading` (a unit vector; its vertical part is kept).
  Evader(const EvaderParams& params, const Vec3& p0, const Vec3& heading, std::uint64_t seed);
  /// One step of dt at time t_s (the time after the step is t_s + dt), seeing
  /// the carrier's true state at t_s (kept for the reaction delay).
  void step(double t_s, double dt, const Vec3& carrier_p, const Vec3& carrier_v);
  const Vec3& position() const { return p_; }
  const Vec3& velocity() const { return v_; }
  /// Has it noticed the carrier (on the state one reaction time old)?
  bool aware() const { return aware_; }
  /// Break: is it breaking now?
  bool breaking() const { return break_left_s_ > 0.0; }
  /// Jink: how many times it has redrawn its direction.
  int jinks() const { return jinks_; }
  const EvaderParams& params() const { return prm_; }

  /// An agent's command (PursuitEvasionEnv, docs/PYTHON.md): from the next
  /// step on, the desired velocity is `v_des` instead of the strategy's, flown
  /// by the same kinematics (the floor's braking, then accel_max_mps2 and
  /// speed_max_mps). A command longer than speed_max_mps is shortened to it
  /// (a strategy's velocity, at most speed_max_mps, passes unchanged). The
  /// sensing still runs (aware()); the strategy does not (no jink draws).
  void setCommand(const Vec3& v_des);
  bool commanded() const { return commanded_; }
  /// The command as flown (after the shortening).
  const Vec3& command() const { return command_; }
  /// What step(t_s, ...) would sense, without stepping: whether it is aware of
  /// the carrier then and, if so, the carrier's state it acts on (one reaction
  /// time old) in seen_p, seen_v.
  bool sense(double t_s, const Vec3& carrier_p, const Vec3& carrier_v, Vec3& seen_p, Vec3& seen_v) const;

 private:
  struct Seen {
    double t_s;
    Vec3 p, v;
  };
  /// The carrier as the evader sees it now (one reaction time old), false before that.
  bool seenCarrier(double t_s, Seen& out) const;
  /// The sensing rule: is a carrier at `carrier_p` within the range and the cone below?
  bool senses(const Vec3& carrier_p) const;
  Vec3 desiredVelocity(double dt, const Seen* carrier);
  Vec3 jinkDirection(const Vec3& away);

  EvaderParams prm_;
  Rng rng_;
  Vec3 p_, v_, cruise_;
  std::deque<Seen> history_;
  bool aware_ = false;
  Vec3 jink_dir_ = Vec3::Zero();
  int jinks_ = 0;
  double break_left_s_ = 0.0;
  Vec3 break_dir_ = Vec3::Zero();
  bool broke_ = false;
  bool commanded_ = false;
  Vec3 command_ = Vec3::Zero();
};

}  // namespace rmpcatch::sim
