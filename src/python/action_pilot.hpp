#pragma once
// The pilot of rmpcatch.env.CatchEnv (docs/PYTHON.md "Environment"): it holds
// the latest acceleration set point the environment was given and, at every
// pilot call, turns it into the controller's trajectory with the point-mass
// helper of the pn/pursuit pilots (flight/point_mass.hpp). No Python: the
// environment sets the action between two pilot ticks, the flight never waits.
#include "rmpcatch/flight/pilot.hpp"

namespace rmpcatch::python {

class ActionPilot : public flight::Pilot {
 public:
  std::string kind() const override { return "action"; }
  bool usesCamera() const override { return true; }
  void reset(const flight::PilotSetup& setup) override;
  bool plan(const flight::PilotInput& input, Trajectory& out) override;
  void onEnvelopeChange(const AccelerationEnvelope& envelope) override { envelope_ = envelope; }

  /// The set point (world frame, m/s², no gravity) for the next pilot calls;
  /// clamped into the envelope (AccelerationEnvelope::clamp) when flown.
  void setAction(const Vec3& a_world) { action_ = a_world; }
  /// The action as clamped into the current envelope (what the next call flies).
  Vec3 appliedAction() const { return envelope_.clamp(action_); }
  const AccelerationEnvelope& envelope() const { return envelope_; }

 private:
  AccelerationEnvelope envelope_;
  Vec3 action_ = Vec3::Zero();
};

}  // namespace rmpcatch::python
