// Issue 24 item 3: capture with contact physics (docs/DYNAMICS.md "Net
// physics"). The target is a MuJoCo body flying its path with bounded thrust,
// the net a ring and a spring-damper pocket on the carrier; each test checks
// MuJoCo's contacts against physical sense: a slow drop stays in, a hit on the
// rim bounces out, momentum is shared in the ratio of the masses, the carrier
// holds the extra weight within bounds, and the feature is off by default.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "flight/flight_helpers.hpp"
#include "rmpcatch/flight/flight.hpp"
#include "rmpcatch/flight/metrics.hpp"
#include "rmpcatch/sim/compiled_scene.hpp"
#include "rmpcatch/sim/world.hpp"

using namespace rmpcatch;
using namespace rmpcatch::flight;
using namespace rmpcatch::flight_test;

namespace {

constexpr double kG = 9.81;

// The carrier hovers at (0, 0, 10) holding its start (a pilot on the camera,
// so that the net rule applies); the target starts `above_ring_m` over the
// ring's plane, `dx` off the ring's axis, and flies straight down at `speed`.
FlightParams dropParams(double speed, double dx, sim::TargetBehaviour after, double above_ring_m = 0.6) {
  FlightParams p;
  p.duration_s = 8.0;
  p.perception.detector = PerceptionParams::Detector::kAnalytic;
  p.outcome.catch_rule = OutcomeParams::CatchRule::kNet;
  p.world.net_physics.enabled = true;
  p.target_after_capture = after;
  p.carrier_start = Vec3(0, 0, 10);
  p.target_start = FlightParams::TargetStart::kAbsolute;
  p.target_position = Vec3(dx, 0, 10 + p.world.net_physics.ring_height_m + above_ring_m);
  p.target_path.kind = sim::PathKind::kLinear;
  p.target_path.speed_mps = speed;
  p.target_path.theta_min_rad = p.target_path.theta_max_rad = M_PI;  // straight down
  p.target_path.phi_min_rad = p.target_path.phi_max_rad = 0.0;
  p.target_path.floor_clearance_m = 1.0;
  return p;
}

FlightMetrics flyDrop(const FlightParams& p, std::uint64_t seed = 1) {
  Flight f(p, std::make_unique<RecordingPilot>());
  return fly(f, seed);
}

}  // namespace

TEST(NetPhysics, OffByDefaultTheSceneHasNoTargetBodyAndKeepsItsKey) {
  const sim::WorldParams plain;
  EXPECT_FALSE(plain.net_physics.enabled);
  EXPECT_EQ(sim::sceneKey(plain).find("net_physics"), std::string::npos);
  sim::World w(plain);
  EXPECT_LT(mj_name2id(w.model(), mjOBJ_BODY, "target_body"), 0);
  EXPECT_LT(mj_name2id(w.model(), mjOBJ_BODY, "net_pocket"), 0);
  EXPECT_EQ(w.targetMass(), 0.0);
  // The visual ring as before: 0.32 m at 0.12 m.
  EXPECT_NEAR(w.net().radius_m, 0.32, 1e-3);
  EXPECT_NEAR(w.net().height_m, 0.12, 1e-9);
}

TEST(NetPhysics, TheSceneHasATargetBodyWithItsMassAndARaisedCollidingRing) {
  sim::WorldParams wp;
  wp.net_physics.enabled = true;
  wp.net_physics.target_mass_kg = 1.7;
  sim::World w(wp);
  const int tb = mj_name2id(w.model(), mjOBJ_BODY, "target_body");
  ASSERT_GE(tb, 0);
  EXPECT_DOUBLE_EQ(w.model()->body_mass[tb], 1.7);
  EXPECT_DOUBLE_EQ(w.targetMass(), 1.7);
  EXPECT_GE(mj_name2id(w.model(), mjOBJ_BODY, "net_pocket"), 0);
  EXPECT_NEAR(w.net().radius_m, 0.32, 1e-3);
  EXPECT_NEAR(w.net().height_m, 0.40, 1e-9);
  // The carrier's mass includes the pocket's.
  EXPECT_NEAR(w.vehicle().mass_kg, 1.53 + wp.net_physics.pocket_mass_kg, 1e-9);
  // Both models carry the same bodies (the render model draws the new ones).
  EXPECT_EQ(w.model()->nbody, w.renderModel()->nbody);
  const int rim = mj_name2id(w.model(), mjOBJ_GEOM, "net_rim0");
  ASSERT_GE(rim, 0);
  EXPECT_NE(w.model()->geom_contype[rim], 0);
  // Two moving bodies touch: the physics model runs dynamic collision.
  EXPECT_EQ(w.scene().listedContactPairs(), 0);
}

