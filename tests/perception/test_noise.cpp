#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rmpcatch/perception/analytic_detector.hpp"
#include "rmpcatch/perception/noise.hpp"

using namespace rmpcatch;
using namespace rmpcatch::perception;

namespace {

struct Stats {
  double mean = 0, std = 0;
};
Stats stats(const std::vector<double>& x) {
  Stats s;
  for (double v : x) s.mean += v;
  s.mean /= static_cast<double>(x.size());
  for (double v : x) s.std += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(s.std / static_cast<double>(x.size() - 1));
  return s;
}

// A long run at 30 Hz of a still target at camera-frame p: 200 000 frames
// (≈ 1.8 h, ≈ 6 700 correlation times), so the sample std is within ~1 %.
struct Series {
  std::vector<double> u, v, d;
};
Series longRun(const Vec3& p_cam, std::uint64_t seed, int frames = 200000) {
  const CameraModel cam(CameraIntrinsics{});
  GaussMarkovNoise noise(NoiseParams{}, cam, seed);
  const Eigen::Vector2d uv = cam.project(p_cam);
  Series r;
  for (int k = 0; k < frames; ++k) {
    const Detection raw{k / 30.0, uv.x(), uv.y(), p_cam.norm(), true};
    const Detection n = noise.apply(raw);
    r.u.push_back(n.u_px);
    r.v.push_back(n.v_px);
    r.d.push_back(n.d_m);
  }
  return r;
}

}  // namespace

TEST(Noise, SpecDistanceStdValues) {
  // SPEC: 0.16 m at 5 m, 0.62 m at 10 m.
  const NoiseParams p;
  EXPECT_NEAR(depthNoiseStdM(p, 1140.0, 5.0), 0.159, 0.001);
  EXPECT_NEAR(depthNoiseStdM(p, 1140.0, 10.0), 0.617, 0.001);
  EXPECT_NEAR(lateralNoiseStdM(p, 1140.0, 10.0), 10.0 * 3.0 / 1140.0, 1e-12);
}

TEST(Noise, StationaryPixelStdIsThreePixels) {
  const Series r = longRun(Vec3(1.0, -0.5, 8.0), 11);
  const Stats su = stats(r.u), sv = stats(r.v);
  EXPECT_NEAR(su.std, 3.0, 0.3) << "u std " << su.std;
  EXPECT_NEAR(sv.std, 3.0, 0.3) << "v std " << sv.std;
  // Zero-mean around the true projection (1140 * 1/8 = 142.5, -71.25).
  EXPECT_NEAR(su.mean, 142.5, 0.2);
  EXPECT_NEAR(sv.mean, -71.25, 0.2);
}

TEST(Noise, DistanceStdFollowsSizeFormulaAt5And10m) {
  for (double z : {5.0, 10.0}) {
    const Series r = longRun(Vec3(0, 0, z), 7);
    const double expected = depthNoiseStdM(NoiseParams{}, 1140.0, z);
    const Stats sd = stats(r.d);
    EXPECT_NEAR(sd.std, expected, 0.1 * expected) << "at " << z << " m: std " << sd.std << " vs " << expected;
    EXPECT_NEAR(sd.mean, z, 0.05 * expected);
  }
}

TEST(Noise, CorrelationTimeIsHalfASecond) {
  // Lag-15 autocorrelation (0.5 s at 30 Hz) of a Gauss–Markov process is exp(-1).
  const Series r = longRun(Vec3(0, 0, 10.0), 5);
  const Stats s = stats(r.u);
  double c0 = 0, c15 = 0;
  for (std::size_t k = 0; k + 15 < r.u.size(); ++k) {
    c0 += (r.u[k] - s.mean) * (r.u[k] - s.mean);
    c15 += (r.u[k] - s.mean) * (r.u[k + 15] - s.mean);
  }
  EXPECT_NEAR(c15 / c0, std::exp(-1.0), 0.03);
}

TEST(Noise, SameSeedSameSequenceOtherSeedOther) {
  const Series a = longRun(Vec3(0.3, 0.2, 6.0), 42, 500);
  const Series b = longRun(Vec3(0.3, 0.2, 6.0), 42, 500);
  const Series c = longRun(Vec3(0.3, 0.2, 6.0), 43, 500);
  EXPECT_EQ(a.u, b.u);
  EXPECT_EQ(a.d, b.d);
  EXPECT_NE(a.u, c.u);
}

TEST(Noise, DisabledOrInvalidPassesThrough) {
  const CameraModel cam(CameraIntrinsics{});
  NoiseParams off;
  off.enabled = false;
  GaussMarkovNoise n_off(off, cam, 1);
  const Detection raw{0.1, 10.0, 20.0, 7.0, true};
  const Detection o = n_off.apply(raw);
  EXPECT_EQ(o.u_px, raw.u_px);
  EXPECT_EQ(o.d_m, raw.d_m);
  GaussMarkovNoise n_on(NoiseParams{}, cam, 1);
  Detection inv = raw;
  inv.valid = false;
  const Detection i = n_on.apply(inv);
  EXPECT_FALSE(i.valid);
  EXPECT_EQ(i.u_px, raw.u_px);
}

TEST(GaussMarkovNoise, NoiseIsAppliedIdenticallyWhateverTheDetector) {
  // The noise sees only detections: the same raw input and seed → the same output.
  const CameraModel cam(CameraIntrinsics{});
  GaussMarkovNoise a(NoiseParams{}, cam, 9), b(NoiseParams{}, cam, 9);
  const AnalyticDetector det(cam, {}, {});
  CarrierState s;
  s.p_world = Vec3(0, 0, 10);
  for (int k = 0; k < 30; ++k) {
    const Detection raw = det.detect(s, Vec3(1, 1, 16), k / 30.0);
    const Detection x = a.apply(raw), y = b.apply(raw);
    EXPECT_EQ(x.u_px, y.u_px);
    EXPECT_NE(x.u_px, raw.u_px);
  }
}
