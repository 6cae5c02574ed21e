#pragma once
// The pilot of rmpcatch.env.CatchEnv (docs/PYTHON.md "Environment"): it holds
// the latest set point the environment was given and flies it. No Python: the
// environment sets the action between two pilot ticks, the flight never waits.
//   acceleration: at every pilot call the set point becomes the controller's
//     trajectory, with the point-mass helper of the pn/pursuit pilots
//     (flight/point_mass.hpp);
//   body_rate: body rates and a collective thrust go straight into the
//     controller's rate loop (a rate pilot: Pilot::fliesRates).
#include <Eigen/Core>
#include <string>

#include "rmpcatch/flight/pilot.hpp"

namespace rmpcatch::python {

enum class ActionKind { kAcceleration, kBodyRate };

/// "acceleration" or "body_rate"; throws std::invalid_argument naming both otherwise.
ActionKind actionKindOf(const std::string& name);
const char* actionKindName(ActionKind kind);
/// 3 for acceleration ([ax, ay, az]), 4 for body_rate ([p, q, r, thrust]).
int actionSize(ActionKind kind);

/// An action of either kind: the first actionSize() elements are used, the rest are 0.
using Action = Eigen::Vector4d;

class ActionPilot : public flight::Pilot {
 public:
  /// rate_limit_radps: the controller's (ControllerParams::rate_limit_radps),
  /// the box body rates are clamped into.
  explicit ActionPilot(ActionKind kind = ActionKind::kAcceleration, const Vec3& rate_limit_radps = Vec3::Zero())
      : kind_(kind), rate_limit_(rate_limit_radps) {}

  std::string kind() const override { return kind_ == ActionKind::kAcceleration ? "action" : "action_body_rate"; }
  bool usesCamera() const override { return true; }
  bool fliesRates() const override { return kind_ == ActionKind::kBodyRate; }
  void reset(const flight::PilotSetup& setup) override;
  bool plan(const flight::PilotInput& input, Trajectory& out) override;
  bool command(const flight::PilotInput& input, control::RateThrustCommand& out) override;
  void onEnvelopeChange(const AccelerationEnvelope& envelope) override { envelope_ = envelope; }

  ActionKind actionKind() const { return kind_; }
  /// The set point for the next pilot calls, clamped (appliedAction) when flown.
  ///   acceleration: [ax, ay, az], world frame, m/s², no gravity;
  ///   body_rate: [p, q, r] body rates, rad/s, and the collective thrust per
  ///   unit of mass, m/s² (g = hover when level).
  void setAction(const Action& action) { action_ = action; }
  /// The action as clamped into the current envelope (what the next call flies):
  /// acceleration by AccelerationEnvelope::clamp; body_rate each rate into
  /// ±rate_limit and the thrust into [0, thrust_max_n / mass_kg].
  Action appliedAction() const;
  /// The action box of `envelope` (bounds of the first actionSize() elements).
  void actionBounds(const AccelerationEnvelope& envelope, Action& low, Action& high) const;
  const AccelerationEnvelope& envelope() const { return envelope_; }

 private:
  ActionKind kind_;
  Vec3 rate_limit_;
  AccelerationEnvelope envelope_;
  Action action_ = Action::Zero();
};

}  // namespace rmpcatch::python
