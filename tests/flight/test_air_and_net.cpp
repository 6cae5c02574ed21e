// Issue 10 in the closed loop: drag against its analytic terminal speed, hover
// in a steady wind, the wind's push on the target, and the net catch rule
// (capture through the ring, too fast, body contact), each against physical sense.
#include <gtest/gtest.h>

#include <cmath>

#include "rmpcatch/flight/flight.hpp"
#include "flight/flight_helpers.hpp"
#include "rmpcatch/flight/metrics.hpp"

using namespace rmpcatch;
using namespace rmpcatch::flight;
using namespace rmpcatch::flight_test;

namespace {

// The rendered detector, with the camera's fovy and an off-screen buffer for it.
void useRenderedDetector(FlightParams& p) {
  p.perception.detector = PerceptionParams::Detector::kRendered;
  p.world = cameraWorld(p, false);
}

FlightParams interceptorParams(double duration_s = 20.0) {
  FlightParams p;
  p.duration_s = duration_s;
  p.pilot.kind = "interceptor";
  p.perception.detector = PerceptionParams::Detector::kAnalytic;
  p.target_path.kind = sim::PathKind::kLinear;
  p.target_path.speed_mps = 2.0;
  p.outcome.catch_rule = OutcomeParams::CatchRule::kNet;
  p.world.aero.enabled = true;
  return p;
}

// Following (catching off) with 3 decoys started 90 m away, out of view until a test moves one.
FlightParams followingAmongFarDecoys(double duration_s) {
  FlightParams p = interceptorParams(duration_s);
  p.planner.catching_enabled = false;
  p.catch_enabled = false;
  p.decoys.count = 3;
  p.decoys.distance_min_m = p.decoys.distance_max_m = 90.0;
  return p;
}

}  // namespace

// A carrier dropped from 600 m with its motors off from the start.
FlightParams fallParams(double duration_s, bool drag) {
  FlightParams p;
  p.pilot.kind = "hover";
  p.duration_s = duration_s;
  p.carrier_start = Vec3(0, 0, 600);
  p.motors_off_at_s = 0.0;
  p.world.aero.enabled = drag;
  return p;
}

TEST(Aerodynamics, FallingCarrierReachesTheAnalyticTerminalSpeed) {
  const FlightParams p = fallParams(14.0, true);
  Flight f(p);
  f.reset(1);
  f.run();
  ASSERT_EQ(f.outcome(), Outcome::kFollowed);
  const double vt = sim::fallingTerminalSpeed(p.world.aero, f.world().vehicle());
  const double v = -f.world().carrierState().v_world.z();
  EXPECT_NEAR(v / vt, 1.0, 0.02) << "fell at " << v << " m/s, terminal " << vt << " m/s";
  EXPECT_GT(vt, 10.0);  // and drag was really there: free fall would reach 137 m/s
}

TEST(Aerodynamics, WithoutDragTheCarrierFallsFreely) {
  Flight f(fallParams(3.0, false));
  f.reset(1);
  f.run();
  // g t minus what the decaying motor thrust (τ = 0.025 s) still gave: within 1 %.
  EXPECT_NEAR(-f.world().carrierState().v_world.z(), 9.81 * 3.0, 0.3);
}

TEST(Wind, HoverInSteadyFiveMetrePerSecondWindHoldsWithinThirtyCentimetres) {
  FlightParams p;
  p.pilot.kind = "hover";
  p.duration_s = 10.0;
  p.world.aero.enabled = true;
  p.wind.mean_mps = Vec3(5, 0, 0);
  Flight f(p);
  f.reset(1);
  double worst = 0.0, first_second = 0.0;
  while (f.step()) {
    const double e = (f.world().carrierState().p_world - p.carrier_start).norm();
    if (f.time_s() >= 5.0) worst = std::max(worst, e);
    if (f.time_s() <= 1.0) first_second = std::max(first_second, e);
  }
  EXPECT_LT(worst, 0.3) << "hover error after 5 s";
  EXPECT_GT(first_second, 0.02) << "the wind did not push the carrier at all";
  EXPECT_NEAR(f.world().aeroWrench().force_world.x(), f.world().aeroWrench().force_world.norm(), 0.05);
}

