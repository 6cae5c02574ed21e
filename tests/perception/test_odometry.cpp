#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rmpcatch/perception/odometry.hpp"

using namespace rmpcatch;
using namespace rmpcatch::perception;

namespace {
OdometryNoiseParams whiteOnly() {
  OdometryNoiseParams p;
  p.enabled = true;
  p.position_walk_m_per_sqrt_s = p.velocity_walk_mps_per_sqrt_s = 0.0;
  p.attitude_walk_rad_per_sqrt_s = p.rate_walk_radps_per_sqrt_s = 0.0;
  return p;
}
CarrierState someState() {
  CarrierState s;
  s.p_world = Vec3(1, 2, 10);
  s.v_world = Vec3(0.5, -1, 0.2);
  s.q_world_body = Quat(Eigen::AngleAxisd(0.3, Vec3(0.2, 0.1, 1).normalized()));
  s.omega_body = Vec3(0.1, -0.2, 0.05);
  return s;
}
}  // namespace

TEST(Odometry, OffIsTheTruth) {
  OdometryNoise n(OdometryNoiseParams{}, 3);
  const CarrierState s = someState();
  const CarrierState m = n.measure(s, 0.002);
  EXPECT_EQ(m.p_world, s.p_world);
  EXPECT_EQ(m.v_world, s.v_world);
  EXPECT_EQ(m.q_world_body.coeffs(), s.q_world_body.coeffs());
  EXPECT_EQ(m.omega_body, s.omega_body);
}

TEST(Odometry, WhiteNoiseHasItsStdOnEveryAxis) {
  const OdometryNoiseParams p = whiteOnly();
  OdometryNoise n(p, 5);
  const CarrierState s = someState();
  const int N = 40000;
  Vec3 sp = Vec3::Zero(), sv = Vec3::Zero(), sa = Vec3::Zero(), sw = Vec3::Zero();
  for (int i = 0; i < N; ++i) {
    const CarrierState m = n.measure(s, 0.002);
    sp += (m.p_world - s.p_world).cwiseAbs2();
    sv += (m.v_world - s.v_world).cwiseAbs2();
    const Eigen::AngleAxisd d(s.q_world_body.conjugate() * m.q_world_body);  // body-frame error
    sa += (d.angle() * d.axis()).cwiseAbs2();
    sw += (m.omega_body - s.omega_body).cwiseAbs2();
  }
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(std::sqrt(sp[k] / N), p.position_std_m, 0.03 * p.position_std_m);
    EXPECT_NEAR(std::sqrt(sv[k] / N), p.velocity_std_mps, 0.03 * p.velocity_std_mps);
    EXPECT_NEAR(std::sqrt(sa[k] / N), p.attitude_std_rad, 0.03 * p.attitude_std_rad);
    EXPECT_NEAR(std::sqrt(sw[k] / N), p.rate_std_radps, 0.03 * p.rate_std_radps);
  }
}

TEST(Odometry, BiasWalksAsSqrtTime) {
  // Over many seeds, the position bias after T seconds has std walk * sqrt(T) per axis.
  OdometryNoiseParams p;
  p.enabled = true;
  const double T = 4.0, dt = 0.002;
  double sq = 0;
  const int seeds = 200;
  for (int seed = 0; seed < seeds; ++seed) {
    OdometryNoise n(p, static_cast<std::uint64_t>(seed));
    for (int i = 0; i < static_cast<int>(T / dt); ++i) n.measure(CarrierState{}, dt);
    sq += n.positionBias().squaredNorm() / 3.0;
  }
  EXPECT_NEAR(std::sqrt(sq / seeds), p.position_walk_m_per_sqrt_s * std::sqrt(T), 0.06 * p.position_walk_m_per_sqrt_s * 2);
}

TEST(Odometry, SameSeedSameNoise) {
  OdometryNoiseParams p;
  p.enabled = true;
  OdometryNoise a(p, 9), b(p, 9), c(p, 10);
  const CarrierState s = someState();
  const CarrierState ma = a.measure(s, 0.002), mb = b.measure(s, 0.002), mc = c.measure(s, 0.002);
  EXPECT_EQ(ma.p_world, mb.p_world);
  EXPECT_NE(ma.p_world, mc.p_world);
}

TEST(Dropouts, RateAndBurstLength) {
  for (double burst : {1.5, 4.0}) {
    Dropouts d({0.3, burst}, 2);
    const int N = 200000;
    int lost = 0, runs = 0;
    bool prev = false;
    for (int i = 0; i < N; ++i) {
      const bool x = d.drop();
      lost += x;
      if (x && !prev) ++runs;
      prev = x;
    }
    EXPECT_NEAR(static_cast<double>(lost) / N, 0.3, 0.01) << "burst " << burst;
    EXPECT_NEAR(static_cast<double>(lost) / runs, burst, 0.05 * burst) << "burst " << burst;
  }
}

TEST(Dropouts, ZeroRateNeverDrops) {
  Dropouts d({0.0, 1.0}, 2);
  for (int i = 0; i < 1000; ++i) EXPECT_FALSE(d.drop());
}
