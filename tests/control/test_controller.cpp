// The assembled controller: hover is exact, errors tilt the right way, the
// trajectory buffer is reused, the reference is the sampled trajectory.
#include <gtest/gtest.h>

#include <cmath>

#include "rmpcatch/control/firefly.hpp"
#include "rmpcatch/control/tracking_controller.hpp"

namespace rmpcatch::control {
namespace {

CarrierState stateAt(const Vec3& p, double yaw_rad) {
  CarrierState s;
  s.p_world = p;
  s.q_world_body = Quat(Eigen::AngleAxisd(yaw_rad, Vec3::UnitZ()));
  return s;
}

Trajectory line(double t_start_s, int n, const Vec3& p0, const Vec3& v) {
  Trajectory tr;
  tr.t_start_s = t_start_s;
  tr.dt_s = 0.01;
  for (int i = 0; i < n; ++i) {
    TrajectoryPoint pt;
    pt.p_world = p0 + v * (i * 0.01);
    pt.v_world = v;
    pt.yaw_rad = 0.3;
    tr.points.push_back(pt);
  }
  return tr;
}

TEST(TrackingController, HoverWithZeroErrorCommandsWeightOverSixPerRotor) {
  const VehicleParams v = fireflyVehicle();
  for (double yaw : {0.0, 1.0, -2.8}) {
    TrackingController ctrl(ControllerParams{}, v);
    const Vec3 p(0.0, 0.0, 10.0);
    ctrl.setTrajectory(holdTrajectory(p, yaw));
    const ControlOutput& out = ctrl.update(stateAt(p, yaw), 0.0);
    for (int i = 0; i < kRotorCount; ++i) {
      EXPECT_NEAR(out.rotor_thrust_n(i), v.mass_kg * v.gravity_mps2 / 6.0, 1e-9)
          << "rotor " << i << " at yaw " << yaw;
    }
    EXPECT_FALSE(out.saturated());
    EXPECT_LT(out.torque_cmd_body.norm(), 1e-12) << out.torque_cmd_body.transpose();
    EXPECT_LT(out.attitude_error.norm(), 1e-12);
  }
}

TEST(TrackingController, ReferenceAheadAlongXTiltsNoseDownAndSlowsFrontRotors) {
  TrackingController ctrl(ControllerParams{}, fireflyVehicle());
  ctrl.setTrajectory(holdTrajectory(Vec3(1.0, 0.0, 10.0), 0.0));
  const ControlOutput& out = ctrl.update(stateAt(Vec3(0.0, 0.0, 10.0), 0.0), 0.0);
  EXPECT_GT(out.thrust_world_n.x(), 0.0);
  EXPECT_GT((out.q_world_body_des * Vec3::UnitZ()).x(), 0.0) << "desired body z leans toward +x";
  EXPECT_GT(out.rate_cmd_body.y(), 0.0) << "pitch rate about +y (nose down)";
  EXPECT_GT(out.angular_accel_cmd_body.y(), 0.0);
  EXPECT_GT(out.torque_cmd_body.y(), 0.0);
  const VehicleParams v = fireflyVehicle();
  for (int i = 0; i < kRotorCount; ++i) {
    const double x = v.rotors[static_cast<std::size_t>(i)].position_body.x();
    if (x > 0.01) {
      EXPECT_LT(out.rotor_thrust_n(i), out.rotor_thrust_n(3)) << "front rotor " << i << " vs rear rotor 3";
    }
  }
}

TEST(TrackingController, CarrierTooLowRaisesEveryRotor) {
  TrackingController ctrl(ControllerParams{}, fireflyVehicle());
  ctrl.setTrajectory(holdTrajectory(Vec3(0.0, 0.0, 10.0), 0.0));
  const ControlOutput& out = ctrl.update(stateAt(Vec3(0.0, 0.0, 9.5), 0.0), 0.0);
  const double hover = ctrl.hoverRotorThrust();
  for (int i = 0; i < kRotorCount; ++i) EXPECT_GT(out.rotor_thrust_n(i), hover) << "rotor " << i;
  EXPECT_NEAR(out.collective_thrust_n, fireflyVehicle().mass_kg * (9.81 + 0.5 * ControllerParams{}.kp_z_per_s2), 1e-9);
}

TEST(TrackingController, YawErrorTurnsTowardReferenceYaw) {
  TrackingController ctrl(ControllerParams{}, fireflyVehicle());
  ctrl.setTrajectory(holdTrajectory(Vec3(0.0, 0.0, 10.0), 0.5));
  const ControlOutput& out = ctrl.update(stateAt(Vec3(0.0, 0.0, 10.0), 0.0), 0.0);
  EXPECT_GT(out.rate_cmd_body.z(), 0.0);
  EXPECT_GT(out.wrench_achieved(3), 0.0) << "positive yaw torque achieved";
}

TEST(TrackingController, OutputReferenceIsTrajectorySampledAtUpdateTime) {
  TrackingController ctrl(ControllerParams{}, fireflyVehicle());
  const Trajectory tr = line(2.0, 200, Vec3(0, 0, 10), Vec3(2.0, -1.0, 0.5));
  ctrl.setTrajectory(tr);
  for (double t : {1.0, 2.0, 2.345, 3.99, 5.0}) {
    const TrajectoryPoint want = tr.sample(t);
    const ControlOutput& out = ctrl.update(stateAt(Vec3(0, 0, 10), 0.0), t);
    EXPECT_LT((out.reference.p_world - want.p_world).norm(), 1e-12) << "t " << t;
    EXPECT_LT((out.reference.v_world - want.v_world).norm(), 1e-12) << "t " << t;
  }
}

TEST(TrackingController, SetTrajectoryReusesItsBufferWhenSizesMatch) {
  TrackingController ctrl(ControllerParams{}, fireflyVehicle());
  ctrl.setTrajectory(line(0.0, 200, Vec3(0, 0, 10), Vec3(1, 0, 0)));
  const TrajectoryPoint* buffer = ctrl.trajectory().points.data();
  const std::size_t capacity = ctrl.trajectory().points.capacity();
  for (int k = 1; k < 20; ++k) {
    ctrl.setTrajectory(line(0.1 * k, 200, Vec3(0.1 * k, 0, 10), Vec3(1, 0, 0)));
    ASSERT_EQ(ctrl.trajectory().points.data(), buffer) << "reallocated at replan " << k;
  }
  EXPECT_EQ(ctrl.trajectory().points.capacity(), capacity);
  EXPECT_DOUBLE_EQ(ctrl.trajectory().t_start_s, 1.9);
  EXPECT_NEAR(ctrl.trajectory().points.front().p_world.x(), 1.9, 1e-12);
}

TEST(TrackingController, EmptyTrajectoryHoldsPositionAndYawOfFirstUpdate) {
  TrackingController ctrl(ControllerParams{}, fireflyVehicle());
  ctrl.setTrajectory(Trajectory{});
  const ControlOutput& first = ctrl.update(stateAt(Vec3(3.0, -2.0, 7.0), 0.8), 0.0);
  EXPECT_LT((first.reference.p_world - Vec3(3.0, -2.0, 7.0)).norm(), 1e-12);
  EXPECT_NEAR(first.reference.yaw_rad, 0.8, 1e-12);
  const ControlOutput& later = ctrl.update(stateAt(Vec3(3.5, -2.0, 7.0), 0.8), 0.1);
  EXPECT_LT((later.reference.p_world - Vec3(3.0, -2.0, 7.0)).norm(), 1e-12) << "hold point kept";
  EXPECT_LT(later.thrust_world_n.x(), 0.0);
}

TEST(TrackingController, RejectsOutOfRangeParamsAndUnflyableAirframes) {
  const VehicleParams v = fireflyVehicle();
  ControllerParams p;
  p.rate_hz = 0.0;
  EXPECT_THROW(TrackingController(p, v), std::invalid_argument);
  p = ControllerParams{};
  p.max_tilt_deg = 90.0;
  EXPECT_THROW(TrackingController(p, v), std::invalid_argument);
  p = ControllerParams{};
  p.thrust_max_fraction = p.thrust_min_fraction;
  EXPECT_THROW(TrackingController(p, v), std::invalid_argument);
  p = ControllerParams{};
  p.rate_gain_per_s.z() = 0.0;
  EXPECT_THROW(TrackingController(p, v), std::invalid_argument);
  VehicleParams heavy = v;
  heavy.mass_kg = 4.0;  // 39 N > 0.9 x 36 N
  EXPECT_THROW(TrackingController(ControllerParams{}, heavy), std::invalid_argument);
  EXPECT_NO_THROW(TrackingController(ControllerParams{}, v));
}

TEST(FireflyVehicle, MatchesTheRotorSReferenceValues) {
  const VehicleParams v = fireflyVehicle();
  EXPECT_DOUBLE_EQ(v.mass_kg, 1.53);
  EXPECT_DOUBLE_EQ(v.inertia_body(0, 0), 0.0347563);
  EXPECT_DOUBLE_EQ(v.inertia_body(1, 1), 0.0458929);
  EXPECT_DOUBLE_EQ(v.inertia_body(2, 2), 0.0977);
  EXPECT_DOUBLE_EQ(v.inertia_body(0, 1), 0.0);
  EXPECT_DOUBLE_EQ(v.rotor_thrust_max_n, 6.0);
  EXPECT_DOUBLE_EQ(v.yaw_moment_coeff_m, 0.016);
  ASSERT_EQ(v.rotors.size(), 6u);
  // The MJCF (models/hexacopter.xml) puts rotor 0 at (0.18620, 0.10750) with
  // yaw gear -0.016, rotor 1 at (0, 0.215) with +0.016, ...
  const double xs[] = {0.18620, 0.0, -0.18620, -0.18620, 0.0, 0.18620};
  const double ys[] = {0.10750, 0.215, 0.10750, -0.10750, -0.215, -0.10750};
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_NEAR(v.rotors[k].position_body.x(), xs[k], 1e-5) << "rotor " << k;
    EXPECT_NEAR(v.rotors[k].position_body.y(), ys[k], 1e-5) << "rotor " << k;
    EXPECT_NEAR(v.rotors[k].position_body.norm(), 0.215, 1e-12) << "rotor " << k;
    EXPECT_DOUBLE_EQ(v.rotors[k].spin, k % 2 == 0 ? -1.0 : 1.0) << "rotor " << k;
  }
}

}  // namespace
}  // namespace rmpcatch::control
