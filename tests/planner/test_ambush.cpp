// The ambush law (planner/ambush.hpp): the cubic against its own integral and
// a hand-solved case, the law against the Python pilot it ports
// (examples/python/ambush_pilot.py, via a fixture written by
// scripts/ambush_parity.py), and closed loops on a point mass: a hovering
// target caught from below, a repeated lap replayed, the terminal phase's
// tracker by hand and on a lagging point mass, the end-acceleration scale.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "rmpcatch/planner/ambush.hpp"

namespace rmpcatch::planner {
namespace {

/// A target circling the origin at 7 m/s on a radius of 5 m, 8 m up (a lap
/// of 4.5 s, 9.8 m/s² towards the centre).
void circling(double t, Vec3& q, Vec3& v, Vec3& a) {
  const double w = 7.0 / 5.0, r = 5.0;
  q = Vec3(r * std::cos(w * t), r * std::sin(w * t), 8.0);
  v = Vec3(-r * w * std::sin(w * t), r * w * std::cos(w * t), 0.0);
  a = Vec3(-r * w * w * std::cos(w * t), -r * w * w * std::sin(w * t), 0.0);
}

TEST(AmbushCubic, ItsEndAccelerationsIntegrateToTheEndState) {
  const Vec3 p0(1.0, -2.0, 3.0), v0(0.5, 2.0, -1.0), p1(4.0, 1.0, 5.5), v1(-1.0, 3.0, 0.5);
  for (double T : {0.3, 1.0, 2.7}) {
    Vec3 a0, a1;
    cubicEndAccelerations(p0, v0, p1, v1, T, a0, a1);
    // The acceleration is linear in time: integrate it by hand.
    const Vec3 v = v0 + 0.5 * T * (a0 + a1);
    const Vec3 p = p0 + T * v0 + T * T * (a0 / 3.0 + a1 / 6.0);
    EXPECT_LT((v - v1).norm(), 1e-12) << T;
    EXPECT_LT((p - p1).norm(), 1e-12) << T;
  }
}

TEST(AmbushCubic, RestToRestIsSixOverTSquaredEachWay) {
  Vec3 a0, a1;
  cubicEndAccelerations(Vec3::Zero(), Vec3::Zero(), Vec3(1.0, 0.0, 0.0), Vec3::Zero(), 1.0, a0, a1);
  EXPECT_NEAR(a0.x(), 6.0, 1e-12);
  EXPECT_NEAR(a1.x(), -6.0, 1e-12);
  EXPECT_NEAR(a0.tail<2>().norm() + a1.tail<2>().norm(), 0.0, 1e-12);
}

TEST(AmbushLaw, RejectsParametersOutOfRangeNamingTheKey) {
  AmbushParams p;
  p.depth_m = -1.0;
  try {
    AmbushLaw law(p);
    FAIL() << "accepted depth_m = -1";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "pilot.ambush.depth_m: must be in [0, 50]");
  }
  p = AmbushParams{};
  p.horizon_free_s = 0.2;  // below min_s
  EXPECT_THROW(AmbushLaw{p}, std::invalid_argument);
}

std::vector<std::vector<double>> readRows(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> r;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) r.push_back(std::stod(cell));
    rows.push_back(r);
  }
  return rows;
}

TEST(AmbushLaw, GivesThePythonPilotsCommands) {
  const auto rows = readRows(std::string(RMPCATCH_SOURCE_DIR) + "/tests/planner/data/ambush_parity.csv");
  ASSERT_EQ(rows.size(), 700u);
  AmbushParams p;
  p.memory_s = 600.0;  // the Python memory keeps everything
  AmbushLaw law(p);
  law.reset();
  int strikes = 0, loiters = 0, replays = 0;
  for (const auto& r : rows) {
    ASSERT_EQ(r.size(), 21u);
    const auto v3 = [&r](int i) { return Vec3(r[i], r[i + 1], r[i + 2]); };
    const Vec3 a = law.command(r[0], v3(1), v3(4), r[7] > 0.5, v3(8), v3(11), v3(14), 0.12);
    ASSERT_LT((a - v3(17)).norm(), 1e-7 * (1.0 + a.norm())) << "t = " << r[0];
    EXPECT_NEAR(law.strikeTime(), r[20], 1e-9) << "t = " << r[0];
    strikes += law.mode() == AmbushMode::kStrike;
    loiters += law.mode() == AmbushMode::kLoiter;
    replays += law.replaying();
  }
  // The fixture exercises every branch: the loiter, the strike, the replay.
  EXPECT_GT(strikes, 50);
  EXPECT_GT(loiters, 50);
  EXPECT_GT(replays, 50);
}