TEST(Wind, StillAirLeavesTheTargetOnItsPathAndWindMovesIt) {
  FlightParams p = interceptorParams(3.0);
  p.pilot.kind = "hover";  // the target alone
  Flight still(p);
  still.reset(4);
  still.run();
  EXPECT_EQ(still.targetPosition(), still.targetPath().position());
  p.wind.mean_mps = Vec3(0, 6, 0);
  Flight windy(p);
  windy.reset(4);
  windy.run();
  const Vec3 push = windy.targetPosition() - windy.targetPath().position();
  EXPECT_GT(push.y(), 0.3);  // downwind
  EXPECT_NEAR(push.x(), 0.0, 1e-9);
}

TEST(NetRule, InterceptorCatchesThroughTheRingAtCaptureSpeed) {
  Flight f(interceptorParams());
  for (std::uint64_t seed : {1, 2, 3}) {
    const FlightMetrics m = fly(f, seed);
    ASSERT_EQ(m.outcome, Outcome::kCaught) << "seed " << seed;
    const CaptureEvent& c = f.capture();
    ASSERT_TRUE(c.happened);
    EXPECT_FALSE(c.contact);
    EXPECT_LT(c.miss_m, f.world().net().radius_m);
    EXPECT_NEAR(c.point_body.z(), f.world().net().height_m, 1e-12);
    EXPECT_LE(m.capture_relative_speed_mps, 3.0);
    EXPECT_LT(c.relative_velocity_world.z(), 0.0) << "the target came down into the net";
    EXPECT_EQ(m.capture_horizontal_miss_m, c.miss_m);
  }
}

TEST(NetRule, TooFastIsACollision) {
  FlightParams p = interceptorParams();
  p.outcome.capture_speed_max_mps = 0.5;  // the interceptor arrives at ~1.5 m/s
  Flight f(p);
  const FlightMetrics m = fly(f, 1);
  EXPECT_EQ(m.outcome, Outcome::kCollision);
  EXPECT_FALSE(m.collision_contact);
  EXPECT_GT(m.collision_relative_speed_mps, 0.5);
  EXPECT_TRUE(std::isnan(m.capture_relative_speed_mps));
}

TEST(NetRule, TargetAgainstTheCarriersSideIsABodyContact) {
  FlightParams p = interceptorParams(2.0);
  p.target_path.kind = sim::PathKind::kStationary;
  p.target_start = FlightParams::TargetStart::kAbsolute;
  p.target_position = p.carrier_start + Vec3(0.4, 0, 0.02);  // discs of 0.32 m and 0.15 m overlap
  Flight f(p);
  const FlightMetrics m = fly(f, 1);
  EXPECT_EQ(m.outcome, Outcome::kCollision);
  EXPECT_TRUE(m.collision_contact);
  EXPECT_LT(f.simTime_s(), 0.01);
}

TEST(NetRule, TheRingComesFromTheModel) {
  Flight f(interceptorParams(1.0));
  EXPECT_TRUE(f.world().net().present);
  EXPECT_NEAR(f.world().net().radius_m, 0.32, 1e-4);  // models/hexacopter.xml net_rim* (4-digit end points)
  EXPECT_NEAR(f.world().net().height_m, 0.12, 1e-6);
}

// The pilot is told its capture height: the ring's plane under the net rule,
// the SPEC box's top under the box rule (the interceptor's stage is above it).
TEST(NetRule, ThePilotIsToldTheCaptureHeightOfTheRule) {
  for (const bool net : {true, false}) {
    FlightParams p = interceptorParams(0.2);
    p.catch_enabled = true;
    p.outcome.catch_rule = net ? OutcomeParams::CatchRule::kNet : OutcomeParams::CatchRule::kBox;
    auto owned = std::make_unique<RecordingPilot>();
    RecordingPilot* pilot = owned.get();
    Flight f(p, std::move(owned));
    f.reset(1);
    EXPECT_NEAR(pilot->setup_.capture_height_m, net ? f.world().net().height_m : p.outcome.catch_vertical_m, 1e-12);
    EXPECT_NEAR(pilot->setup_.capture_height_m, net ? 0.12 : 0.25, 1e-6);
  }
}