TEST(NetPhysics, AFreeTargetKeepsFollowingItsPathThroughItsBoundedThrust) {
  FlightParams p = dropParams(2.0, 5.0, sim::TargetBehaviour::kCut, 5.0);  // far off the net: never meets it
  p.target_path.theta_min_rad = p.target_path.theta_max_rad = M_PI / 2;  // level, along +x
  p.duration_s = 3.0;
  Flight f(p, std::make_unique<RecordingPilot>());
  f.reset(3);
  double worst = 0.0;
  while (f.step()) {
    if (f.time_s() > 1.0) worst = std::max(worst, (f.targetPosition() - f.scene().targetPosition()).norm());
    EXPECT_LE(f.world().targetThrust().norm(), p.world.net_physics.target_thrust_max_n + 1e-9);
  }
  EXPECT_LT(worst, 0.02) << "the PD keeps the body on its path";
  EXPECT_NEAR(f.targetVelocity().x(), 2.0, 0.02);
  EXPECT_FALSE(f.netCapture().entered);
}

TEST(NetPhysics, ATargetDroppedIntoTheNetAtUpTo3MpsStaysIn) {
  for (double v : {0.5, 1.5, 3.0}) {
    for (double dx : {0.0, 0.12}) {
      SCOPED_TRACE("speed " + std::to_string(v) + " m/s, off axis " + std::to_string(dx) + " m");
      const FlightParams p = dropParams(v, dx, sim::TargetBehaviour::kCut);
      const FlightMetrics m = flyDrop(p);
      ASSERT_EQ(m.outcome, Outcome::kCaught) << outcomeName(m.outcome);
      EXPECT_GE(m.net_retention_s, p.outcome.net_hold_s - 1e-9);
      EXPECT_NEAR(m.capture_relative_speed_mps, v, 0.35 * v + 0.1);
      // ∫|F| dt >= |∫F dt| = m (Δv + g T) upwards; friction and side forces add a little.
      const double T = m.sim_time_s - m.net_entry_time_s;
      const double lower = p.world.net_physics.target_mass_kg * (v + kG * T);
      EXPECT_GT(m.capture_impulse_ns, 0.9 * lower);
      EXPECT_LT(m.capture_impulse_ns, 1.6 * lower);
      EXPECT_LE(m.capture_peak_tilt_deg, 35.0);
      // The hold sags under the extra weight (the controller's integral is
      // bounded); 1.54 m at 3 m/s 0.12 m off the axis (docs/DYNAMICS.md).
      EXPECT_LE(m.capture_altitude_loss_m, v <= 2.0 ? 1.5 : 2.0);
    }
  }
}

TEST(NetPhysics, ATargetHittingTheRingsRimBouncesOut) {
  for (double v : {2.0, 3.0}) {
    SCOPED_TRACE("speed " + std::to_string(v));
    const FlightParams p = dropParams(v, 0.42, sim::TargetBehaviour::kCut);
    const FlightMetrics m = flyDrop(p);
    EXPECT_EQ(m.outcome, Outcome::kBounced) << outcomeName(m.outcome);
    EXPECT_GT(m.capture_impulse_ns, 0.0) << "it touched the rim";
  }
}

