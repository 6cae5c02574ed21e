#include "action_pilot.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "python_pilot.hpp"  // kSetpointHorizon_s: the same hold as a Python pilot's set point
#include "rmpcatch/flight/point_mass.hpp"
#include "rmpcatch/planner/planner.hpp"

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
    const double h = e.horizontal_max_mps2();
    low.head<3>() = Vec3(-h, -h, -e.down_max_mps2());
    high.head<3>() = Vec3(h, h, e.up_max_mps2());
    return;
  }
  low.head<3>() = -rate_limit_;
  high.head<3>() = rate_limit_;
  high(3) = e.thrust_max_n / e.mass_kg;
}

bool ActionPilot::plan(const flight::PilotInput& in, Trajectory& out) {
  constexpr double kDt_s = 0.01;
  const Vec3 a = appliedAction().head<3>();
  const int n = static_cast<int>(std::lround(kSetpointHorizon_s / kDt_s)) + 1;
  flight::rolloutPointMass(in.t_s, in.carrier->p_world, in.carrier->v_world, planner::yawOf(in.carrier->q_world_body), n,
                           kDt_s, [&a](double, const Vec3&, const Vec3&) { return a; }, out);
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
