#pragma once
// Helpers for the closed-loop tests: the firefly airframe in the independent
// plant, flown by the tracking controller at the controller's own rate.
#include <cmath>

#include "control/rigid_body_plant.hpp"
#include "rmpcatch/control/firefly.hpp"
#include "rmpcatch/control/tracking_controller.hpp"

namespace rmpcatch::control_test {

inline PlantParams fireflyPlant() {
  PlantParams p;
  p.vehicle = control::fireflyVehicle();
  return p;
}

/// Starts the plant at rest at p_world, level with yaw 0, motors at `rotor_thrust_n`.
inline void startAt(RigidBodyPlant& plant, const Vec3& p_world, double rotor_thrust_n) {
  plant.state() = CarrierState{};
  plant.state().p_world = p_world;
  plant.setRotorThrust(rotor_thrust_n);
}

/// Flies for duration_s. Before each controller update `before(t)` may change
/// the trajectory; after each plant step `after(t, state, output)` sees the
/// state at the end of the step (time t).
template <class Before, class After>
void fly(control::TrackingController& ctrl, RigidBodyPlant& plant, double duration_s,
         Before before, After after) {
  const double dt = ctrl.params().dt_s();
  const long steps = std::lround(duration_s / dt);
  for (long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    before(t);
    const control::ControlOutput& out = ctrl.update(plant.state(), t);
    plant.step(out.rotor_thrust_n, dt);
    after(t + dt, plant.state(), out);
  }
}

/// A circle in the horizontal plane around `centre`, sampled like the planner's
/// trajectories (dt 0.01 s), starting at t_start_s, with p, v, a consistent.
inline Trajectory circleTrajectory(const Vec3& centre, double radius_m, double speed_mps,
                                   double t_start_s, double duration_s, double dt_s = 0.01) {
  const double w = speed_mps / radius_m;
  Trajectory tr;
  tr.t_start_s = t_start_s;
  tr.dt_s = dt_s;
  const int n = static_cast<int>(std::lround(duration_s / dt_s)) + 1;
  tr.points.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double phase = w * (t_start_s + i * dt_s);
    TrajectoryPoint& pt = tr.points[static_cast<std::size_t>(i)];
    pt.p_world = centre + radius_m * Vec3(std::cos(phase), std::sin(phase), 0.0);
    pt.v_world = radius_m * w * Vec3(-std::sin(phase), std::cos(phase), 0.0);
    pt.a_world = -radius_m * w * w * Vec3(std::cos(phase), std::sin(phase), 0.0);
    pt.yaw_rad = 0.0;
  }
  return tr;
}

}  // namespace rmpcatch::control_test