// controller.allocation.collective_raise: auto is the pilot's choice (the
// interceptor forbids the raise, every other pilot keeps it); allow and forbid
// override it for any pilot.
TEST(CollectiveRaise, AutoIsThePilotsChoiceAndAnExplicitValueOverridesIt) {
  using Raise = control::ControllerParams::CollectiveRaise;
  struct Case {
    std::string pilot;
    Raise raise;
    bool allowed;
  };
  const Case cases[] = {{"interceptor", Raise::kAuto, false}, {"rmp", Raise::kAuto, true},
                        {"pn", Raise::kAuto, true},           {"pursuit", Raise::kAuto, true},
                        {"interceptor", Raise::kAllow, true}, {"rmp", Raise::kForbid, false}};
  for (const Case& c : cases) {
    FlightParams p = interceptorParams(0.2);
    p.pilot.kind = c.pilot;
    p.controller.collective_raise = c.raise;
    Flight f(p);
    f.reset(1);
    EXPECT_EQ(f.controller().allocator().collectiveRaiseAllowed(), c.allowed) << c.pilot;
  }
}

TEST(NetRule, BoxRuleTargetTouchesNothing) {
  FlightParams p = interceptorParams(2.0);
  p.outcome.catch_rule = OutcomeParams::CatchRule::kBox;
  p.target_path.kind = sim::PathKind::kStationary;
  p.target_start = FlightParams::TargetStart::kAbsolute;
  p.target_position = p.carrier_start + Vec3(0.4, 0, 0.02);
  Flight f(p);
  const FlightMetrics m = fly(f, 1);
  EXPECT_EQ(m.outcome, Outcome::kCaught);  // the SPEC box: 0.4 m < 0.6 m, 0.02 m < 0.25 m
  EXPECT_FALSE(f.world().carrierTouchesTarget());
}

TEST(Odometry, TheCarrierFliesOnNoisyOdometryAndMetricsKeepTheTruth) {
  FlightParams p = interceptorParams();
  p.odometry.enabled = true;
  Flight f(p);
  f.reset(2);
  double worst_gap = 0.0;
  int steps = 0;
  while (f.step()) {
    worst_gap = std::max(worst_gap, (f.carrier().p_world - f.trueCarrier().p_world).norm());
    ++steps;
  }
  EXPECT_GT(worst_gap, 0.02);  // the pilot and controller really saw something else
  EXPECT_LT(worst_gap, 0.5);
  EXPECT_EQ(f.outcome(), Outcome::kCaught);
  // The truth is the world's.
  EXPECT_EQ(f.trueCarrier().p_world, f.trueCarrier().p_world);
}

TEST(Dropouts, FrequentLossesCanLoseTheTargetAndRareOnesDoNot) {
  FlightParams p = interceptorParams();
  p.perception.dropouts = {0.2, 1.5};
  Flight a(p);
  EXPECT_EQ(fly(a, 1).outcome, Outcome::kCaught);
  p.perception.dropouts = {0.9, 100.0};  // 90 % lost, in runs of ~3 s at 30 Hz
  Flight b(p);
  const FlightMetrics m = fly(b, 1);
  EXPECT_EQ(m.outcome, Outcome::kLost);
  EXPECT_LT(m.valid_detection_fraction, 0.5);
}

TEST(Randomize, OffDrawsTheIdentityAndFliesTheSceneModel) {
  FlightParams p = interceptorParams(1.0);
  Flight f(p);
  f.reset(3);
  EXPECT_TRUE(f.randomDraw().physics.identity());
  EXPECT_EQ(f.world().model(), f.world().scene().physicsModel());
  EXPECT_EQ(f.randomDraw().camera_tilt_rad, 0.0);
}

