// Each policy's sign and magnitude at hand-checked points (thesis §3.3).
#include <gtest/gtest.h>

#include <cmath>

#include "rmpcatch/rmp/policies.hpp"
#include "rmpcatch/rmp/task_maps.hpp"

namespace rmpcatch::rmp {
namespace {

TEST(DistancePolicy, CarrierBelowAndBehindTargetAt10mAcceleratesTowardItAtAboutFmax) {
  // Target 10 m away: 6 m behind along −x... i.e. carrier at origin, target at
  // (6, 0, 8). d_goal 0 (catch): s(−10)·8 ≈ −8 in d, pulled back = toward the target.
  DistancePolicy pol;
  pol.d_goal_m = 0.0;
  pol.a_d = 4.0;
  const DistanceMap map{Vec3(6.0, 0.0, 8.0)};
  const TaskPoint<1> t = map.at(Vec3::Zero());
  ASSERT_DOUBLE_EQ(t.x(0), 10.0);
  const Rmp<1> r = pol.evaluate(t.x(0), (t.J * Vec3::Zero())(0));
  EXPECT_NEAR(r.f(0), -8.0, 0.01) << r.f(0);
  EXPECT_EQ(r.A(0, 0), 4.0);
  const Vec3 a = pulledAcceleration<1, 3>(r, t.J);
  EXPECT_NEAR(a.norm(), 8.0, 0.01) << a.transpose();
  EXPECT_NEAR(a.normalized().dot(Vec3(0.6, 0.0, 0.8)), 1.0, 1e-12) << a.transpose();
}

TEST(DistancePolicy, FollowGoalPushesAwayWhenTooCloseAndPullsWhenTooFar) {
  DistancePolicy pol;  // d_goal 5 m
  // 3 m: error +2 → s(2) = 2/h(2), h(2) = 2 + 0.5 ln(1 + e^-2).
  const double h2 = 2.0 + 0.5 * std::log(1.0 + std::exp(-2.0));
  EXPECT_NEAR(pol.evaluate(3.0, 0.0).f(0), 8.0 * 2.0 / h2, 1e-12);
  EXPECT_NEAR(pol.evaluate(7.0, 0.0).f(0), -8.0 * 2.0 / h2, 1e-12);
  EXPECT_NEAR(pol.evaluate(5.0, 0.0).f(0), 0.0, 1e-15);
}

TEST(DistancePolicy, DamperOpposesTheRateOfDistance) {
  DistancePolicy pol;
  pol.beta_d = 5.0;
  EXPECT_NEAR(pol.evaluate(5.0, 1.0).f(0), -5.0, 1e-12);
  EXPECT_NEAR(pol.evaluate(5.0, -2.0).f(0), 10.0, 1e-12);
  pol.beta_d = 0.0;
  EXPECT_EQ(pol.evaluate(5.0, -2.0).f(0), 0.0);
}

TEST(ImagePolicy, TargetAlongBodyXAcceleratesTheCarrierTowardItByAboutSFmax) {
  // ψ = 0, target 5 m up and offset along +x so that u = 640 px.
  const double dz = 5.0;
  const double fx = 1140.0;
  const ImageMap map = ImageMap::make(Vec3(640.0 * dz / fx, 0.0, dz), 0.0, fx, fx, 0.1);
  const TaskPoint<2> t = map.at(Vec3::Zero());
  ASSERT_NEAR(t.x(0), 640.0, 1e-9);
  ImagePolicy pol;
  const Rmp<2> r = pol.evaluate(t.x, Eigen::Vector2d::Zero(), map.height(Vec3::Zero()));
  const double s = 640.0 / (640.0 + 640.0 * 0.05 * std::log(1.0 + std::exp(-2.0 * 0.05)));
  EXPECT_NEAR(r.f(0), -s * 8.0 * fx / dz, 1e-9) << r.f.transpose();
  EXPECT_NEAR(r.f(1), 0.0, 1e-12);
  // Metric eq. 3.17: (Δz/f)² a_set.
  EXPECT_NEAR(r.A(0, 0), std::pow(dz / fx, 2), 1e-18);
  EXPECT_EQ(r.A(0, 1), 0.0);
  // Pulled back with the catch z scale 0: pure +x, magnitude s·f_max ≤ f_max.
  const Vec3 a = pulledAcceleration<2, 3>(r, scaleZColumn(t.J, 0.0));
  EXPECT_NEAR(a.x(), s * 8.0, 1e-9) << a.transpose();
  EXPECT_NEAR(a.y(), 0.0, 1e-12);
  EXPECT_NEAR(a.z(), 0.0, 1e-12);
}

TEST(ImagePolicy, LargerZColumnScaleTradesHorizontalForDownwardAcceleration) {
  const ImageMap map = ImageMap::make(Vec3(2.0, 0.0, 5.0), 0.0, 1140.0, 1140.0, 0.1);
  const TaskPoint<2> t = map.at(Vec3::Zero());
  ImagePolicy pol;
  const Rmp<2> r = pol.evaluate(t.x, Eigen::Vector2d::Zero(), 5.0);
  const Vec3 a0 = pulledAcceleration<2, 3>(r, scaleZColumn(t.J, 0.0));
  const Vec3 a2 = pulledAcceleration<2, 3>(r, scaleZColumn(t.J, 2.0));
  EXPECT_EQ(a0.z(), 0.0);
  // Flying down moves the target toward the image centre (u shrinks as Δz grows).
  EXPECT_LT(a2.z(), 0.0) << a2.transpose();
  EXPECT_LT(a2.x(), a0.x());
  EXPECT_GT(a2.x(), 0.0);
}

TEST(ImagePolicy, DamperOpposesImageVelocity) {
  ImagePolicy pol;
  pol.beta_uv = 2.9;
  const Rmp<2> r = pol.evaluate(Eigen::Vector2d::Zero(), Eigen::Vector2d(100.0, -50.0), 5.0);
  EXPECT_NEAR(r.f(0), -290.0, 1e-9);
  EXPECT_NEAR(r.f(1), 145.0, 1e-9);
}

TEST(ImagePolicy, WeightIsMeanOfTheMetricAsSet) {
  ImagePolicy pol;
  pol.a_u_set = 5.0;
  pol.a_v_set = 3.0;
  EXPECT_EQ(pol.weight(), 4.0);
}

TEST(GroundPolicy, RepelsAsAlphaOverDistanceMinusDamping) {
  GroundPolicy pol;  // α 3, β 0.5, f_max 8
  EXPECT_NEAR(pol.evaluate(1.0, 0.0).f(0), 3.0, 1e-15);
  EXPECT_NEAR(pol.evaluate(2.0, -2.0).f(0), 1.5 + 1.0, 1e-15);
  EXPECT_NEAR(pol.evaluate(5.0, 10.0).f(0), 0.6 - 5.0, 1e-15);  // capped above only
}

TEST(GroundPolicy, IsCappedAtFmaxNearAndBelowTheGround) {
  GroundPolicy pol;
  EXPECT_EQ(pol.evaluate(0.1, 0.0).f(0), 8.0);
  EXPECT_EQ(pol.evaluate(0.0, 0.0).f(0), 8.0);
  EXPECT_EQ(pol.evaluate(-3.0, 0.0).f(0), 8.0);  // below ground: still up, not down
  EXPECT_EQ(pol.evaluate(3.0, -100.0).f(0), 8.0);
  EXPECT_TRUE(std::isfinite(pol.evaluate(0.0, -1e300).f(0)));
}

}  // namespace
}  // namespace rmpcatch::rmp