/// A point mass (|a| ≤ a_max) flying the law at 50 Hz against a target.
template <class Target>
double closestCapture(AmbushLaw& law, const Target& target, Vec3 pc, double seconds, double a_max, double& rel_speed) {
  Vec3 vc = Vec3::Zero();
  const double dt = 0.02, cap_h = 0.12;
  double best = 1e9;
  law.reset();
  for (int k = 0; k * dt < seconds; ++k) {
    const double t = k * dt;
    Vec3 p, v, a;
    target(t, p, v, a);
    Vec3 cmd = law.command(t, pc, vc, true, p, v, a, cap_h);
    if (cmd.norm() > a_max) cmd *= a_max / cmd.norm();
    // Substeps of 1 ms: the capture plane is crossed between calls.
    for (int s = 0; s < 20; ++s) {
      vc += 0.001 * cmd;
      pc += 0.001 * vc;
      Vec3 pt, vt, at;
      target(t + 0.001 * (s + 1), pt, vt, at);
      const Vec3 e = pt - (pc + Vec3(0, 0, cap_h));
      if (std::fabs(e.z()) < 0.02 && e.head<2>().norm() < best) {
        best = e.head<2>().norm();
        rel_speed = (vc - vt).norm();
      }
    }
  }
  return best;
}

TEST(AmbushLaw, CatchesAHoveringTargetFromBelowRisingAtTheRiseSpeed) {
  AmbushLaw law;
  const auto hover = [](double, Vec3& p, Vec3& v, Vec3& a) {
    p = Vec3(3.0, -2.0, 10.0), v.setZero(), a.setZero();
  };
  double rel = 0.0;
  const double miss = closestCapture(law, hover, Vec3(0.0, 0.0, 4.0), 6.0, 12.0, rel);
  EXPECT_LT(miss, 0.05);
  EXPECT_NEAR(rel, law.params().rise_mps, 0.3);
  EXPECT_GE(law.strikes(), 1);
}

TEST(AmbushLaw, ReplaysARepeatedLapAndPredictsItBetterThanConstantVelocity) {
  AmbushParams p;
  AmbushLaw law(p);
  law.reset();
  const auto& lap = circling;  // a lap of 4.5 s at 7 m/s
  const Vec3 pc(0.0, 0.0, 2.0), vc = Vec3::Zero();
  double t = 0.0;
  for (; t < 8.0; t += 0.02) {
    Vec3 q, v, a;
    lap(t, q, v, a);
    law.command(t, pc, vc, true, q, v, a, 0.12);
  }
  ASSERT_TRUE(law.replaying());
  // 2 s ahead the replay is on the circle; constant velocity is metres off it.
  Vec3 q, v, a, pred, vpred;
  t -= 0.02;
  lap(t + 2.0, q, v, a);
  law.predict(2.0, pred, vpred);
  EXPECT_LT((pred - q).norm(), 0.3);
  Vec3 q0, v0, a0;
  lap(t, q0, v0, a0);
  EXPECT_GT((q0 + 2.0 * v0 - q).norm(), 5.0);
}

/// A patrol: a 6 m square at 4 m/s, 8 m up, its velocity turning 90° at every
/// corner (a lap of 6 s); the estimate's acceleration is zero along the legs.
void square(double t, Vec3& q, Vec3& v, Vec3& a) {
  const Vec3 c[4] = {Vec3(3, -3, 8), Vec3(3, 3, 8), Vec3(-3, 3, 8), Vec3(-3, -3, 8)};
  const double s = std::fmod(t, 6.0) / 1.5;
  const int i = static_cast<int>(s);
  const Vec3 &from = c[i], &to = c[(i + 1) % 4];
  q = from + (s - i) * (to - from);
  v = (to - from) / 1.5;
  a.setZero();
}

