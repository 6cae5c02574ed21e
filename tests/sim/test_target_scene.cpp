// The target scene: the target's path and its drift in the wind at hand-derived
// positions, decoys of the configured kinds in turn, and path kinds parsed once.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rmpcatch/sim/target_scene.hpp"

using namespace rmpcatch;
using namespace rmpcatch::sim;

namespace {

// A target flying level along +x (phi = 0, theta = 90°) at `speed_mps`.
TargetSceneParams levelAlongX(double speed_mps) {
  TargetSceneParams p;
  p.path.kind = PathKind::kLinear;
  p.path.speed_mps = speed_mps;
  p.path.phi_min_rad = p.path.phi_max_rad = 0.0;
  p.path.theta_min_rad = p.path.theta_max_rad = M_PI / 2.0;
  p.path.floor_clearance_m = 0.0;
  return p;
}

}  // namespace

TEST(TargetScene, LinearTargetIsWhereSpeedTimesTimePutsIt) {
  TargetScene scene(levelAlongX(2.0), nullptr);
  const Vec3 start(1, 2, 20);
  scene.reset(start, 5);
  for (int k = 0; k < 1000; ++k) scene.step(0.002, {});  // 2 s
  // x = 1 + 2 m/s x 2 s; y and z stay (sin 90° = 1, cos 90° ~ 6e-17).
  EXPECT_NEAR(scene.targetPosition().x(), 5.0, 1e-9);
  EXPECT_NEAR(scene.targetPosition().y(), 2.0, 1e-9);
  EXPECT_NEAR(scene.targetPosition().z(), 20.0, 1e-9);
  EXPECT_NEAR((scene.targetVelocity() - Vec3(2, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_FALSE(scene.ended());
}

TEST(TargetScene, WindDriftsTheTargetDownwindOnlyWhenTheWindIsOn) {
  TargetSceneParams p = levelAlongX(0.0);
  p.path.kind = PathKind::kStationary;
  p.wind = true;
  TargetScene scene(p, nullptr);
  const Vec3 start(0, 0, 20);
  scene.reset(start, 1);
  const Vec3 wind(0, 4, 0);
  SceneInput in;
  in.wind_world = &wind;
  for (int k = 0; k < 5000; ++k) scene.step(0.002, in);  // 10 s: the drift has settled
  // Steady state of e'' = κ (w - e') - ω² e - 2ζω e' (TargetDrift): e = κ w / ω².
  const TargetWindResponse r;
  EXPECT_NEAR(scene.targetPosition().y(), r.drag_per_s * 4.0 / (r.hold_omega_rad_s * r.hold_omega_rad_s), 0.01);
  EXPECT_NEAR(scene.targetPosition().x(), 0.0, 1e-12);
  // Without a wind given, the path alone.
  TargetScene still(p, nullptr);
  still.reset(start, 1);
  for (int k = 0; k < 100; ++k) still.step(0.002, {});
  EXPECT_EQ(still.targetPosition(), start);
}

TEST(TargetScene, DecoysTakeTheConfiguredKindsInTurn) {
  TargetSceneParams p = levelAlongX(2.0);
  p.decoy_count = 5;
  p.decoy_distance_min_m = 3.0;
  p.decoy_distance_max_m = 6.0;
  p.decoy_kinds = {{DecoyLook::kBalloon, PathKind::kStationary, 0.0, -1.0},
                   {DecoyLook::kDrone, PathKind::kLinear, 7.0, -1.0}};
  const std::vector<DecoyLook> looks = p.decoyLooks();
  ASSERT_EQ(looks.size(), 5u);
  EXPECT_EQ(looks[0], DecoyLook::kBalloon);
  EXPECT_EQ(looks[1], DecoyLook::kDrone);
  EXPECT_EQ(looks[4], DecoyLook::kBalloon);
  TargetScene scene(p, nullptr);
  const Vec3 start(0, 0, 30);
  scene.reset(start, 9);
  ASSERT_EQ(scene.decoyCount(), 5);
  std::vector<Vec3> starts;
  for (int i = 0; i < 5; ++i) {
    const double r = (scene.decoy(i).position() - start).norm();
    EXPECT_GE(r, 3.0) << "decoy " << i;
    EXPECT_LE(r, 6.0) << "decoy " << i;
    starts.push_back(scene.decoy(i).position());
  }
  for (int k = 0; k < 500; ++k) scene.step(0.002, {});  // 1 s
  for (int i = 0; i < 5; ++i) {
    const double moved = (scene.decoy(i).position() - starts[static_cast<std::size_t>(i)]).norm();
    EXPECT_NEAR(moved, i % 2 == 0 ? 0.0 : 7.0, 1e-6) << "decoy " << i;  // balloons still, drones 7 m/s
  }
}

TEST(TargetScene, DecoysDoNotChangeTheTargetsPath) {
  TargetSceneParams p = levelAlongX(3.0);
  p.path.kind = PathKind::kRandom;
  TargetScene alone(p, nullptr);
  p.decoy_count = 3;
  TargetScene cluttered(p, nullptr);
  alone.reset(Vec3(0, 0, 30), 4);
  cluttered.reset(Vec3(0, 0, 30), 4);
  for (int k = 0; k < 2000; ++k) {
    alone.step(0.002, {});
    cluttered.step(0.002, {});
  }
  EXPECT_EQ(alone.targetPosition(), cluttered.targetPosition());  // bit for bit: streams of their own
}

TEST(TargetScene, DefaultDecoyKindsAreTheBirdTheDroneAndTheBalloon) {
  const auto k = defaultDecoyKinds();
  ASSERT_EQ(k.size(), 3u);
  EXPECT_EQ(k[0].look, DecoyLook::kBird);
  EXPECT_EQ(k[0].path, PathKind::kRandom);
  EXPECT_EQ(k[0].speed_mps, 5.0);
  EXPECT_EQ(k[0].random_dphi_rad, 4.0 * M_PI / 180.0);
  EXPECT_EQ(k[1].path, PathKind::kLinear);
  EXPECT_EQ(k[1].speed_mps, 2.0);
  EXPECT_EQ(k[2].path, PathKind::kStationary);
}

TEST(TargetScene, DecoysWithoutKindsAreRefused) {
  TargetSceneParams p;
  p.decoy_count = 1;
  p.decoy_kinds.clear();
  EXPECT_THROW(TargetScene(p, nullptr), std::invalid_argument);
}

TEST(PathKind, NamesParseToTheirKindsAndBack) {
  for (const std::string& name : pathKindNames()) EXPECT_EQ(pathKindName(parsePathKind(name)), name);
  EXPECT_EQ(parsePathKind("zigzag"), PathKind::kZigzag);
  EXPECT_THROW(parsePathKind("Linear"), std::invalid_argument);
  EXPECT_EQ(parseDecoyLook("balloon"), DecoyLook::kBalloon);
  EXPECT_THROW(parseDecoyLook("kite"), std::invalid_argument);
}

namespace {

// An evader cruising level along +x at 2 m/s, noticing the carrier within 15 m
// at once (no reaction delay), with a floor 8 m over flat ground.
TargetSceneParams evaderAlongX(EvadeStrategy strategy) {
  TargetSceneParams p = levelAlongX(2.0);
  p.path.kind = PathKind::kEvader;
  p.path.floor_clearance_m = 8.0;
  p.evader.strategy = strategy;
  p.evader.cruise_speed_mps = 2.0;
  p.evader.reaction_s = 0.0;
  p.evader.sense_range_m = 15.0;
  return p;
}

}  // namespace

TEST(TargetScene, EvaderCruisesAlongItsDrawnHeadingWhileTheCarrierIsOutOfRange) {
  TargetScene scene(evaderAlongX(EvadeStrategy::kFlee), nullptr);
  EXPECT_TRUE(TargetScene(levelAlongX(1.0), nullptr).params().path.kind != PathKind::kEvader);
  const Vec3 start(0, 0, 20);
  scene.reset(start, 3);
  ASSERT_TRUE(scene.reactive());
  ASSERT_NE(scene.evader(), nullptr);
  CarrierState far;
  far.p_world = Vec3(0, 0, -100);  // 120 m below: out of range
  SceneInput in;
  in.carrier = &far;
  for (int k = 0; k < 1000; ++k) scene.step(0.002, in);  // 2 s at 2 m/s along +x
  EXPECT_NEAR((scene.targetPosition() - Vec3(4, 0, 20)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((scene.targetVelocity() - Vec3(2, 0, 0)).norm(), 0.0, 1e-9);
  EXPECT_FALSE(scene.evader()->aware());
}

TEST(TargetScene, EvaderFleesUpAndAwayFromTheCarrierBelowIt) {
  TargetScene scene(evaderAlongX(EvadeStrategy::kFlee), nullptr);
  const Vec3 start(0, 0, 20);
  scene.reset(start, 3);
  CarrierState below;
  below.p_world = Vec3(-3, 0, 12);  // 8.5 m off, below and behind
  SceneInput in;
  in.carrier = &below;
  for (int k = 0; k < 50; ++k) scene.step(0.002, in);
  EXPECT_TRUE(scene.evader()->aware());
  for (int k = 50; k < 1500; ++k) scene.step(0.002, in);  // 3 s
  const Vec3 moved = scene.targetPosition() - start;
  EXPECT_GT(moved.z(), 5.0);                   // climbing away
  EXPECT_GT(moved.x(), 4.0);                   // and on, away from a carrier behind it
  EXPECT_LE(scene.targetVelocity().norm(), 5.0 + 1e-9);  // its top speed (EvaderParams default)
  EXPECT_GT((scene.targetPosition() - below.p_world).norm(), (start - below.p_world).norm() + 8.0);
}

TEST(TargetScene, EvaderNeedsTheCarrierAndNeverSinksUnderItsFloor) {
  TargetSceneParams p = evaderAlongX(EvadeStrategy::kFlee);
  p.evader.flee_up_weight = 0.0;  // level away: from a carrier above, straight down
  TargetScene scene(p, [](double, double) { return 2.0; });
  const Vec3 start(0, 0, 12);  // 10 m over the ground; the floor is 8 m over it (z = 10)
  scene.reset(start, 1);
  EXPECT_THROW(scene.step(0.002, {}), std::logic_error);
  CarrierState above;
  above.p_world = Vec3(0, 0, 14);
  SceneInput in;
  in.carrier = &above;
  double lowest = 1e9;
  for (int k = 0; k < 5000; ++k) {
    scene.step(0.002, in);
    lowest = std::min(lowest, scene.targetPosition().z());
  }
  EXPECT_GE(lowest, 10.0);
  EXPECT_LT(lowest, 10.5);  // it did dive towards the floor
}
