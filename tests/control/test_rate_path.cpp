// The controller's direct rate path (updateRates, docs/CONTROLLER.md "Direct
// rate path"): clamping, the rate loop's sign and size, the allocation of the
// commanded thrust, and that the trajectory path is untouched by it.
#include <gtest/gtest.h>

#include <cmath>

#include "control/closed_loop.hpp"
#include "rmpcatch/control/firefly.hpp"
#include "rmpcatch/control/tracking_controller.hpp"

namespace rmpcatch::control {
namespace {

double weightN(const TrackingController& c) { return c.vehicle().mass_kg * c.vehicle().gravity_mps2; }

CarrierState levelAt(const Vec3& p) {
  CarrierState s;
  s.p_world = p;
  return s;
}

TEST(RatePath, ClampsEachRateToTheLimitAndTheThrustToZeroAndTheCollectiveMax) {
  const ControllerParams params;  // rate limit (5, 5, 2) rad/s
  TrackingController ctrl(params, fireflyVehicle());
  RateThrustCommand asked;
  asked.rate_body_radps = Vec3(12.0, -7.0, 1.5);
  asked.collective_thrust_n = -3.0;
  const RateThrustCommand c = ctrl.clampRates(asked);
  EXPECT_EQ(c.rate_body_radps, Vec3(5.0, -5.0, 1.5));
  EXPECT_EQ(c.collective_thrust_n, 0.0);
  asked.collective_thrust_n = 1e3;
  EXPECT_EQ(ctrl.clampRates(asked).collective_thrust_n, ctrl.thrustLimits().collective_max_n);
  const ControlOutput& u = ctrl.updateRates(levelAt(Vec3(0, 0, 10)), asked);
  EXPECT_EQ(u.rate_cmd_body, Vec3(5.0, -5.0, 1.5));
  EXPECT_TRUE(u.thrust_limited);
}

TEST(RatePath, ZeroRatesAtRestGiveTheCommandedThrustEquallyOnEveryRotor) {
  TrackingController ctrl(ControllerParams{}, fireflyVehicle());
  RateThrustCommand cmd;
  cmd.collective_thrust_n = weightN(ctrl);
  const ControlOutput& u = ctrl.updateRates(levelAt(Vec3(1, 2, 10)), cmd);
  for (int i = 0; i < kRotorCount; ++i) EXPECT_NEAR(u.rotor_thrust_n[i], ctrl.hoverRotorThrust(), 1e-9);
  EXPECT_NEAR(u.wrench_achieved(0), weightN(ctrl), 1e-9);
  EXPECT_NEAR(u.accel_cmd_world.norm(), 0.0, 1e-12);  // m g along body z: no acceleration
  EXPECT_EQ(u.reference.p_world, Vec3(1, 2, 10));       // the state stands in for the reference
  EXPECT_FALSE(u.saturated());
}

TEST(RatePath, RateErrorDemandsTheRateLoopsAngularAcceleration) {
  const ControllerParams params;
  TrackingController ctrl(params, fireflyVehicle());
  CarrierState s = levelAt(Vec3(0, 0, 10));
  s.omega_body = Vec3(0.2, 0.0, 0.0);
  RateThrustCommand cmd;
  cmd.rate_body_radps = Vec3(1.0, -0.5, 0.0);
  cmd.collective_thrust_n = weightN(ctrl);
  const ControlOutput& u = ctrl.updateRates(s, cmd);
  const Vec3 expected = params.rate_gain_per_s.cwiseProduct(cmd.rate_body_radps - s.omega_body);
  EXPECT_NEAR((u.angular_accel_cmd_body - expected).norm(), 0.0, 1e-12);
  EXPECT_GT(u.wrench_achieved(1), 0.0);  // positive roll torque
  EXPECT_LT(u.wrench_achieved(2), 0.0);  // negative pitch torque
}

TEST(RatePath, ClosedLoopRollRateFollowsTheCommandInTheIndependentPlant) {
  TrackingController ctrl(ControllerParams{}, fireflyVehicle());
  control_test::RigidBodyPlant plant(control_test::fireflyPlant());
  control_test::startAt(plant, Vec3(0, 0, 10), ctrl.hoverRotorThrust());
  RateThrustCommand cmd;
  cmd.rate_body_radps = Vec3(1.0, 0.0, 0.0);
  cmd.collective_thrust_n = weightN(ctrl);
  const double dt = ctrl.params().dt_s();
  double sum = 0.0;
  int n = 0;
  for (int k = 0; k < 400; ++k) {  // 0.8 s
    plant.step(ctrl.updateRates(plant.state(), cmd).rotor_thrust_n, dt);
    if (k * dt >= 0.3) sum += plant.state().omega_body.x(), ++n;
  }
  EXPECT_NEAR(sum / n, 1.0, 0.03);
}

TEST(RatePath, LeavesTheTrajectoryPathAsItWas) {
  // The same update() sequence with and without updateRates calls in between
  // (the integral and the hold point are untouched by the rate path).
  TrackingController a(ControllerParams{}, fireflyVehicle()), b(ControllerParams{}, fireflyVehicle());
  a.setTrajectory(holdTrajectory(Vec3(0, 0, 10), 0.0));
  b.setTrajectory(holdTrajectory(Vec3(0, 0, 10), 0.0));
  const CarrierState s = levelAt(Vec3(0.1, -0.2, 9.8));
  RateThrustCommand cmd;
  cmd.rate_body_radps = Vec3(1, 1, 1);
  cmd.collective_thrust_n = 5.0;
  for (int k = 0; k < 10; ++k) {
    const double t = k * 0.002;
    const RotorVector ua = a.update(s, t).rotor_thrust_n;
    b.updateRates(s, cmd);
    const RotorVector ub = b.update(s, t).rotor_thrust_n;
    EXPECT_EQ(ua, ub) << "step " << k;
  }
}

}  // namespace
}  // namespace rmpcatch::control
