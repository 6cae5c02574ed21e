#include <gtest/gtest.h>

#include <cmath>

#include "rmpcatch/sim/world.hpp"

using namespace rmpcatch;
using namespace rmpcatch::sim;

TEST(World, LoadsFlatSceneWithFireflyAirframe) {
  World w(WorldParams{});
  const auto& v = w.vehicle();
  EXPECT_NEAR(v.mass_kg, 1.53, 1e-12);
  ASSERT_EQ(v.rotors.size(), 6u);
  EXPECT_NEAR(v.rotors[0].position_body.head<2>().norm(), 0.215, 1e-4);
  EXPECT_NEAR(v.yaw_moment_coeff_m, 0.016, 1e-12);
  EXPECT_NEAR(v.rotor_thrust_max_n, 6.0, 1e-12);
  EXPECT_NEAR(v.inertia_body(2, 2), 0.0806, 1e-9);
  // Alternating spins cancel the yaw moment at equal thrust.
  double spin_sum = 0;
  for (const auto& r : v.rotors) spin_sum += r.spin;
  EXPECT_EQ(spin_sum, 0.0);
}

TEST(World, HoverThrustHoldsTheCarrierStill) {
  World w(WorldParams{});
  w.reset(Vec3(0, 0, 10), 0.0, Vec3(0, 0, 15));
  w.setHoverThrust();
  w.setRotorCommands({2.5, 2.5, 2.5, 2.5, 2.5, 2.5});
  RotorArray hover;
  hover.fill(1.53 * 9.81 / 6);
  w.setRotorCommands(hover);
  for (int i = 0; i < 500; ++i) w.step();
  EXPECT_NEAR(w.carrierState().p_world.z(), 10.0, 1e-6);
  EXPECT_NEAR(w.groundClearance(), 10.0, 1e-6);
  EXPECT_FALSE(w.carrierTouchesTerrain());
  EXPECT_FALSE(w.diverged());
}

TEST(World, MotorsOffFallsAndTouchesGround) {
  World w(WorldParams{});
  w.reset(Vec3(0, 0, 3), 0.0, Vec3(0, 0, 15));
  bool touched = false;
  for (int i = 0; i < 2000 && !touched; ++i) {
    w.step();
    touched = w.carrierTouchesTerrain();
  }
  EXPECT_TRUE(touched);
}

TEST(World, MountainTerrainMatchesRayClearance) {
  WorldParams p;
  p.scene = "mountain";
  p.terrain.type = "hill";
  World w(p);
  EXPECT_NEAR(w.terrainHeight(20, 0), 8.0, 1e-6);
  const double xs[] = {20.0, 14.3, 25.7, 8.1, 31.0};
  const double ys[] = {0.0, 3.3, -6.2, 1.7, 4.9};
  for (int k = 0; k < 5; ++k) {
    w.reset(Vec3(xs[k], ys[k], 15), 0.0, Vec3(0, 0, 30));
    const double expected = 15.0 - w.terrainHeight(xs[k], ys[k]);
    EXPECT_NEAR(w.groundClearance(), expected, 2e-3) << "at " << xs[k] << ", " << ys[k];
  }
}

// WorldParams::time_physics counts and times every mj_step since the last
// reset; off (the default) it counts nothing and the steps are the same.
TEST(World, TimesItsPhysicsStepsOnlyWhenAsked) {
  sim::WorldParams timed;
  timed.time_physics = true;
  sim::World a(timed), b{sim::WorldParams{}};
  for (sim::World* w : {&a, &b}) {
    w->setHoverThrust();
    for (int i = 0; i < 50; ++i) w->step();
  }
  EXPECT_EQ(a.physicsSteps(), 50);
  EXPECT_GT(a.physicsWallTimeS(), 0.0);
  EXPECT_EQ(b.physicsSteps(), 0);
  EXPECT_EQ(b.physicsWallTimeS(), 0.0);
  EXPECT_EQ(a.carrierState().p_world, b.carrierState().p_world);
  a.reset(Vec3(0, 0, 10), 0.0, Vec3(3, 0, 16));
  EXPECT_EQ(a.physicsSteps(), 0);
  EXPECT_EQ(a.physicsWallTimeS(), 0.0);
}