/// Flies the law against `target` from 0 to `seconds` at 50 Hz, the carrier held still; the last call's time.
double watch(AmbushLaw& law, void (*target)(double, Vec3&, Vec3&, Vec3&), double seconds) {
  double t = 0.0;
  for (int k = 0; k * 0.02 < seconds; ++k) {
    t = k * 0.02;
    Vec3 q, v, a;
    target(t, q, v, a);
    law.command(t, Vec3(0.0, 0.0, 2.0), Vec3::Zero(), true, q, v, a, 0.12);
  }
  return t;
}

TEST(AmbushLaw, OnAPatrolThatRepeatsExactlyTheReplaysSkillShortensTheBlend) {
  AmbushParams p;
  p.short_s = 3.0;
  p.short_skilled_s = 1.0;
  p.skill_lead_s = 0.5;
  p.skill_ratio = 0.5;
  AmbushLaw law(p);
  law.reset();
  watch(law, square, 4.0);  // not a lap yet: nothing replayed, nothing scored
  EXPECT_LT(law.replayError(), 0.0);
  EXPECT_DOUBLE_EQ(law.shortHorizon(), 3.0);
  // three laps and more, to 0.6 s before a corner (at 21 s)
  const double t_end = watch(law, square, 20.41);
  ASSERT_TRUE(law.replaying());
  // The replay knows the corners (cut by at most the memory's 0.1 s spacing);
  // constant acceleration (zero here) runs past them.
  EXPECT_LT(law.replayError(), 0.1);
  EXPECT_LT(law.replayError(), 0.3 * law.estimateError());
  EXPECT_DOUBLE_EQ(law.shortHorizon(), 1.0);
  // So 1 s ahead, past the corner (all estimate below 1.5 s with short_s 3),
  // the prediction is the replay's.
  Vec3 pred, vpred, q, v, a;
  law.predict(1.0, pred, vpred);
  square(t_end + 1.0, q, v, a);
  EXPECT_LT((pred - q).norm(), 0.1);
  // Off (the default), the same flight keeps short_s, and its prediction there is the estimate's.
  AmbushParams off = p;
  off.short_skilled_s = 0.0;
  AmbushLaw plain(off);
  plain.reset();
  watch(plain, square, 20.41);
  EXPECT_DOUBLE_EQ(plain.shortHorizon(), 3.0);
  EXPECT_LT(plain.replayError(), 0.0);  // nothing scored
  Vec3 q0, v0, a0, est, vest;
  square(t_end, q0, v0, a0);
  plain.predict(1.0, est, vest);
  EXPECT_LT((est - (q0 + 1.0 * v0)).norm(), 1e-9);
  EXPECT_GT((est - q).norm(), 1.0);  // it ran past the corner
}

/// A target flying straight at 6 m/s: its past never matches its present.
void straight(double t, Vec3& q, Vec3& v, Vec3& a) {
  v = Vec3(6.0, 0.0, 0.0);
  q = Vec3(6.0 * t, 0.0, 8.0);
  a.setZero();
}

TEST(AmbushLaw, WithoutAReplayTheBlendKeepsItsLongerHorizon) {
  AmbushParams p;
  p.short_s = 3.0;
  p.short_skilled_s = 1.0;
  AmbushLaw law(p);
  law.reset();
  watch(law, straight, 20.0);
  EXPECT_FALSE(law.replaying());
  EXPECT_LT(law.replayError(), 0.0);
  EXPECT_DOUBLE_EQ(law.shortHorizon(), 3.0);
  p.skill_ratio = 1.5;  // out of range: the loader's message names the key
  EXPECT_THROW(AmbushLaw bad(p), std::invalid_argument);
}