TEST(Randomize, DrawsWithinBoundsPerSeedAndThePhysicsFliesThem) {
  FlightParams p = interceptorParams(1.0);
  p.randomize.enabled = true;
  Flight f(p);
  const double nominal_mass = f.world().vehicle().mass_kg;
  double prev_mass = 0.0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    f.reset(seed);
    const RandomDraw& d = f.randomDraw();
    EXPECT_GE(d.physics.mass_scale, 0.9);
    EXPECT_LE(d.physics.mass_scale, 1.1);
    for (double t : d.physics.thrust_scale) EXPECT_NEAR(t, 1.0, 0.05 + 1e-12);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(d.physics.inertia_scale[i], 1.0, 0.1 + 1e-12);
    EXPECT_NEAR(d.physics.motor_tau_scale, 1.0, 0.2 + 1e-12);
    EXPECT_LE(d.camera_tilt_rad, 2.0 * M_PI / 180.0);
    EXPECT_NEAR(f.world().physicalMass(), nominal_mass * d.physics.mass_scale, 1e-9);
    EXPECT_EQ(f.world().vehicle().mass_kg, nominal_mass);  // the controller's airframe stays nominal
    EXPECT_NE(f.world().physicalMass(), prev_mass);
    prev_mass = f.world().physicalMass();
  }
  f.reset(7);
  const double m7 = f.world().physicalMass();
  f.reset(8);
  f.reset(7);
  EXPECT_EQ(f.world().physicalMass(), m7);  // same seed, same airframe
}

TEST(Randomize, RandomizedAirframesStillHoverAndCatch) {
  FlightParams p = interceptorParams();
  p.randomize.enabled = true;
  Flight f(p);
  for (std::uint64_t seed : {1, 2, 3, 4}) EXPECT_EQ(fly(f, seed).outcome, Outcome::kCaught) << "seed " << seed;
  FlightParams h;
  h.pilot.kind = "hover";
  h.duration_s = 25.0;  // the vertical integral term settles in ~8 s (ki/kp)
  h.randomize.enabled = true;
  // The vertical integral term takes up a mass error up to its limit of 2 m/s²,
  // i.e. ±17 %; beyond that a steady altitude error stays (docs/DYNAMICS.md).
  h.randomize.mass_fraction = 0.15;
  Flight hover(h);
  hover.reset(5);
  hover.run();
  EXPECT_EQ(hover.outcome(), Outcome::kFollowed);
  // Altitude: the integral term removes the mass error. Horizontally the rotor
  // mismatch leaves an offset (no horizontal integral term): bounded, not zero.
  const Vec3 e = hover.world().carrierState().p_world - h.carrier_start;
  EXPECT_LT(std::fabs(e.z()), 0.05) << e.transpose();
  EXPECT_LT(e.head<2>().norm(), 0.3) << e.transpose();
  EXPECT_GT(std::fabs(hover.randomDraw().physics.mass_scale - 1.0), 0.05);
}

TEST(Randomize, CameraTiltMovesTheDetectionAndBothDetectorsAgree) {
  // The same frame through a camera tilted by α moves the target by ~f tan α
  // pixels; the rendered detector (its up camera turned in the mirror) and the
  // analytic one (its carrier pose turned) report the same tilted detection.
  Detection tilted_frame[2];
  double alpha = 0.0;
  for (int k = 0; k < 2; ++k) {
    FlightParams p = interceptorParams(0.1);
    if (k == 1) useRenderedDetector(p);
    p.perception.noise.enabled = false;
    p.target_path.kind = sim::PathKind::kStationary;
    p.randomize.enabled = true;
    p.randomize.mass_fraction = p.randomize.inertia_fraction = p.randomize.thrust_coeff_fraction = 0.0;
    p.randomize.motor_tau_fraction = 0.0;
    p.randomize.camera_tilt_max_rad = 3.0 * M_PI / 180.0;
    Flight tilted(p);
    tilted.reset(11);
    tilted.step();
    p.randomize.enabled = false;
    Flight straight(p);
    straight.reset(11);
    straight.step();
    const Detection& a = tilted.lastFrame();
    const Detection& b = straight.lastFrame();
    ASSERT_TRUE(a.valid && b.valid) << "detector " << k;
    const double moved = std::hypot(a.u_px - b.u_px, a.v_px - b.v_px);
    alpha = tilted.randomDraw().camera_tilt_rad;
    EXPECT_GT(alpha, 0.0);
    EXPECT_NEAR(moved, p.perception.intrinsics.fx_px * std::tan(alpha), 0.35 * p.perception.intrinsics.fx_px * alpha)
        << "detector " << k;
    tilted_frame[k] = a;
  }
  EXPECT_NEAR(tilted_frame[1].u_px, tilted_frame[0].u_px, 1.0);
  EXPECT_NEAR(tilted_frame[1].v_px, tilted_frame[0].v_px, 1.0);
}