TEST(NetPhysics, TheCarriersVelocityChangeIsInTheRatioOfTheMasses) {
  for (double mass : {0.5, 1.0, 2.0}) {
    SCOPED_TRACE("target " + std::to_string(mass) + " kg");
    sim::WorldParams wp;
    wp.net_physics.enabled = true;
    wp.net_physics.target_mass_kg = mass;
    sim::World w(wp);
    const double v0 = 2.0, z0 = 10.0;
    w.reset(Vec3(0, 0, z0), 0.0, Vec3(0, 0, z0 + 0.6));
    w.setHoverThrust();  // carries the carrier and its pocket, not the target
    w.placeTargetBody(Vec3(0, 0, z0 + 0.6), Vec3(0, 0, -v0));
    w.setTargetBehaviour(sim::TargetBehaviour::kCut);
    const double mc = w.physicalMass();
    double t_contact = -1.0;
    double t_settled = -1.0;
    for (int k = 0; k < 2000 && t_settled < 0; ++k) {
      w.step();
      if (t_contact < 0 && w.targetNetContact().net) t_contact = w.time();
      const double rel = (w.targetBodyVelocity() - w.carrierState().v_world).norm();
      if (t_contact >= 0 && w.time() > t_contact + 0.05 && rel < 0.02) t_settled = w.time();
    }
    ASSERT_GE(t_contact, 0.0);
    ASSERT_GE(t_settled, 0.0);
    // Momentum: the thrust holds the carrier's weight; only the target's weight
    // acts from outside: (mc + mt) v = mt v0_down - mt g t.
    const double expected = mass * (-v0 - kG * t_settled) / (mc + mass);
    EXPECT_NEAR(w.carrierState().v_world.z(), expected, 0.05 * std::fabs(expected) + 0.01);
    // The impulsive part alone is the mass ratio: Δv = mt / (mc + mt) v0.
    const double impulsive = w.carrierState().v_world.z() + mass * kG * t_settled / (mc + mass);
    EXPECT_NEAR(impulsive / -v0, mass / (mc + mass), 0.05 * mass / (mc + mass) + 0.005);
  }
}

TEST(NetPhysics, WithTheTargetsMotorsCutTheCarrierSinksAndRecoversWithinBounds) {
  for (double mass : {0.5, 1.0}) {
    SCOPED_TRACE("target " + std::to_string(mass) + " kg");
    FlightParams p = dropParams(2.0, 0.05, sim::TargetBehaviour::kCut);
    p.world.net_physics.target_mass_kg = mass;
    p.world.net_physics.target_thrust_max_n = 3 * kG * mass;
    p.outcome.net_hold_s = 5.0;
    Flight f(p, std::make_unique<RecordingPilot>());
    MetricsObserver obs;
    f.attach(obs);
    f.reset(1);
    double z_min = 1e9;
    while (f.step()) {
      if (f.afterCapture()) z_min = std::min(z_min, f.world().carrierState().p_world.z());
    }
    const FlightMetrics m = obs.metrics();
    ASSERT_EQ(m.outcome, Outcome::kCaught) << outcomeName(m.outcome);
    const CarrierState c = f.world().carrierState();
    EXPECT_LT(c.p_world.z(), 10.0) << "the extra weight sags the hold (no integral action)";
    EXPECT_LE(m.capture_altitude_loss_m, 1.5);
    EXPECT_LE(m.capture_peak_tilt_deg, 35.0);
    EXPECT_LT(std::fabs(c.v_world.z()), 0.1) << "settled after 5 s";
    EXPECT_GT(c.p_world.z(), z_min - 1e-9);
  }
}

TEST(NetPhysics, ATargetHeavierThanTheCarriersSpareThrustSinksItToTheGround) {
  // 2 kg: carrier, pocket and target weigh 35.6 N, the six rotors give 36 N at
  // most: the carrier cannot hold the catch and comes down.
  FlightParams p = dropParams(2.0, 0.05, sim::TargetBehaviour::kCut);
  p.world.net_physics.target_mass_kg = 2.0;
  p.world.net_physics.target_thrust_max_n = 3 * kG * 2.0;
  p.outcome.net_hold_s = 30.0;
  p.duration_s = 30.0;
  const FlightMetrics m = flyDrop(p);
  EXPECT_EQ(m.outcome, Outcome::kCrashed) << outcomeName(m.outcome);
  EXPECT_GT(m.net_retention_s, 1.0) << "it came down with the target in the net";
}

