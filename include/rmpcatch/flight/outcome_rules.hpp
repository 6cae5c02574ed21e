#pragma once
// How a flight ends (summary.json "outcome") and the end rules judged on the
// state after each physics step (flight.hpp, step 5): diverged, crashed, then
// the catch box (SPEC) or the net rule (ours, issue 10; docs/DYNAMICS.md).
#include "rmpcatch/common/types.hpp"
#include "rmpcatch/flight/params.hpp"
#include "rmpcatch/sim/target_scene.hpp"
#include "rmpcatch/sim/world.hpp"

namespace rmpcatch::flight {

/// kBounced (net physics): the target met the net and left it again.
/// kLanded (mission.return): caught, carried home and landed on the pad.
/// kReleased (mission.return): caught, the carrier could not carry it (the
/// release rule, docs/FLIGHT.md "Release"), let it go and landed on the pad
/// alone. A carrier that crashes after the release ends `crashed`, one that
/// is still flying at the time limit `timeout`.
enum class Outcome {
  kRunning, kFollowed, kCaught, kLost, kCrashed, kTimeout, kDiverged, kError, kCollision, kEscaped, kBounced, kLanded,
  kReleased
};
const char* outcomeName(Outcome o);

/// The moment the target met the net or the carrier (net catch rule).
struct CaptureEvent {
  bool happened = false;
  double t_s = 0.0;
  /// Where the target's centre crossed the ring plane, in the carrier frame
  /// (for a contact: the target's centre at the contact), m.
  Vec3 point_body = Vec3::Zero();
  double miss_m = 0.0;                          ///< distance of that point from the ring's axis, m
  Vec3 relative_velocity_world = Vec3::Zero();  ///< target minus carrier velocity, m/s
  bool contact = false;                         ///< ended by a contact with the carrier's body
};

/// Net physics (docs/DYNAMICS.md "Net physics"): what happened from the moment
/// the target met the net (a contact with the ring or the pocket, or its centre
/// inside the pocket) to the end of the flight.
struct NetCapture {
  bool entered = false;
  double entry_t_s = 0.0;
  double impulse_ns = 0.0;          ///< ∫ |net contact force on the target| dt since entry, N s
  /// Carrier height at entry minus its lowest since, m (>= 0), and its largest
  /// tilt (body z from vertical) since entry; both up to the `caught` verdict
  /// (a flight that carries the target home goes on: its descent home is not a loss).
  double altitude_loss_m = 0.0;
  double peak_tilt_rad = 0.0;
  double retention_s = 0.0;         ///< time with the target's centre inside the pocket since entry
  double peak_force_n = 0.0;        ///< largest |net contact force| on the target in one step, N
};

class EndRules {
 public:
  /// `catching`: the catch rule may end the flight (catching on, a pilot that
  /// uses the camera); `net_rule`: the net rule instead of the box (it also
  /// judges contacts of a flight that only follows).
  /// `net_physics`: the net rule judged from the target body's contacts
  /// (world.netPhysics()) instead of the ring crossing and speed limit.
  EndRules(const OutcomeParams& params, bool catching, bool net_rule, bool net_physics = false)
      : p_(params), catching_(catching), net_(net_rule), physics_(net_physics) {}
  void reset();
  /// The outcome of the state after a step that reached t_s; kRunning: the flight goes on.
  Outcome judge(const sim::World& world, const sim::TargetScene& scene, double t_s);
  /// At the time limit, and when a recorded target's recording ends.
  Outcome atTimeLimit() const { return catching_ ? Outcome::kTimeout : Outcome::kFollowed; }
  Outcome atRecordingEnd() const { return catching_ ? Outcome::kEscaped : Outcome::kFollowed; }
  bool catching() const { return catching_; }
  const CaptureEvent& capture() const { return capture_; }
  const NetCapture& netCapture() const { return net_capture_; }
  /// Net physics: the net let its load go after `caught` (World::releaseTarget):
  /// the verdict stands (`caught` every step), the target is no longer judged.
  void onRelease() { released_ = true; }

 private:
  Outcome netPhysicsRule(const sim::World& world, const CarrierState& after, double t_s);
  Outcome netRule(const sim::World& world, const CarrierState& after, const Vec3& target_velocity, double t_s);
  OutcomeParams p_;
  bool catching_, net_, physics_;
  NetCapture net_capture_;
  double last_t_s_ = 0.0;
  bool inside_ = false;     // net physics: the target's centre in the pocket since inside_since_s_
  double inside_since_s_ = 0.0;
  double entry_z_m_ = 0.0;
  bool held_ = false;       // net physics: `caught` was said (the flight may go on: mission.return)
  bool released_ = false;   // net physics: the load was let go after `caught`
  bool have_prev_rel_ = false;
  Vec3 prev_rel_body_ = Vec3::Zero();  // target relative to the carrier, carrier frame, last step
  CaptureEvent capture_;
};

}  // namespace rmpcatch::flight