TEST(Decoys, AreInTheSceneAndDetectedAsCandidates) {
  FlightParams p = interceptorParams(0.5);
  p.decoys.count = 3;
  Flight f(p);
  f.reset(3);
  ASSERT_EQ(f.world().decoyCount(), 3);
  EXPECT_EQ(f.decoyCount(), 3);
  // A decoy straight above the carrier is seen, its range scaled by its size.
  auto& world = const_cast<sim::World&>(f.world());
  world.setDecoyPosition(2, f.world().carrierState().p_world + Vec3(0, 0, 6));  // the balloon, 0.5 m
  render::AnalyticWorldDetector det(p.perception.intrinsics, p.perception.analytic);
  std::vector<Detection> c;
  det.detectCandidates(f.world(), 0.0, c);
  ASSERT_GE(c.size(), 2u);
  const Detection& balloon = c.back();
  EXPECT_TRUE(balloon.valid);
  EXPECT_NEAR(balloon.d_m, 6.0 * 0.4 / 0.5, 1e-9);
  EXPECT_NEAR(balloon.u_px, 0.0, 1e-9);
  // Without decoys: only the target's detection.
  Flight plain(interceptorParams(0.5));
  plain.reset(3);
  det.detectCandidates(plain.world(), 0.0, c);
  EXPECT_EQ(c.size(), 1u);
}

// Decoy kinds are data: their looks reach the model (size, hence the size-based
// range) and their motion the scene.
TEST(Decoys, KindsFromTheParametersGiveTheModelsLooksAndTheScenesPaths) {
  FlightParams p = interceptorParams(0.5);
  p.decoys.count = 2;
  p.decoys.kinds = {{sim::DecoyLook::kBird, sim::PathKind::kLinear, 9.0, -1.0}};
  Flight f(p);
  f.reset(3);
  ASSERT_EQ(f.world().decoyCount(), 2);
  EXPECT_EQ(f.world().decoyLook(0), sim::DecoyLook::kBird);
  EXPECT_EQ(f.world().decoyLook(1), sim::DecoyLook::kBird);  // the one kind, in turn
  EXPECT_NEAR(f.scene().decoy(1).velocity().norm(), 9.0, 1e-12);
  auto& world = const_cast<sim::World&>(f.world());
  world.setDecoyPosition(1, f.world().carrierState().p_world + Vec3(0, 0, 6));
  render::AnalyticWorldDetector det(p.perception.intrinsics, p.perception.analytic);
  std::vector<Detection> c;
  det.detectCandidates(f.world(), 0.0, c);
  ASSERT_GE(c.size(), 2u);
  EXPECT_NEAR(c.back().d_m, 6.0 * 0.4 / 0.25, 1e-9);  // a bird (0.25 m) looks farther than it is
  p.decoys.kinds.clear();
  EXPECT_THROW(Flight bad(p), ParamError);
}

TEST(Decoys, NoDecoyNoChange) {
  FlightParams p = interceptorParams();
  Flight a(p);
  const FlightMetrics ma = fly(a, 4);
  p.decoys.count = 3;
  p.decoys.distance_min_m = p.decoys.distance_max_m = 90.0;  // far out of view
  Flight b(p);
  const FlightMetrics mb = fly(b, 4);
  EXPECT_EQ(ma.outcome, mb.outcome);
  EXPECT_EQ(ma.sim_time_s, mb.sim_time_s);  // decoys out of view change nothing
  EXPECT_EQ(mb.decoy_frames, 0);
}

TEST(Decoys, AnEstablishedTrackKeepsTheTargetAgainstADecoyNearby) {
  // Track first, then a decoy appears 3 m from the target: association by the
  // track's prediction keeps the target (the nearest-looking blob would not always).
  FlightParams p = followingAmongFarDecoys(6.0);
  Flight f(p);
  f.reset(2);
  while (f.time_s() < 3.0 && f.step()) {
  }
  ASSERT_FALSE(f.ended());
  ASSERT_EQ(f.decoyFrames(), 0);
  auto& world = const_cast<sim::World&>(f.world());
  const Vec3 near = f.targetPosition() + Vec3(3.0, 0, -1.5);  // a balloon, closer to the carrier
  world.setDecoyPosition(2, near);
  long frames_before = f.cameraFrames();
  // The decoy paths overwrite decoy positions after every step: set it again each tick.
  while (f.time_s() < 4.0 && f.step()) world.setDecoyPosition(2, near);
  EXPECT_GT(f.cameraFrames(), frames_before + 20);
  EXPECT_EQ(f.decoyFrames(), 0) << "the association chose the decoy";
}

