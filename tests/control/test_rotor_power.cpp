// The rotor power model (control/rotor_power.hpp) against hand-derived values.
#include <gtest/gtest.h>

#include <cmath>

#include "rmpcatch/control/rotor_power.hpp"

namespace rmpcatch::control {
namespace {

TEST(RotorPower, HoverPowerOfTheCarrierByMomentumTheory) {
  const RotorPowerModel m;
  // The carrier's hover: 1.53 kg x 9.81 m/s² over six rotors = 2.5015 N each.
  // A = pi 0.01 = 0.0314159 m²; sqrt(2 x 1.225 x A) = 0.277433;
  // T^1.5 = 3.95652; ideal 14.2612 W; / 0.65 = 21.9403 W per rotor.
  const double t = 1.53 * 9.81 / 6.0;
  EXPECT_NEAR(m.power_w(t), 21.9403, 1e-3);
  EXPECT_NEAR(6.0 * m.power_w(t), 131.642, 1e-2);
}

TEST(RotorPower, GrowsAsThrustToTheThreeHalvesAndIsZeroWithoutThrust) {
  const RotorPowerModel m;
  EXPECT_EQ(m.power_w(0.0), 0.0);
  EXPECT_EQ(m.power_w(-1.0), 0.0);
  // Doubling the thrust multiplies the power by 2^1.5.
  EXPECT_NEAR(m.power_w(4.0) / m.power_w(2.0), std::pow(2.0, 1.5), 1e-12);
  // A larger disc needs less power for the same thrust: P ~ 1/r.
  RotorPowerModel big = m;
  big.radius_m = 0.2;
  EXPECT_NEAR(big.power_w(3.0), 0.5 * m.power_w(3.0), 1e-12);
  // A better figure of merit, less power: P ~ 1/FM.
  RotorPowerModel ideal = m;
  ideal.figure_of_merit = 1.0;
  EXPECT_NEAR(ideal.power_w(3.0), 0.65 * m.power_w(3.0), 1e-12);
}

}  // namespace
}  // namespace rmpcatch::control
