#include "action_pilot.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rmpcatch/flight/policy_io.hpp"

namespace rmpcatch::python {

ActionKind actionKindOf(const std::string& name) {
  if (name == "acceleration") return ActionKind::kAcceleration;
  if (name == "body_rate") return ActionKind::kBodyRate;
  throw std::invalid_argument("action: must be 'acceleration' or 'body_rate', got '" + name + "'");
}

const char* actionKindName(ActionKind kind) {
  return kind == ActionKind::kAcceleration ? "acceleration" : "body_rate";
}

int actionSize(ActionKind kind) { return kind == ActionKind::kAcceleration ? 3 : 4; }

void ActionPilot::reset(const flight::PilotSetup& setup) {
  envelope_ = setup.envelope;
  action_ = Action::Zero();
  // Until the first step: hover (zero acceleration; zero rates with thrust g).
  if (kind_ == ActionKind::kBodyRate) action_(3) = envelope_.gravity_mps2;
}

Action ActionPilot::appliedAction() const {
  Action a = Action::Zero();
  if (kind_ == ActionKind::kAcceleration) {
    a.head<3>() = envelope_.clamp(action_.head<3>());
    return a;
  }
  a.head<3>() = action_.head<3>().cwiseMax(-rate_limit_).cwiseMin(rate_limit_);
  a(3) = std::clamp(action_(3), 0.0, envelope_.thrust_max_n / envelope_.mass_kg);
  return a;
}

void ActionPilot::actionBounds(const AccelerationEnvelope& e, Action& low, Action& high) const {
  low.setZero();
  high.setZero();
  if (kind_ == ActionKind::kAcceleration) {
    Vec3 lo, hi;
    flight::accelerationActionBox(e, lo, hi);  // the learned pilot's box too
    low.head<3>() = lo;
    high.head<3>() = hi;
    return;
  }
  low.head<3>() = -rate_limit_;
  high.head<3>() = rate_limit_;
  high(3) = e.thrust_max_n / e.mass_kg;
}

bool ActionPilot::plan(const flight::PilotInput& in, Trajectory& out) {
  flight::holdAcceleration(in.t_s, *in.carrier, appliedAction().head<3>(), out);  // the learned pilot's hold too
  return true;
}

bool ActionPilot::command(const flight::PilotInput& in, control::RateThrustCommand& out) {
  (void)in;
  const Action a = appliedAction();
  out.rate_body_radps = a.head<3>();
  // The controller's mass: the thrust per unit of mass is what the airframe is
  // known to need (g at hover); randomised mass is not known to the carrier.
  out.collective_thrust_n = a(3) * envelope_.mass_kg;
  return true;
}

}  // namespace rmpcatch::python