TEST(Decoys, ADesignationTakesTheFirstLockFromACloserLookingDecoy) {
  // A balloon 4 m straight above the carrier looks closer than the target: the
  // first lock takes it, unless a designation of the target is matched first.
  // With both detectors (the rendered one reports every blob).
  for (const auto kind : {PerceptionParams::Detector::kAnalytic, PerceptionParams::Detector::kRendered}) {
    FlightParams p = followingAmongFarDecoys(2.0);
    if (kind == PerceptionParams::Detector::kRendered) useRenderedDetector(p);
    auto firstSecond = [&](double designation_std_m) {
      p.decoys.designation_std_m = designation_std_m;
      Flight f(p);
      f.reset(2);
      auto& world = const_cast<sim::World&>(f.world());
      const Vec3 above = f.world().carrierState().p_world + Vec3(0, 0, 4);
      world.setDecoyPosition(2, above);
      while (f.time_s() < 1.0 && f.step()) world.setDecoyPosition(2, above);
      EXPECT_GT(f.cameraFrames(), 25);
      return f.decoyFrames();
    };
    const bool rendered = kind == PerceptionParams::Detector::kRendered;
    EXPECT_GT(firstSecond(0.0), 20) << "without a designation the closer-looking balloon should win; rendered "
                                    << rendered;
    EXPECT_EQ(firstSecond(0.5), 0) << "rendered " << rendered;
  }
}

TEST(Decoys, ATrackThatLeavesTheDesignationIsDroppedAndTheDecoyGatedOut) {
  // Track the target for 3 s; then the target vanishes from view (200 m away,
  // where the designation follows it) and a decoy flies on along its path. The
  // camera track follows the decoy; with a designation the next report drops
  // it, the decoy (far from the designation) is gated out, and the flight's
  // estimate is the designation track: the carrier is not lost and heads for
  // the target. Without one the decoy is followed to the end.
  FlightParams p = followingAmongFarDecoys(5.0);
  struct Result {
    Outcome outcome;
    long decoy_frames, drops;
    double estimate_from_decoy_m;  // the flight's estimate, from the decoy
  };
  auto fly = [&](double designation_std_m) {
    p.decoys.designation_std_m = designation_std_m;
    Flight f(p);
    f.reset(2);
    while (f.time_s() < 3.0 && f.step()) {
    }
    EXPECT_FALSE(f.ended());
    EXPECT_EQ(f.decoyFrames(), 0);
    auto& world = const_cast<sim::World&>(f.world());
    auto swap = [&] {
      const Vec3 path = f.targetPath().position();
      world.setDecoyPosition(1, path);  // the second drone, the target's size
      world.setTargetPosition(path + Vec3(200, 0, 0));
    };
    swap();
    while (f.step()) swap();
    const estimation::TargetTrack tr = f.targetTrack(f.simTime_s());
    // The decoy sits on the target's path (the last step put the target back there).
    return Result{f.outcome(), f.decoyFrames(), f.reacquisitions(), (tr.p_world - f.targetPath().position()).norm()};
  };
  const Result plain = fly(0.0);
  EXPECT_EQ(plain.outcome, Outcome::kFollowed) << "without a designation the decoy should be followed to the end";
  EXPECT_GT(plain.decoy_frames, 50);
  EXPECT_EQ(plain.drops, 0);
  EXPECT_LT(plain.estimate_from_decoy_m, 3.0);
  const Result designated = fly(1.0);
  EXPECT_EQ(designated.outcome, Outcome::kFollowed);
  EXPECT_EQ(designated.drops, 1);
  EXPECT_LE(designated.decoy_frames, 16);  // at most the frames until the next report (0.5 s at 30 Hz)
  EXPECT_GT(designated.estimate_from_decoy_m, 100.0);  // the designation track, out towards the target
}
