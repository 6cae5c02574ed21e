#include "action_pilot.hpp"

#include <cmath>

#include "python_pilot.hpp"  // kSetpointHorizon_s: the same hold as a Python pilot's set point
#include "rmpcatch/flight/point_mass.hpp"
#include "rmpcatch/planner/planner.hpp"

namespace rmpcatch::python {

void ActionPilot::reset(const flight::PilotSetup& setup) {
  envelope_ = setup.envelope;
  action_ = Vec3::Zero();
}

bool ActionPilot::plan(const flight::PilotInput& in, Trajectory& out) {
  constexpr double kDt_s = 0.01;
  const Vec3 a = appliedAction();
  const int n = static_cast<int>(std::lround(kSetpointHorizon_s / kDt_s)) + 1;
  flight::rolloutPointMass(in.t_s, in.carrier->p_world, in.carrier->v_world, planner::yawOf(in.carrier->q_world_body), n,
                           kDt_s, [&a](double, const Vec3&, const Vec3&) { return a; }, out);
  return true;
}

}  // namespace rmpcatch::python
