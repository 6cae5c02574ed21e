// The six-rotor allocation: exact where the rotor limits allow, and under
// saturation the roll/pitch torque keeps its direction, yaw gives way first,
// collective thrust second; after a rotor failure, the degraded allocation.
#include <gtest/gtest.h>

#include <random>

#include "rmpcatch/control/allocation.hpp"
#include "rmpcatch/control/firefly.hpp"
#include "rmpcatch/control/tracking_controller.hpp"

namespace rmpcatch::control {
namespace {

Wrench wrench(double t, double x, double y, double z) {
  Wrench w;
  w << t, x, y, z;
  return w;
}

bool withinLimits(const RotorVector& u, double lo, double hi) {
  return (u.array() >= lo - 1e-12).all() && (u.array() <= hi + 1e-12).all();
}

// Demands feasible and not: thrust -5..45 N, roll/pitch ±3 N m (±0.3 every
// third), yaw ±0.6 N m.
Wrench randomDemand(std::mt19937_64& rng, int k) {
  std::uniform_real_distribution<double> thrust(-5.0, 45.0);
  std::uniform_real_distribution<double> torque(-3.0, 3.0);
  std::uniform_real_distribution<double> yaw(-0.6, 0.6);
  const double s = k % 3 == 0 ? 0.1 : 1.0;
  const double t = thrust(rng);
  const double x = torque(rng) * s;
  const double y = torque(rng) * s;
  return wrench(t, x, y, yaw(rng));
}

TEST(Allocation, MatrixColumnsFollowRotorGeometryAndSpin) {
  const AllocationMatrix a = allocationMatrix(fireflyVehicle());
  // Rotor 0, front-left at 30°, ccw propeller: lifts the left side (+roll), the
  // nose (-pitch about +y), and pushes the body clockwise (-yaw).
  EXPECT_NEAR(a(0, 0), 1.0, 1e-15);
  EXPECT_NEAR(a(1, 0), 0.215 * 0.5, 1e-12);
  EXPECT_NEAR(a(2, 0), -0.215 * std::sqrt(3.0) / 2.0, 1e-12);
  EXPECT_NEAR(a(3, 0), -0.016, 1e-15);
  // Rotor 1 at 90° (left, cw): +roll, no pitch, +yaw. Rotor 4 at 270° (right,
  // ccw): -roll, no pitch, -yaw.
  EXPECT_NEAR(a(1, 1), 0.215, 1e-12);
  EXPECT_NEAR(a(2, 1), 0.0, 1e-12);
  EXPECT_NEAR(a(3, 1), 0.016, 1e-15);
  EXPECT_NEAR(a(1, 4), -0.215, 1e-12);
  EXPECT_NEAR(a(2, 4), 0.0, 1e-12);
  EXPECT_NEAR(a(3, 4), -0.016, 1e-15);
  for (int i = 0; i < kRotorCount; ++i) EXPECT_DOUBLE_EQ(a(3, i), (i % 2 == 0 ? -0.016 : 0.016)) << "rotor " << i;
}

TEST(Allocation, PseudoInverseIsARightInverse) {
  const RotorAllocator alloc(fireflyVehicle());
  const Eigen::Matrix4d ident = alloc.matrix() * alloc.pseudoInverse();
  EXPECT_LT((ident - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff(), 1e-12) << ident;
}

TEST(Allocation, RoundTripWrenchToRotorsAndBackWithin1e9) {
  const RotorAllocator alloc(fireflyVehicle());
  const Wrench demands[] = {wrench(15.0, 0.0, 0.0, 0.0), wrench(15.0, 0.3, -0.2, 0.05),
                            wrench(22.0, -0.5, 0.4, -0.1), wrench(5.0, 0.1, 0.1, 0.02)};
  for (const Wrench& d : demands) {
    const AllocationResult r = alloc.allocate(d);
    EXPECT_FALSE(r.saturated()) << "demand " << d.transpose() << " rotors " << r.thrust_n.transpose();
    EXPECT_LT((alloc.wrench(r.thrust_n) - d).cwiseAbs().maxCoeff(), 1e-9)
        << "demand " << d.transpose() << " achieved " << alloc.wrench(r.thrust_n).transpose();
    EXPECT_LT((r.wrench - d).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(Allocation, HoverWrenchLoadsEveryRotorEqually) {
  const VehicleParams v = fireflyVehicle();
  const RotorAllocator alloc(v);
  const double weight_n = v.mass_kg * v.gravity_mps2;
  const AllocationResult r = alloc.allocate(wrench(weight_n, 0, 0, 0));
  for (int i = 0; i < kRotorCount; ++i) EXPECT_NEAR(r.thrust_n(i), weight_n / 6.0, 1e-12) << "rotor " << i;
}

TEST(Allocation, SaturationKeepsRollPitchTorqueDirectionAndRotorLimits) {
  const RotorAllocator alloc(fireflyVehicle());
  const Wrench demand = wrench(20.0, 4.0, -3.0, 0.5);  // far beyond what six 6 N rotors give
  const AllocationResult r = alloc.allocate(demand);
  EXPECT_TRUE(withinLimits(r.thrust_n, 0.0, 6.0)) << r.thrust_n.transpose();
  const Eigen::Vector2d want = demand.segment<2>(1);
  const Eigen::Vector2d got = r.wrench.segment<2>(1);
  const double cross = want.x() * got.y() - want.y() * got.x();
  EXPECT_LT(std::abs(cross) / (want.norm() * got.norm()), 1e-9)
      << "roll/pitch torque demanded " << want.transpose() << " achieved " << got.transpose();
  EXPECT_GT(want.dot(got), 0.0);
  EXPECT_LT(r.roll_pitch_scale, 1.0);
  EXPECT_NEAR(r.roll_pitch_scale, got.norm() / want.norm(), 1e-9);
  EXPECT_LT(r.yaw_scale, 1.0);
  EXPECT_GE(r.wrench(3) * demand(3), 0.0) << "yaw torque never reverses";
  EXPECT_TRUE(r.saturated());
}

TEST(Allocation, YawGivesWayBeforeCollectiveThrust) {
  const RotorAllocator alloc(fireflyVehicle());
  const Wrench demand = wrench(33.0, 0.0, 0.0, 0.5);  // rotors at 5.5 N, yaw needs ±5 N
  const AllocationResult r = alloc.allocate(demand);
  EXPECT_TRUE(withinLimits(r.thrust_n, 0.0, 6.0)) << r.thrust_n.transpose();
  EXPECT_NEAR(r.wrench(0), 33.0, 1e-9) << "collective thrust must be kept";
  EXPECT_GT(r.yaw_scale, 0.0);
  EXPECT_LT(r.yaw_scale, 1.0);
  EXPECT_NEAR(r.wrench(3), r.yaw_scale * 0.5, 1e-9);
  EXPECT_GT(r.wrench(3), 0.0) << "yaw torque keeps its sign";
  EXPECT_FALSE(r.collective_shifted);
}

TEST(Allocation, CollectiveShiftsUpToKeepRollTorqueAtLowThrust) {
  const RotorAllocator alloc(fireflyVehicle());
  const Wrench demand = wrench(1.0, 0.8, 0.0, 0.0);  // 0.8 N m of roll needs more than 1 N in total
  const AllocationResult r = alloc.allocate(demand);
  EXPECT_TRUE(withinLimits(r.thrust_n, 0.0, 6.0)) << r.thrust_n.transpose();
  EXPECT_NEAR(r.wrench(1), 0.8, 1e-9) << "roll torque must be kept whole";
  EXPECT_GT(r.wrench(0), 1.0) << "collective thrust shifted up";
  EXPECT_TRUE(r.collective_shifted);
  EXPECT_DOUBLE_EQ(r.roll_pitch_scale, 1.0);
}

TEST(Allocation, CollectiveShiftsDownToKeepPitchTorqueAtHighThrust) {
  const RotorAllocator alloc(fireflyVehicle());
  const Wrench demand = wrench(35.0, 0.0, -1.0, 0.0);
  const AllocationResult r = alloc.allocate(demand);
  EXPECT_TRUE(withinLimits(r.thrust_n, 0.0, 6.0)) << r.thrust_n.transpose();
  EXPECT_NEAR(r.wrench(2), -1.0, 1e-9);
  EXPECT_LT(r.wrench(0), 35.0);
  EXPECT_TRUE(r.collective_shifted);
}

// Collective raise forbidden (the interceptor's allocation): the same 0.8 N m
// of roll at 1 N of collective. By hand: roll torque comes from the rotors at
// ±30°, ±90°, ±150° with arms 0.215 m: τx = 0.215 Σ sin(θ_i) f_i. Around a
// collective C each rotor carries C/6; the roll direction of the pseudo-
// inverse moves rotor i by τ sin(θ_i) / (0.215 · Σ sin²) = τ sin(θ_i) / 0.645,
// so the rotors at ±90° move by ±τ / 0.645 and the one at -90° reaches 0 N at
// τ = 0.645 · C/6 = 0.1075 N m for C = 1 N.
TEST(Allocation, CollectiveRaiseForbiddenKeepsTheCollectiveAndScalesRollTorqueByHand) {
  RotorAllocator alloc(fireflyVehicle());
  alloc.setCollectiveRaise(false);
  EXPECT_FALSE(alloc.collectiveRaiseAllowed());
  const AllocationResult r = alloc.allocate(wrench(1.0, 0.8, 0.0, 0.0));
  EXPECT_TRUE(withinLimits(r.thrust_n, 0.0, 6.0)) << r.thrust_n.transpose();
  EXPECT_NEAR(r.wrench(0), 1.0, 1e-12) << "collective stays at the demand";
  EXPECT_NEAR(r.wrench(1), 0.645 / 6.0, 1e-9) << "roll torque scaled to what 1 N allows";
  EXPECT_NEAR(r.roll_pitch_scale, 0.645 / 6.0 / 0.8, 1e-9);
  EXPECT_NEAR(r.wrench(2), 0.0, 1e-12);
  EXPECT_FALSE(r.collective_shifted);
  EXPECT_TRUE(r.saturated());
  EXPECT_NEAR(r.thrust_n.minCoeff(), 0.0, 1e-12) << "the low side at its minimum";
}

TEST(Allocation, CollectiveRaiseForbiddenStillShiftsDownAndChangesNothingThatFits) {
  RotorAllocator allow(fireflyVehicle());
  RotorAllocator forbid(fireflyVehicle());
  forbid.setCollectiveRaise(false);
  // High thrust: the collective still gives way downwards, exactly as before.
  const Wrench high = wrench(35.0, 0.0, -1.0, 0.0);
  EXPECT_EQ(forbid.allocate(high).thrust_n, allow.allocate(high).thrust_n);
  // Demands that fit, and a negative collective demand (clamped to the rotors'
  // range without torque, then the torque that fits there): the raise only
  // changes demands below the interval the roll/pitch torque needs.
  std::mt19937_64 rng(777);
  int held = 0;
  for (int k = 0; k < 2000; ++k) {
    const Wrench d = randomDemand(rng, k);
    const AllocationResult a = allow.allocate(d);
    const AllocationResult f = forbid.allocate(d);
    ASSERT_TRUE(withinLimits(f.thrust_n, 0.0, 6.0)) << d.transpose();
    ASSERT_LT((f.wrench.segment<2>(1) - d.segment<2>(1) * f.roll_pitch_scale).norm(), 1e-9) << "direction kept";
    ASSERT_NEAR(f.wrench(3), f.yaw_scale * d(3), 1e-9);
    if (a.wrench(0) <= std::max(d(0), 0.0) + 1e-9) {
      ASSERT_EQ(f.thrust_n, a.thrust_n) << "no raise needed: same allocation, bit for bit; demand " << d.transpose();
    } else {
      ++held;
      // Never above the demand (or above zero for a negative one), never more torque.
      ASSERT_LE(f.wrench(0), std::max(d(0), 0.0) + 1e-9) << d.transpose();
      ASSERT_LE(f.roll_pitch_scale, a.roll_pitch_scale + 1e-12) << d.transpose();
    }
  }
  EXPECT_GT(held, 100) << "the sample should include demands the raise would lift";
}

TEST(Allocation, CollectiveRaiseForbiddenIsContinuousAtTheEdgeOfTheRaise) {
  // Just below the collective the roll torque needs (1 N m of roll needs
  // 6 · 1/0.645 = 9.30 N), the held allocation meets the raised one.
  RotorAllocator allow(fireflyVehicle());
  RotorAllocator forbid(fireflyVehicle());
  forbid.setCollectiveRaise(false);
  const double c_edge = 6.0 * 1.0 / 0.645;
  const AllocationResult at = allow.allocate(wrench(c_edge, 1.0, 0.0, 0.0));
  const AllocationResult below = forbid.allocate(wrench(c_edge - 1e-7, 1.0, 0.0, 0.0));
  EXPECT_LT((at.thrust_n - below.thrust_n).cwiseAbs().maxCoeff(), 1e-6)
      << at.thrust_n.transpose() << " vs " << below.thrust_n.transpose();
  EXPECT_NEAR(allow.allocate(wrench(c_edge - 0.5, 1.0, 0.0, 0.0)).wrench(0), c_edge, 1e-9) << "allow: raised to the edge";
  EXPECT_NEAR(forbid.allocate(wrench(c_edge - 0.5, 1.0, 0.0, 0.0)).wrench(1), (c_edge - 0.5) * 0.645 / 6.0, 1e-9);
}

TEST(Allocation, ControllerTakesTheCollectiveRaiseFromItsParams) {
  ControllerParams p;
  EXPECT_EQ(p.collective_raise, ControllerParams::CollectiveRaise::kAuto);
  EXPECT_TRUE(TrackingController(p, fireflyVehicle()).allocator().collectiveRaiseAllowed()) << "auto on its own: allow";
  p.collective_raise = ControllerParams::CollectiveRaise::kForbid;
  TrackingController c(p, fireflyVehicle());
  EXPECT_FALSE(c.allocator().collectiveRaiseAllowed());
  c.setCollectiveRaise(true);
  EXPECT_TRUE(c.allocator().collectiveRaiseAllowed());
}

// Property over many random demands, feasible and not.
TEST(Allocation, RandomDemandsStayInLimitsKeepDirectionAndAreExactWhenFeasible) {
  const RotorAllocator alloc(fireflyVehicle());
  std::mt19937_64 rng(12345);
  int feasible = 0;
  for (int k = 0; k < 2000; ++k) {
    const Wrench d = randomDemand(rng, k);
    const AllocationResult r = alloc.allocate(d);
    ASSERT_TRUE(withinLimits(r.thrust_n, 0.0, 6.0)) << "demand " << d.transpose() << " rotors " << r.thrust_n.transpose();
    const Eigen::Vector2d rp = d.segment<2>(1) * r.roll_pitch_scale;
    ASSERT_LT((r.wrench.segment<2>(1) - rp).norm(), 1e-9)
        << "demand " << d.transpose() << " achieved " << r.wrench.transpose();
    ASSERT_NEAR(r.wrench(3), r.yaw_scale * d(3), 1e-9);
    // Exact whenever the demand fits, and so does its part without yaw.
    const RotorVector u = alloc.allocateUnconstrained(d);
    const RotorVector u_no_yaw = alloc.allocateUnconstrained(wrench(d(0), d(1), d(2), 0.0));
    if (withinLimits(u, 0.0, 6.0) && withinLimits(u_no_yaw, 0.0, 6.0)) {
      ++feasible;
      ASSERT_FALSE(r.saturated()) << "demand " << d.transpose();
      ASSERT_LT((r.thrust_n - u).cwiseAbs().maxCoeff(), 1e-12);
    }
  }
  EXPECT_GT(feasible, 100) << "the sample should include feasible demands";
}

TEST(Allocation, RejectsAVehicleWithoutSixRotors) {
  VehicleParams v = fireflyVehicle();
  v.rotors.pop_back();
  EXPECT_THROW(RotorAllocator{v}, std::invalid_argument);
}

// --- After a rotor failure (issue 10 item 6): with a rotor lost the hexacopter
// still hovers exactly, gives up yaw torque of one sign, and the nominal
// allocation comes back bit for bit when every rotor is whole again.

RotorVector lost(int rotor, double efficiency = 0.0) {
  RotorVector e = RotorVector::Ones();
  e(rotor) = efficiency;
  return e;
}

double weight() {
  const VehicleParams v = fireflyVehicle();
  return v.mass_kg * v.gravity_mps2;
}

TEST(RotorFailureAllocation, OneRotorOutHoversExactlyWithZeroYawResidual) {
  // Five rotors, four equations: the hover solution is forced to leave the
  // opposite rotor at zero (its yaw moment would have nothing to cancel it),
  // the other four at m g / 4.
  for (int k = 0; k < kRotorCount; ++k) {
    RotorAllocator alloc(fireflyVehicle());
    alloc.setRotorEfficiency(lost(k));
    const Wrench hover = wrench(weight(), 0, 0, 0);
    const AllocationResult r = alloc.allocate(hover);
    EXPECT_LT((r.wrench - hover).cwiseAbs().maxCoeff(), 1e-9)
        << "rotor " << k << " lost: achieved " << r.wrench.transpose() << " rotors " << r.thrust_n.transpose();
    EXPECT_EQ(r.thrust_n(k), 0.0) << "rotor " << k;
    EXPECT_NEAR(r.thrust_n((k + 3) % kRotorCount), 0.0, 1e-9) << "opposite of rotor " << k;
    for (int i = 0; i < kRotorCount; ++i) {
      if (i == k || i == (k + 3) % kRotorCount) continue;
      EXPECT_NEAR(r.thrust_n(i), weight() / 4.0, 1e-9) << "rotor " << i << " with rotor " << k << " lost";
    }
    EXPECT_DOUBLE_EQ(r.roll_pitch_scale, 1.0);
    EXPECT_FALSE(r.collective_shifted);
    EXPECT_FALSE(r.saturated()) << "yaw is best effort after a failure";
  }
}

TEST(RotorFailureAllocation, OneRotorOutMakesYawTorqueOfOneSignOnly) {
  // Rotor 0 (spin -1) lost: only its opposite, rotor 3 (spin +1), can still
  // unbalance the yaw moments around hover, so +yaw is reachable and -yaw is not.
  RotorAllocator alloc(fireflyVehicle());
  alloc.setRotorEfficiency(lost(0));
  const AllocationResult plus = alloc.allocate(wrench(weight(), 0.05, -0.03, 0.02));
  EXPECT_LT((plus.wrench - wrench(weight(), 0.05, -0.03, 0.02)).cwiseAbs().maxCoeff(), 1e-9)
      << plus.wrench.transpose();
  // (With roll/pitch torque demanded as well, even zero yaw can be out of
  // reach: rotor 3 would have to go negative; the allocation stops it at 0.)
  const AllocationResult minus = alloc.allocate(wrench(weight(), 0.0, 0.0, -0.02));
  EXPECT_LT((minus.wrench.head<3>() - Eigen::Vector3d(weight(), 0.0, 0.0)).cwiseAbs().maxCoeff(), 1e-9)
      << "thrust and roll/pitch stay exact: " << minus.wrench.transpose();
  EXPECT_NEAR(minus.wrench(3), 0.0, 1e-9) << "the nearest reachable yaw torque is zero";
  EXPECT_LT(minus.yaw_scale, 1.0) << "only part of the yaw correction fits";
  EXPECT_TRUE(minus.yaw_best_effort);
}

TEST(RotorFailureAllocation, EveryRotorStaysWithinItsOwnLimitUnderRandomDemands) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> thrust(2.0, 30.0), torque(-1.0, 1.0), yaw(-0.2, 0.2);
  for (int k = 0; k < kRotorCount; ++k) {
    for (double e : {0.0, 0.5}) {
      RotorAllocator alloc(fireflyVehicle());
      alloc.setRotorEfficiency(lost(k, e));
      for (int n = 0; n < 200; ++n) {
        const AllocationResult r = alloc.allocate(wrench(thrust(rng), torque(rng), torque(rng), yaw(rng)));
        for (int i = 0; i < kRotorCount; ++i) {
          const double hi = (i == k ? e : 1.0) * 6.0;
          ASSERT_GE(r.thrust_n(i), 0.0) << "rotor " << i;
          ASSERT_LE(r.thrust_n(i), hi + 1e-12) << "rotor " << i << " (rotor " << k << " at " << e << ")";
        }
      }
    }
  }
}

TEST(RotorFailureAllocation, HalfEfficiencyRotorHoversExactlyWithinItsHalfLimit) {
  RotorAllocator alloc(fireflyVehicle());
  alloc.setRotorEfficiency(lost(2, 0.5));
  const Wrench hover = wrench(weight(), 0.02, 0.01, 0.0);
  const AllocationResult r = alloc.allocate(hover);
  EXPECT_LT((r.wrench - hover).cwiseAbs().maxCoeff(), 1e-9) << r.wrench.transpose();
  EXPECT_LE(r.thrust_n(2), 3.0);
  // Collective with yaw left free loads all six alike: the half rotor caps it at 6 x 3 N.
  EXPECT_NEAR(alloc.collectiveCapacity(), 18.0, 1e-9);
}

TEST(RotorFailureAllocation, CollectiveCapacityOfFiveRotorsIsSetByTheMostLoadedRotor) {
  // Yaw free, zero roll/pitch: the minimum-norm split of unit collective over
  // rotors 1..5 (rotor 0 lost) is (5/18, 1/6, 1/9, 1/6, 5/18), so rotors 1 and
  // 5 reach 6 N at 6 / (5/18) = 21.6 N.
  RotorAllocator alloc(fireflyVehicle());
  alloc.setRotorEfficiency(lost(0));
  const RotorVector t = alloc.activeInverse().col(0);
  EXPECT_NEAR(t(0), 0.0, 1e-15);
  EXPECT_NEAR(t(1), 5.0 / 18.0, 1e-12);
  EXPECT_NEAR(t(2), 1.0 / 6.0, 1e-12);
  EXPECT_NEAR(t(3), 1.0 / 9.0, 1e-12);
  EXPECT_NEAR(t(4), 1.0 / 6.0, 1e-12);
  EXPECT_NEAR(t(5), 5.0 / 18.0, 1e-12);
  EXPECT_NEAR(alloc.collectiveCapacity(), 21.6, 1e-9);
}

TEST(RotorFailureAllocation, AllRotorsWholeAgainGivesTheNominalAllocationBitForBit) {
  const RotorAllocator nominal(fireflyVehicle());
  RotorAllocator restored(fireflyVehicle());
  restored.setRotorEfficiency(lost(4));
  restored.setRotorEfficiency(RotorVector::Ones());
  EXPECT_FALSE(restored.degraded());
  EXPECT_EQ(restored.collectiveCapacity(), 36.0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> thrust(0.0, 40.0), torque(-2.0, 2.0);
  for (int n = 0; n < 500; ++n) {
    const Wrench d = wrench(thrust(rng), torque(rng), torque(rng), 0.2 * torque(rng));
    const AllocationResult a = nominal.allocate(d), b = restored.allocate(d);
    for (int i = 0; i < kRotorCount; ++i) ASSERT_EQ(a.thrust_n(i), b.thrust_n(i)) << "demand " << d.transpose();
    ASSERT_EQ(a.yaw_scale, b.yaw_scale);
    ASSERT_EQ(a.roll_pitch_scale, b.roll_pitch_scale);
  }
}

TEST(RotorFailureAllocation, RejectsEfficiencyOutsideTheUnitIntervalAndUnflyableRotorSets) {
  RotorAllocator alloc(fireflyVehicle());
  EXPECT_THROW(alloc.setRotorEfficiency(lost(1, 1.5)), std::invalid_argument);
  EXPECT_THROW(alloc.setRotorEfficiency(lost(1, -0.1)), std::invalid_argument);
  // Rotors 0, 1, 2 lost: the rest sit on one side of the centre of mass and
  // cannot hold the roll torque at zero with positive thrusts.
  RotorVector e = RotorVector::Ones();
  e.head<3>().setZero();
  EXPECT_THROW(alloc.setRotorEfficiency(e), std::invalid_argument);
  EXPECT_FALSE(alloc.degraded()) << "a rejected set leaves the allocator as it was";
}

TEST(RotorFailureAllocation, ControllerLowersItsCollectiveLimitToWhatFiveRotorsLift) {
  TrackingController ctrl(ControllerParams{}, fireflyVehicle());
  EXPECT_DOUBLE_EQ(ctrl.thrustLimits().collective_max_n, 0.9 * 36.0);
  ctrl.setRotorEfficiency(lost(0));
  EXPECT_NEAR(ctrl.thrustLimits().collective_max_n, 0.9 * 21.6, 1e-9);
  ctrl.setRotorEfficiency(RotorVector::Ones());
  EXPECT_EQ(ctrl.thrustLimits().collective_max_n, 0.9 * 36.0);
}

}  // namespace
}  // namespace rmpcatch::control