TEST(NetPhysics, AFightingTargetDragsTheCarrierAndAFlyingOneKeepsItsPath) {
  // Fight: hovering, the rest of its thrust horizontal, away from the carrier's axis (+x here).
  FlightParams p = dropParams(2.0, 0.05, sim::TargetBehaviour::kFight);
  p.outcome.net_hold_s = 2.0;
  Flight f(p, std::make_unique<RecordingPilot>());
  const FlightMetrics m = fly(f, 1);
  EXPECT_TRUE(m.outcome == Outcome::kCaught || m.outcome == Outcome::kBounced) << outcomeName(m.outcome);
  EXPECT_GT(f.world().carrierState().p_world.x(), 0.05) << "pulled along +x";
  EXPECT_GT(m.capture_peak_tilt_deg, 1.0);
  EXPECT_NEAR(f.world().targetThrust().norm(), p.world.net_physics.target_thrust_max_n, 1e-6);
}

TEST(NetPhysics, TheSameSeedGivesTheSameContactsBitForBit) {
  const FlightParams p = dropParams(2.5, 0.08, sim::TargetBehaviour::kCut);
  const FlightMetrics a = flyDrop(p, 7), b = flyDrop(p, 7);
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(a.capture_impulse_ns, b.capture_impulse_ns);
  EXPECT_EQ(a.capture_peak_tilt_deg, b.capture_peak_tilt_deg);
  EXPECT_EQ(a.sim_time_s, b.sim_time_s);
}

// The far mode (docs/PERFORMANCE.md "Net physics step"): the physics model
// lists every pair but the target's with the carrier and the pocket, and runs
// dynamic collision; the two moving pairs are bounded by their bodies' reach.
TEST(NetPhysics, ThePhysicsModelListsEveryPairButTheMovingOnes) {
  sim::WorldParams wp;
  wp.net_physics.enabled = true;
  const sim::CompiledScene s(wp);
  const mjModel* m = s.physicsModel();
  EXPECT_EQ(m->opt.collision, mjCOL_DYNAMIC);
  EXPECT_GT(m->npair, 0);
  const int target = mj_name2id(m, mjOBJ_BODY, "target_body");
  const int carrier = s.ids().carrier_body, pocket = s.ids().net_pocket_body;
  ASSERT_EQ(s.movingPairs().size(), 2u);
  for (const sim::MovingPair& p : s.movingPairs()) {
    EXPECT_TRUE(p.body2 == target && (p.body1 == carrier || p.body1 == pocket)) << p.body1 << " " << p.body2;
    EXPECT_GT(p.reach_m, 0.3);  // at least the pocket's or the rotors' extent
    EXPECT_LT(p.reach_m, 2.0);
  }
  for (int k = 0; k < m->npair; ++k) {  // none of the listed pairs is the target's with the carrier
    const int b1 = m->geom_bodyid[m->pair_geom1[k]], b2 = m->geom_bodyid[m->pair_geom2[k]];
    EXPECT_FALSE((b1 == target || b2 == target) && m->body_rootid[b1 == target ? b2 : b1] == carrier) << k;
  }
  // Without net physics nothing moves against anything: the list alone, as before.
  EXPECT_TRUE(sim::CompiledScene(sim::WorldParams{}).movingPairs().empty());
}