TEST(AmbushLaw, AnEndAccelerationBoundTakesOnlyStrikesThatMoveWithTheTarget) {
  // A target circling at 7 m/s (9.8 m/s² towards the centre) struck from
  // 2 m below its start, moving with it at 5 m/s: without the bound the first strike is found at once; with
  // a bound of 3 m/s² on the cubic's end acceleration against the target's,
  // the strike found is a later one, whose end acceleration is the
  // target's to within the bound.
  const auto& lap = circling;
  Vec3 q, v, a;
  lap(0.0, q, v, a);
  const Vec3 pc(4.0, 1.0, 6.0), vc(0.0, 5.0, 0.0);
  AmbushLaw free_law;
  free_law.reset();
  free_law.command(0.0, pc, vc, true, q, v, a, 0.12);
  ASSERT_EQ(free_law.mode(), AmbushMode::kStrike);
  {  // the free strike ends accelerating otherwise than the target: the bound excludes it
    Vec3 pt, vt, a0, a1, pa, va, pb, vb;
    free_law.predict(free_law.strikeTime(), pt, vt);
    cubicEndAccelerations(pc, vc, pt - Vec3(0, 0, 0.12), vt + Vec3(0, 0, 1.0), free_law.strikeTime(), a0, a1);
    free_law.predict(free_law.strikeTime() + 0.05, pa, va);
    free_law.predict(free_law.strikeTime() - 0.05, pb, vb);
    EXPECT_GT((a1 - (va - vb) / 0.1).head<2>().norm(), 3.0);
  }
  AmbushParams p;
  p.end_match_h_mps2 = 3.0;
  AmbushLaw bound(p);
  bound.reset();
  const Vec3 a_cmd = bound.command(0.0, pc, vc, true, q, v, a, 0.12);
  ASSERT_EQ(bound.mode(), AmbushMode::kStrike);
  {
    EXPECT_GT(bound.strikeTime(), free_law.strikeTime());
    // Recompute the strike's end acceleration from its T and check the bound.
    Vec3 pt, vt, a0, a1, pa, va, pb, vb;
    bound.predict(bound.strikeTime(), pt, vt);
    cubicEndAccelerations(pc, vc, pt - Vec3(0, 0, 0.12), vt + Vec3(0, 0, p.rise_mps), bound.strikeTime(), a0, a1);
    EXPECT_LT((a0 - a_cmd).norm(), 1e-9);
    bound.predict(bound.strikeTime() + 0.05, pa, va);
    bound.predict(bound.strikeTime() - 0.05, pb, vb);
    EXPECT_LE((a1 - (va - vb) / 0.1).head<2>().norm(), 3.0 + 1e-9);
  }
}

TEST(AmbushLaw, AGateOnTheTargetsAccelerationBeginsStrikesOnlyWhereItTurnsGently) {
  // The circling target (9.8 m/s² towards the centre) from the same start: the
  // free law's first strike ends where the target is predicted to accelerate
  // harder than 7 m/s²; with the gate at 7 the strike begun (if any) ends
  // where it does not, and a straight, unaccelerated target is struck exactly
  // as without the gate.
  Vec3 q, v, a;
  circling(0.0, q, v, a);
  const Vec3 pc(4.0, 1.0, 6.0), vc(0.0, 5.0, 0.0);
  const auto accelAt = [](const AmbushLaw& law, double T) {
    Vec3 pa, va, pb, vb;
    law.predict(T + 0.05, pa, va);
    law.predict(std::max(0.0, T - 0.05), pb, vb);
    return ((va - vb) / (T + 0.05 - std::max(0.0, T - 0.05))).head<2>().norm();
  };
  AmbushLaw free_law;
  free_law.reset();
  free_law.command(0.0, pc, vc, true, q, v, a, 0.12);
  ASSERT_EQ(free_law.mode(), AmbushMode::kStrike);
  EXPECT_GT(accelAt(free_law, free_law.strikeTime()), 7.0);
  AmbushParams p;
  p.strike_target_accel_max_mps2 = 7.0;
  AmbushLaw gated(p);
  gated.reset();
  gated.command(0.0, pc, vc, true, q, v, a, 0.12);
  EXPECT_NE(gated.strikeTime(), free_law.strikeTime());
  if (gated.mode() == AmbushMode::kStrike) {
    EXPECT_LE(accelAt(gated, gated.strikeTime()), 7.0 + 1e-9);
  }
  // A straight line at 3 m/s, 2 m above and 1 m beside the carrier flying with it.
  const Vec3 qs(1.0, 0.0, 8.0), vs(0.0, 3.0, 0.0), as = Vec3::Zero(), pcs(0.0, 0.0, 6.0), rest = vs;
  AmbushLaw free_s, gated_s(p);
  free_s.reset();
  gated_s.reset();
  const Vec3 a_free = free_s.command(0.0, pcs, rest, true, qs, vs, as, 0.12);
  const Vec3 a_gated = gated_s.command(0.0, pcs, rest, true, qs, vs, as, 0.12);
  ASSERT_EQ(free_s.mode(), AmbushMode::kStrike);
  EXPECT_EQ(gated_s.mode(), AmbushMode::kStrike);
  EXPECT_EQ(gated_s.strikeTime(), free_s.strikeTime());
  EXPECT_EQ((a_gated - a_free).norm(), 0.0);
}

