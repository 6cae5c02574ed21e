// Every task-map Jacobian against central finite differences of its own map.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rmpcatch/rmp/task_maps.hpp"

namespace rmpcatch::rmp {
namespace {

constexpr int kStates = 2000;

template <int M, class Map>
Jac<M, 3> finiteDifferenceJacobian(const Map& map, const Vec3& p, double h) {
  Jac<M, 3> J;
  for (int k = 0; k < 3; ++k) {
    Vec3 dp = Vec3::Zero();
    dp(k) = h;
    J.col(k) = (map.at(p + dp).x - map.at(p - dp).x) / (2.0 * h);
  }
  return J;
}

template <int M>
double relativeError(const Jac<M, 3>& J, const Jac<M, 3>& J_fd) {
  return (J - J_fd).norm() / std::fmax(J.norm(), 1e-300);
}

TEST(DistanceMap, JacobianMatchesCentralDifferencesOverRandomStates) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> pos(-20.0, 20.0);
  double worst = 0.0;
  for (int i = 0; i < kStates; ++i) {
    DistanceMap map{Vec3(pos(rng), pos(rng), pos(rng))};
    Vec3 p(pos(rng), pos(rng), pos(rng));
    if ((p - map.p_target_world).norm() < 0.2) continue;
    const double err = relativeError<1>(map.at(p).J, finiteDifferenceJacobian<1>(map, p, 1e-5));
    worst = std::fmax(worst, err);
    ASSERT_LT(err, 1e-6) << "state " << i << " p=" << p.transpose()
                         << " target=" << map.p_target_world.transpose();
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(DistanceMap, ValueIsEuclideanDistanceAndJacobianPointsAwayFromTarget) {
  DistanceMap map{Vec3(1.0, 2.0, 3.0)};
  const TaskPoint<1> t = map.at(Vec3(4.0, 6.0, 3.0));
  EXPECT_DOUBLE_EQ(t.x(0), 5.0);
  EXPECT_NEAR(t.J(0), 0.6, 1e-15);
  EXPECT_NEAR(t.J(1), 0.8, 1e-15);
  EXPECT_NEAR(t.J(2), 0.0, 1e-15);
}

TEST(DistanceMap, AtTheTargetJacobianIsZeroNotNaN) {
  DistanceMap map{Vec3(1.0, 2.0, 3.0)};
  const TaskPoint<1> t = map.at(Vec3(1.0, 2.0, 3.0));
  EXPECT_EQ(t.x(0), 0.0);
  EXPECT_TRUE(t.J.isZero(0.0)) << t.J;
}

TEST(ImageMap, JacobianMatchesCentralDifferencesWithYawOverRandomStates) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> pos(-15.0, 15.0);
  std::uniform_real_distribution<double> height(0.5, 20.0);
  std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
  std::uniform_real_distribution<double> focal(500.0, 2000.0);
  double worst = 0.0;
  for (int i = 0; i < kStates; ++i) {
    const Vec3 p(pos(rng), pos(rng), pos(rng));
    const Vec3 target(pos(rng), pos(rng), p.z() + height(rng));
    const ImageMap map = ImageMap::make(target, yaw(rng), focal(rng), focal(rng), 0.1);
    const double h = 1e-6 * (target - p).norm();
    const double err = relativeError<2>(map.at(p).J, finiteDifferenceJacobian<2>(map, p, h));
    worst = std::fmax(worst, err);
    ASSERT_LT(err, 1e-6) << "state " << i << " p=" << p.transpose() << " target="
                         << target.transpose() << " J=\n"
                         << map.at(p).J << "\nJ_fd=\n"
                         << finiteDifferenceJacobian<2>(map, p, h);
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(ImageMap, ProjectionFollowsSpecA12) {
  // ψ = 90°: body x = world y, body y = world −x. Target 2 m above, 1 m along
  // world +y (= body +x) and 0.5 m along world +x (= body −y).
  const ImageMap map = ImageMap::make(Vec3(0.5, 1.0, 2.0), M_PI / 2.0, 1000.0, 800.0, 0.1);
  const TaskPoint<2> t = map.at(Vec3::Zero());
  EXPECT_NEAR(t.x(0), 1000.0 * 1.0 / 2.0, 1e-9);
  EXPECT_NEAR(t.x(1), 800.0 * -0.5 / 2.0, 1e-9);
}

TEST(ImageMap, VRowZEntryHasTheSignOfA12NotEq310) {
  // u = fx b_x/Δz, v = fy b_y/Δz ⇒ ∂v/∂z = v/Δz: moving the carrier up (Δz
  // shrinks) pushes v away from the centre. Eq. 3.10 has −v/Δz here.
  const ImageMap map = ImageMap::make(Vec3(0.0, 1.0, 4.0), 0.0, 1000.0, 1000.0, 0.1);
  const TaskPoint<2> t = map.at(Vec3::Zero());
  ASSERT_GT(t.x(1), 0.0);
  EXPECT_NEAR(t.J(1, 2), t.x(1) / 4.0, 1e-12) << "v=" << t.x(1) << " J=\n" << t.J;
}

TEST(ImageMap, BelowMinimumHeightUsesClampedDepthAndItsOwnJacobian) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> pos(-10.0, 10.0);
  std::uniform_real_distribution<double> below(-10.0, 0.05);  // Δz < min height 0.1
  std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 p(pos(rng), pos(rng), pos(rng));
    const Vec3 target(pos(rng), pos(rng), p.z() + below(rng));
    const ImageMap map = ImageMap::make(target, yaw(rng), 1140.0, 1140.0, 0.1);
    ASSERT_FALSE(map.inFront(p));
    const TaskPoint<2> t = map.at(p);
    ASSERT_TRUE(t.x.allFinite() && t.J.allFinite());
    EXPECT_EQ(t.J(0, 2), 0.0);
    EXPECT_EQ(t.J(1, 2), 0.0);
    EXPECT_DOUBLE_EQ(map.height(p), 0.1);
    const Jac<2, 3> J_fd = finiteDifferenceJacobian<2>(map, p, 1e-3);  // z steps stay below the clamp
    ASSERT_LT(relativeError<2>(t.J, J_fd), 1e-6) << "state " << i << "\nJ=\n" << t.J << "\nJ_fd=\n" << J_fd;
  }
}

TEST(ImageMap, ScaleZColumnOnlyTouchesTheZColumn) {
  Jac<2, 3> J;
  J << 1, 2, 3, 4, 5, 6;
  const Jac<2, 3> Js = scaleZColumn(J, 0.5);
  EXPECT_EQ(Js(0, 0), 1.0);
  EXPECT_EQ(Js(1, 1), 5.0);
  EXPECT_EQ(Js(0, 2), 1.5);
  EXPECT_EQ(Js(1, 2), 3.0);
}

TEST(GroundMap, JacobianMatchesCentralDifferencesAndIsUnitZ) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> pos(-50.0, 50.0);
  for (int i = 0; i < 1000; ++i) {
    GroundMap map{pos(rng)};
    const Vec3 p(pos(rng), pos(rng), pos(rng));
    const TaskPoint<1> t = map.at(p);
    ASSERT_DOUBLE_EQ(t.x(0), p.z() - map.z_ground_m);
    ASSERT_LT(relativeError<1>(t.J, finiteDifferenceJacobian<1>(map, p, 1e-4)), 1e-6);
    ASSERT_EQ(t.J, (Jac<1, 3>() << 0, 0, 1).finished());
  }
}

}  // namespace
}  // namespace rmpcatch::rmp