// A target flying down at 1 m/s from 4 m above the carrier into the pocket,
// its motors cut at the net: the far mode flies the first part on the listed
// pairs only, then dynamic collision; every step's state equals, bit for bit,
// that of a world colliding dynamically throughout.
TEST(NetPhysics, TheFarModeGivesTheSameCaptureBitForBit) {
  sim::WorldParams wp;
  wp.net_physics.enabled = true;
  wp.net_physics.friction = 0.3;
  sim::WorldParams dyn = wp;
  dyn.net_far_mode = false;
  sim::World a(wp), b(dyn);
  EXPECT_TRUE(a.farModeAvailable());
  EXPECT_FALSE(b.farModeAvailable());
  const Vec3 start(0.05, 0, 14.0);
  for (sim::World* w : {&a, &b}) {
    w->reset(Vec3(0, 0, 10), 0.3, start);
    w->setHoverThrust();
  }
  int contact_steps = 0;
  for (int k = 0; k < 3000; ++k) {
    for (sim::World* w : {&a, &b}) {
      w->setTargetReference(start - Vec3(0, 0, std::min(0.002 * k, 4.0)), Vec3(0, 0, -1.0));
      if (w->targetNetContact().net) w->setTargetBehaviour(sim::TargetBehaviour::kCut);
    }
    a.step();
    b.step();
    for (int i = 0; i < a.model()->nq; ++i) ASSERT_EQ(a.data()->qpos[i], b.data()->qpos[i]) << "step " << k;
    for (int i = 0; i < a.model()->nv; ++i) ASSERT_EQ(a.data()->qvel[i], b.data()->qvel[i]) << "step " << k;
    ASSERT_EQ(a.data()->ncon, b.data()->ncon) << "step " << k;
    contact_steps += a.targetNetContact().net ? 1 : 0;
  }
  EXPECT_GT(a.farSteps(), 500) << "the first ~2 m of the descent are far";
  EXPECT_LT(a.farSteps(), 1500) << "and the capture is not";
  EXPECT_EQ(b.farSteps(), 0);
  EXPECT_GT(contact_steps, 1000) << "the target rests in the pocket";
  EXPECT_TRUE(a.targetNetContact().net);
}

// The same through a whole flight (the Flight's own reset, target placement
// and capture rules): the same metrics bit for bit.
TEST(NetPhysics, AFlightInTheFarModeEqualsOneCollidingDynamically) {
  FlightParams p = dropParams(2.0, 0.05, sim::TargetBehaviour::kCut, 3.0);
  FlightParams q = p;
  q.world.net_far_mode = false;
  const FlightMetrics a = flyDrop(p, 5), b = flyDrop(q, 5);
  ASSERT_EQ(a.outcome, Outcome::kCaught) << outcomeName(a.outcome);
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(a.sim_time_s, b.sim_time_s);
  EXPECT_EQ(a.net_entry_time_s, b.net_entry_time_s);
  EXPECT_EQ(a.capture_impulse_ns, b.capture_impulse_ns);
  EXPECT_EQ(a.capture_peak_tilt_deg, b.capture_peak_tilt_deg);
  EXPECT_EQ(a.capture_altitude_loss_m, b.capture_altitude_loss_m);
}

TEST(NetPhysics, NeedsTheNetRuleAndThrustAboveTheTargetsWeight) {
  FlightParams p = dropParams(2.0, 0.0, sim::TargetBehaviour::kCut);
  p.outcome.catch_rule = OutcomeParams::CatchRule::kBox;
  try {
    Flight f(p, std::make_unique<RecordingPilot>());
    FAIL() << "box rule with net physics accepted";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.key(), "net.physics");
  }
  p = dropParams(2.0, 0.0, sim::TargetBehaviour::kCut);
  p.world.net_physics.target_thrust_max_n = 5.0;  // 1 kg weighs 9.81 N
  try {
    Flight f(p, std::make_unique<RecordingPilot>());
    FAIL() << "thrust below the weight accepted";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.key(), "target.thrust_max_n");
  }
}

// Not a check: prints the capture metrics over drop speed, offset and mass
// (run with --gtest_also_run_disabled_tests; docs/DYNAMICS.md quotes it).
TEST(NetPhysics, DISABLED_Survey) {
  for (double mass : {0.5, 1.0, 1.5}) {
    for (double v : {1.0, 2.0, 3.0, 4.0, 6.0}) {
      for (double dx : {0.0, 0.15, 0.3, 0.42}) {
        FlightParams p = dropParams(v, dx, sim::TargetBehaviour::kCut);
        p.world.net_physics.target_mass_kg = mass;
        p.world.net_physics.target_thrust_max_n = 3 * kG * mass;
        const FlightMetrics m = flyDrop(p);
        std::printf("mass %.1f v %.1f dx %.2f: %-9s impulse %.2f N s peak %.1f N loss %.2f m tilt %.1f deg retained %.2f s\n",
                    mass, v, dx, outcomeName(m.outcome), m.capture_impulse_ns, m.capture_peak_force_n,
                    m.capture_altitude_loss_m, m.capture_peak_tilt_deg, m.net_retention_s);
      }
    }
  }
}