/// Flies the law at 50 Hz on a point mass whose acceleration follows the
/// command with a first-order lag (tau_s; 0: none) against a target; stops
/// when the target's centre crosses the net's plane (0.12 m above the carrier)
/// from above. Returns whether it crossed, its miss from the axis, the
/// relative speed then, and how many calls were in the terminal phase.
struct Crossing {
  bool crossed = false;
  double miss_m = 0.0, rel_speed_mps = 0.0;
  int terminal_calls = 0;
};
template <class Target>
Crossing flyLagged(AmbushLaw& law, const Target& target, Vec3 pc, double seconds, double a_max, double tau_s) {
  Vec3 vc = Vec3::Zero(), ac = Vec3::Zero();
  const double dt = 0.02, cap_h = 0.12;
  Crossing c;
  law.reset();
  double above_prev = 1e9;
  for (int k = 0; k * dt < seconds; ++k) {
    const double t = k * dt;
    Vec3 p, v, a;
    target(t, p, v, a);
    Vec3 cmd = law.command(t, pc, vc, true, p, v, a, cap_h);
    c.terminal_calls += law.mode() == AmbushMode::kTerminal;
    if (cmd.norm() > a_max) cmd *= a_max / cmd.norm();
    for (int s = 0; s < 20; ++s) {
      if (tau_s > 0.0) ac += (0.001 / tau_s) * (cmd - ac); else ac = cmd;
      vc += 0.001 * ac;
      pc += 0.001 * vc;
      Vec3 pt, vt, at;
      target(t + 0.001 * (s + 1), pt, vt, at);
      const Vec3 e = pt - (pc + Vec3(0, 0, cap_h));
      if (above_prev >= 0.0 && e.z() < 0.0) {
        c.crossed = true;
        c.miss_m = e.head<2>().norm();
        c.rel_speed_mps = (vt - vc).norm();
        return c;
      }
      above_prev = e.z();
    }
  }
  return c;
}

TEST(AmbushLaw, TheTerminalPhaseHoldsBelowUntilAlignedThenRises) {
  // Into the terminal phase against a hovering target, then two calls by
  // hand: 0.5 m off the axis it holds terminal_hold_m below the capture
  // height, 0.1 m off it closes on the capture height rising at rise_mps.
  AmbushParams p;
  p.terminal_s = 0.4;
  AmbushLaw law(p);
  const Vec3 po(3.0, -2.0, 10.0), zero = Vec3::Zero();
  Vec3 pc(0.0, 0.0, 4.0), vc = Vec3::Zero();
  double t = 0.0;
  law.reset();
  for (; t < 6.0 && law.mode() != AmbushMode::kTerminal; t += 0.02) {
    const Vec3 a = law.command(t, pc, vc, true, po, zero, zero, 0.12);
    vc += 0.02 * a;
    pc += 0.02 * vc;
  }
  ASSERT_EQ(law.mode(), AmbushMode::kTerminal);
  const Vec3 vc1(0.3, -0.2, 0.4);
  const Vec3 off = po - Vec3(0.0, 0.0, 0.12) - Vec3(0.5, 0.0, 0.2);  // 0.5 m off the axis, 0.2 m below
  Vec3 a = law.command(t, off, vc1, true, po, zero, zero, 0.12);
  EXPECT_EQ(law.mode(), AmbushMode::kTerminal);
  // e = (0.5, 0, 0.2 - hold), e_v = -vc1.
  Vec3 want = p.terminal_kp * Vec3(0.5, 0.0, 0.2 - p.terminal_hold_m) - p.terminal_kd * vc1;
  EXPECT_LT((a - want).norm(), 1e-9);
  const Vec3 near = po - Vec3(0.0, 0.0, 0.12) - Vec3(0.1, 0.0, 0.3);
  a = law.command(t + 0.02, near, vc1, true, po, zero, zero, 0.12);
  want = p.terminal_kp * Vec3(0.1, 0.0, 0.3) + p.terminal_kd * (Vec3(0.0, 0.0, p.rise_mps) - vc1);
  EXPECT_LT((a - want).norm(), 1e-9);
  // Beyond terminal_exit_m the phase ends and the law searches again.
  law.command(t + 0.04, po - Vec3(p.terminal_exit_m + 0.5, 0.0, 3.0), zero, true, po, zero, zero, 0.12);
  EXPECT_NE(law.mode(), AmbushMode::kTerminal);
}

