// The degraded allocation (issue 10 item 6): with a rotor lost the hexacopter
// still hovers exactly, gives up yaw torque of one sign, and the nominal
// allocation comes back bit for bit when every rotor is whole again.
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
