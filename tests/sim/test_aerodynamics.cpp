#include <gtest/gtest.h>

#include <cmath>

#include "rmpcatch/sim/aerodynamics.hpp"

using namespace rmpcatch;
using namespace rmpcatch::sim;

namespace {

// The firefly layout: six rotors on a 0.215 m circle, 0.03 m above the centre of mass.
VehicleParams hex() {
  VehicleParams v;
  v.mass_kg = 1.53;
  for (int i = 0; i < 6; ++i) {
    const double a = M_PI / 6 + i * M_PI / 3;
    Rotor r;
    r.position_body = Vec3(0.215 * std::cos(a), 0.215 * std::sin(a), 0.03);
    r.spin = i % 2 ? -1.0 : 1.0;
    v.rotors.push_back(r);
  }
  return v;
}

AeroParams on() {
  AeroParams p;
  p.enabled = true;
  return p;
}

// Every rotor at thrust `t`.
Wrench withEqualThrust(const AeroParams& p, const CarrierState& s, const Vec3& wind, double t) {
  const std::vector<double> th(6, t);
  return aerodynamicWrench(p, hex(), s, wind, th.data(), th.size());
}

}  // namespace

TEST(Aerodynamics, OffGivesNothing) {
  AeroParams p;
  CarrierState s;
  s.v_world = Vec3(3, 1, -2);
  const Wrench w = withEqualThrust(p, s, Vec3(5, 0, 0), 2.5);
  EXPECT_EQ(w.force_world, Vec3::Zero());
  EXPECT_EQ(w.torque_world, Vec3::Zero());
}

TEST(Aerodynamics, LevelHoverInSteadyWindMatchesHandDerivedForce) {
  // Level, at rest, wind 5 m/s along +x: airspeed −5 x. Each rotor turns at
  // ω = sqrt(T/k_T) and is pushed downwind by ω λ 5; the body by c_x 5².
  const AeroParams p = on();
  CarrierState s;
  const double T = 2.5;
  const double omega = std::sqrt(T / p.thrust_coeff);
  const Wrench w = withEqualThrust(p, s, Vec3(5, 0, 0), T);
  const double expected = 6 * omega * p.rotor_drag_coeff * 5.0 + p.body_drag_coeff.x() * 25.0;
  EXPECT_NEAR(w.force_world.x(), expected, 1e-12);
  EXPECT_NEAR(w.force_world.y(), 0.0, 1e-12);
  EXPECT_NEAR(w.force_world.z(), 0.0, 1e-12);
  // The rotor forces act 0.03 m above the centre of mass: pitch moment r_z F_x about +y, no yaw.
  EXPECT_NEAR(w.torque_world.y(), 0.03 * 6 * omega * p.rotor_drag_coeff * 5.0, 1e-12);
  EXPECT_NEAR(w.torque_world.x(), 0.0, 1e-12);
  EXPECT_NEAR(w.torque_world.z(), 0.0, 1e-12);
}

TEST(Aerodynamics, AxialAirspeedMeetsOnlyBodyDrag) {
  // Falling straight down: the rotor-drag airspeed is along the rotor axes.
  const AeroParams p = on();
  CarrierState s;
  s.v_world = Vec3(0, 0, -7);
  const Wrench w = withEqualThrust(p, s, Vec3::Zero(), 3.0);
  EXPECT_NEAR(w.force_world.z(), p.body_drag_coeff.z() * 49.0, 1e-12);
  EXPECT_NEAR(w.force_world.head<2>().norm(), 0.0, 1e-12);
  EXPECT_NEAR(w.torque_world.norm(), 0.0, 1e-12);
}

TEST(Aerodynamics, StoppedRotorsHaveNoRotorDrag) {
  const AeroParams p = on();
  CarrierState s;
  s.v_world = Vec3(4, 0, 0);
  const Wrench w = withEqualThrust(p, s, Vec3::Zero(), 0.0);
  EXPECT_NEAR(w.force_world.x(), -p.body_drag_coeff.x() * 16.0, 1e-12);
}

TEST(Aerodynamics, FrameInvariantUnderYawWithIsotropicDrag) {
  // With equal horizontal coefficients and a hex layout, yawing carrier and wind
  // together rotates the force with them (the body-axis maths is consistent).
  const AeroParams p = on();
  CarrierState a, b;
  a.v_world = Vec3(1.0, 0.5, 0.2);
  const double yaw = 0.7;
  const Eigen::AngleAxisd R(yaw, Vec3::UnitZ());
  b.q_world_body = Quat(R);
  b.v_world = R * a.v_world;
  const std::vector<double> thrust{2.0, 2.5, 3.0, 2.2, 2.8, 2.4};
  // Rotating the body permutes nothing, so compare against the yawed rotor layout.
  const Wrench wa = aerodynamicWrench(p, hex(), a, Vec3(3, -1, 0), thrust.data(), thrust.size());
  const Wrench wb = aerodynamicWrench(p, hex(), b, R * Vec3(3, -1, 0), thrust.data(), thrust.size());
  EXPECT_LT((R * wa.force_world - wb.force_world).norm(), 1e-12);
  EXPECT_LT((R * wa.torque_world - wb.torque_world).norm(), 1e-12);
}

TEST(Aerodynamics, RotationRateAddsHubVelocity) {
  // Yawing at r rad/s in still air: each hub moves tangentially at 0.215 r; the
  // rotor drag opposes it, giving a yaw damping moment −6 ω λ 0.215² r.
  const AeroParams p = on();
  CarrierState s;
  s.omega_body = Vec3(0, 0, 2.0);
  const double T = 2.5, omega = std::sqrt(T / p.thrust_coeff);
  const Wrench w = withEqualThrust(p, s, Vec3::Zero(), T);
  EXPECT_NEAR(w.torque_world.z(), -6 * omega * p.rotor_drag_coeff * 0.215 * 0.215 * 2.0, 1e-12);
  EXPECT_NEAR(w.force_world.norm(), 0.0, 1e-12);
}

TEST(Aerodynamics, TerminalSpeedFormula) {
  const AeroParams p = on();
  EXPECT_NEAR(fallingTerminalSpeed(p, hex()), std::sqrt(1.53 * 9.81 / p.body_drag_coeff.z()), 1e-12);
}