TEST(AmbushLaw, WithTheTerminalPhaseALaggingCarrierCatchesACirclingTargetInsideTheRing) {
  // A target circling at 5 m/s on a radius of 8 m, 6 m above the carrier's
  // start; the carrier's acceleration lags its command by 0.15 s (a
  // multicopter's attitude loop) and is at most 12 m/s². The law with the
  // recorded campaign's settings strikes, ends in the terminal phase and the
  // target crosses the net's plane inside the ring, slowly enough to hold.
  const double w = 5.0 / 8.0;
  const auto circle = [w](double t, Vec3& p, Vec3& v, Vec3& a) {
    p = Vec3(8.0 * std::cos(w * t), 8.0 * std::sin(w * t), 10.0);
    v = Vec3(-8.0 * w * std::sin(w * t), 8.0 * w * std::cos(w * t), 0.0);
    a = -w * w * Vec3(p.x(), p.y(), 0.0);
  };
  AmbushParams p;
  p.horizon_s = 4.0;
  p.horizon_free_s = 2.5;
  p.rise_mps = 1.25;
  p.end_accel_scale = 0.6;
  p.terminal_s = 0.4;
  p.terminal_align_m = 0.4;
  p.terminal_hold_m = 0.3;
  AmbushLaw law(p);
  const Crossing c = flyLagged(law, circle, Vec3(0.0, 0.0, 4.0), 20.0, 12.0, 0.15);
  ASSERT_TRUE(c.crossed);
  EXPECT_GT(c.terminal_calls, 0);
  EXPECT_LT(c.miss_m, 0.32);        // inside the net's ring
  EXPECT_LT(c.rel_speed_mps, 3.0);  // slow enough to hold
}

TEST(AmbushLaw, AnEndAccelerationScaleTakesOnlyStrikesEndingGently) {
  // The circling target of the test above: the free strike ends accelerating
  // harder than half the limits; with end_accel_scale 0.5 the strike taken is
  // a later one whose end acceleration is within half of each limit.
  const auto& lap = circling;
  Vec3 q, v, a;
  lap(0.0, q, v, a);
  const Vec3 pc(4.0, 1.0, 6.0), vc(0.0, 5.0, 0.0), below(0.0, 0.0, 0.12);
  const auto endAccel = [&](const AmbushLaw& law) {
    Vec3 pt, vt, a0, a1;
    law.predict(law.strikeTime(), pt, vt);
    cubicEndAccelerations(pc, vc, pt - below, vt + Vec3(0, 0, law.params().rise_mps), law.strikeTime(), a0, a1);
    return a1;
  };
  AmbushLaw free_law;
  free_law.reset();
  free_law.command(0.0, pc, vc, true, q, v, a, 0.12);
  ASSERT_EQ(free_law.mode(), AmbushMode::kStrike);
  const AmbushParams& d = free_law.params();
  const Vec3 a1_free = endAccel(free_law);
  EXPECT_TRUE(a1_free.head<2>().norm() > 0.5 * d.accel_h_mps2 || a1_free.z() > 0.5 * d.accel_up_mps2 ||
              a1_free.z() < -0.5 * d.accel_down_mps2);
  AmbushParams p;
  p.end_accel_scale = 0.5;
  AmbushLaw gentle(p);
  gentle.reset();
  gentle.command(0.0, pc, vc, true, q, v, a, 0.12);
  ASSERT_EQ(gentle.mode(), AmbushMode::kStrike);
  EXPECT_GT(gentle.strikeTime(), free_law.strikeTime());
  const Vec3 a1 = endAccel(gentle);
  EXPECT_LE(a1.head<2>().norm(), 0.5 * p.accel_h_mps2 + 1e-9);
  EXPECT_LE(a1.z(), 0.5 * p.accel_up_mps2 + 1e-9);
  EXPECT_GE(a1.z(), -0.5 * p.accel_down_mps2 - 1e-9);
}

TEST(AmbushLaw, BrakesWithoutATrack) {
  AmbushLaw law;
  law.reset();
  const Vec3 a = law.command(0.0, Vec3::Zero(), Vec3(1.0, -2.0, 0.5), false, Vec3::Zero(), Vec3::Zero(),
                             Vec3::Zero(), 0.12);
  EXPECT_LT((a - Vec3(-2.0, 4.0, -1.0)).norm(), 1e-12);
  EXPECT_EQ(law.mode(), AmbushMode::kNoTarget);
}

}  // namespace

TEST(AmbushLaw, PredictsFromTheTruthWhenGivenIt) {
  // The circling target's true future every 0.02 s for 10 s; the estimate
  // handed to the law is 3 m and 2 m/s off, and must not matter.
  std::vector<TargetSample> future;
  for (int k = 0; k <= 500; ++k) {
    TargetSample s;
    s.t_s = 0.02 * k;
    Vec3 a;
    circling(s.t_s, s.p_world, s.v_world, a);
    future.push_back(s);
  }
  AmbushLaw law;
  law.setTruth(&future);
  Vec3 q, v, a;
  circling(2.0, q, v, a);
  law.command(2.0, Vec3::Zero(), Vec3::Zero(), true, q + Vec3(3.0, 0.0, 0.0), v + Vec3(0.0, 2.0, 0.0), a, 0.12);
  for (double tau : {0.0, 0.01, 0.5, 1.37}) {
    Vec3 p_hat, v_hat, q_true, v_true;
    law.predict(tau, p_hat, v_hat);
    circling(2.0 + tau, q_true, v_true, a);
    // Linear between samples h = 0.02 s apart: off by at most |p''| h²/8 =
    // 4.9e-4 m and |v''| h²/8 = 6.9e-4 m/s (9.8 m/s², 13.7 m/s³).
    EXPECT_LT((p_hat - q_true).norm(), 6e-4) << tau;
    EXPECT_LT((v_hat - v_true).norm(), 8e-4) << tau;
  }
  Vec3 p_end, v_end;
  law.predict(20.0, p_end, v_end);  // beyond the future's end: its last sample, held
  EXPECT_EQ(p_end, future.back().p_world);
  EXPECT_EQ(v_end, future.back().v_world);
  AmbushParams short_truth;
  short_truth.truth_horizon_s = 0.5;  // the truth 0.5 s ahead, then constant velocity from there
  AmbushLaw law_h(short_truth);
  law_h.setTruth(&future);
  law_h.command(2.0, Vec3::Zero(), Vec3::Zero(), true, q, v, a, 0.12);
  Vec3 p_h, v_h, q_h, v_true_h;
  law_h.predict(1.37, p_h, v_h);
  circling(2.5, q_h, v_true_h, a);
  EXPECT_LT((p_h - (q_h + 0.87 * v_true_h)).norm(), 2e-3);
  EXPECT_LT((v_h - v_true_h).norm(), 8e-4);
  law.setTruth(nullptr);  // the estimate again: constant velocity from it
  law.command(2.0, Vec3::Zero(), Vec3::Zero(), true, q + Vec3(3.0, 0.0, 0.0), v, Vec3::Zero(), 0.12);
  Vec3 p_est, v_est;
  law.predict(0.0, p_est, v_est);
  EXPECT_LT((p_est - (q + Vec3(3.0, 0.0, 0.0))).norm(), 1e-12);
}

}  // namespace rmpcatch::planner
