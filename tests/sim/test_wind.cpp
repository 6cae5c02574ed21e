#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <unsupported/Eigen/FFT>
#include <vector>

#include "rmpcatch/sim/wind.hpp"

using namespace rmpcatch;
using namespace rmpcatch::sim;

namespace {

// One-sided Dryden spectra in Hz (2π Φ(2π f), Φ one-sided in rad/s).
double drydenLongHz(double f, double sigma, double L, double V) {
  const double x = L * 2 * M_PI * f / V;
  return 2 * M_PI * sigma * sigma * (2 * L / (M_PI * V)) / (1 + x * x);
}
double drydenLatHz(double f, double sigma, double L, double V) {
  const double x = L * 2 * M_PI * f / V;
  return 2 * M_PI * sigma * sigma * (L / (M_PI * V)) * (1 + 3 * x * x) / ((1 + x * x) * (1 + x * x));
}

struct Series {
  std::vector<double> u, v, w;
};

Series sample(const WindParams& p, std::uint64_t seed, double dt, std::size_t n) {
  WindField f(p, seed, dt);
  Series s;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& t = f.turbulenceWindAxes();
    s.u.push_back(t.x());
    s.v.push_back(t.y());
    s.w.push_back(t.z());
    f.advance();
  }
  return s;
}

// Welch estimate (Hann window, 50 % overlap), one-sided, per Hz.
std::vector<double> welch(const std::vector<double>& x, std::size_t seg, double dt) {
  Eigen::FFT<double> fft;
  std::vector<double> psd(seg / 2 + 1, 0.0), win(seg), buf(seg);
  double wsum = 0;
  for (std::size_t i = 0; i < seg; ++i) {
    win[i] = 0.5 - 0.5 * std::cos(2 * M_PI * static_cast<double>(i) / static_cast<double>(seg));
    wsum += win[i] * win[i];
  }
  int count = 0;
  for (std::size_t start = 0; start + seg <= x.size(); start += seg / 2) {
    for (std::size_t i = 0; i < seg; ++i) buf[i] = x[start + i] * win[i];
    std::vector<std::complex<double>> X;
    fft.fwd(X, buf);
    for (std::size_t k = 0; k < psd.size(); ++k) psd[k] += 2 * dt * std::norm(X[k]) / wsum;
    ++count;
  }
  for (double& p : psd) p /= count;
  return psd;
}

double variance(const std::vector<double>& x) {
  double m = 0, q = 0;
  for (double a : x) m += a;
  m /= static_cast<double>(x.size());
  for (double a : x) q += (a - m) * (a - m);
  return q / static_cast<double>(x.size());
}

WindParams turbulent() {
  WindParams p;
  p.mean_mps = Vec3(6, 8, 0);  // V = 10 m/s, mean heading atan2(8, 6)
  p.turbulence.enabled = true;
  p.turbulence.sigma_mps = Vec3(1.5, 1.2, 0.8);
  p.turbulence.length_m = Vec3(20, 15, 10);  // time constants 2, 1.5, 1 s
  return p;
}

}  // namespace

TEST(Wind, StillAirIsOffAndZero) {
  WindParams p;
  EXPECT_FALSE(p.enabled());
  WindField f(p, 1, 0.002);
  for (int i = 0; i < 100; ++i) f.advance();
  EXPECT_EQ(f.velocity(), Vec3::Zero());
}

TEST(Wind, MeanWindIsConstant) {
  WindParams p;
  p.mean_mps = Vec3(3, -1, 0.5);
  WindField f(p, 1, 0.002);
  for (int i = 0; i < 1000; ++i) f.advance();
  EXPECT_EQ(f.velocity(), p.mean_mps);
}

TEST(Wind, OneMinusCosineGust) {
  WindParams p;
  p.gusts.push_back({1.0, 2.0, Vec3(0, 4, 0)});
  WindField f(p, 1, 0.01);
  auto at = [&](double t) {
    WindField g(p, 1, 0.01);
    const long n = std::lround(t / 0.01);
    for (long i = 0; i < n; ++i) g.advance();
    return g.velocity();
  };
  EXPECT_NEAR(at(0.5).norm(), 0.0, 1e-12);
  EXPECT_NEAR(at(1.5).y(), 2.0, 1e-9);   // a quarter in: half the peak
  EXPECT_NEAR(at(2.0).y(), 4.0, 1e-9);   // the middle: the peak
  EXPECT_NEAR(at(2.5).y(), 2.0, 1e-9);
  EXPECT_NEAR(at(3.5).norm(), 0.0, 1e-12);
}

TEST(Wind, SameSeedSameWindOtherSeedOther) {
  const WindParams p = turbulent();
  const Series a = sample(p, 5, 0.01, 2000), b = sample(p, 5, 0.01, 2000), c = sample(p, 6, 0.01, 2000);
  EXPECT_EQ(a.u, b.u);
  EXPECT_EQ(a.w, b.w);
  EXPECT_NE(a.u, c.u);
}

TEST(Wind, TurbulenceHasTheSpecifiedVariance) {
  const WindParams p = turbulent();
  const Series s = sample(p, 11, 0.01, 400000);  // 4000 s = 2000 time constants of u
  EXPECT_NEAR(std::sqrt(variance(s.u)), 1.5, 0.1);
  EXPECT_NEAR(std::sqrt(variance(s.v)), 1.2, 0.08);
  EXPECT_NEAR(std::sqrt(variance(s.w)), 0.8, 0.05);
}

TEST(Wind, TurbulenceHasTheDrydenSpectrum) {
  // Welch PSD of a long seeded record against the Dryden forms, averaged over
  // bands from 0.02 Hz to 2 Hz (well below the 50 Hz Nyquist frequency).
  const WindParams p = turbulent();
  const double dt = 0.01, V = 10.0;
  const Series s = sample(p, 3, dt, 600000);
  const std::size_t seg = 1 << 13;  // 81.92 s segments, ~146 of them
  const std::vector<double> pu = welch(s.u, seg, dt), pv = welch(s.v, seg, dt), pw = welch(s.w, seg, dt);
  const double df = 1.0 / (static_cast<double>(seg) * dt);
  for (double lo = 0.02; lo < 2.0; lo *= 2) {
    const double hi = 2 * lo;
    double mu = 0, mv = 0, mw = 0, eu = 0, ev = 0, ew = 0;
    int n = 0;
    for (std::size_t k = 1; k < pu.size(); ++k) {
      const double f = static_cast<double>(k) * df;
      if (f < lo || f >= hi) continue;
      mu += pu[k];
      mv += pv[k];
      mw += pw[k];
      eu += drydenLongHz(f, 1.5, 20, V);
      ev += drydenLatHz(f, 1.2, 15, V);
      ew += drydenLatHz(f, 0.8, 10, V);
      ++n;
    }
    ASSERT_GT(n, 0);
    EXPECT_NEAR(mu / eu, 1.0, 0.12) << "u band " << lo << "-" << hi << " Hz";
    EXPECT_NEAR(mv / ev, 1.0, 0.12) << "v band " << lo << "-" << hi << " Hz";
    EXPECT_NEAR(mw / ew, 1.0, 0.12) << "w band " << lo << "-" << hi << " Hz";
  }
}

TEST(Wind, LateralSpectrumIsNotTheLongitudinalOne) {
  // The check above can fail: the lateral form fed to the longitudinal test is
  // off by far more than its tolerance at high frequency (3/2 of it as f → ∞, half at 0).
  EXPECT_NEAR(drydenLatHz(1e3, 1, 10, 10) / drydenLongHz(1e3, 1, 10, 10), 1.5, 1e-3);
  EXPECT_NEAR(drydenLatHz(0, 1, 10, 10) / drydenLongHz(0, 1, 10, 10), 0.5, 1e-12);
}

TEST(Wind, TurbulenceLiesInTheMeanWindAxes) {
  WindParams p = turbulent();
  p.turbulence.sigma_mps = Vec3(1.0, 0.0, 0.0);  // longitudinal only
  WindField f(p, 2, 0.01);
  const Vec3 dir = Vec3(0.6, 0.8, 0);
  for (int i = 0; i < 500; ++i) {
    const Vec3 d = f.velocity() - p.mean_mps;
    EXPECT_LT((d - d.dot(dir) * dir).norm(), 1e-12);
    f.advance();
  }
}

TEST(TargetDrift, SteadyWindGivesTheStaticOffset) {
  TargetWindResponse r;
  TargetDrift d(r);
  const Vec3 w(6, 0, 0);
  for (int i = 0; i < 20000; ++i) d.advance(w, 0.002);  // 40 s, critically damped at 1 rad/s
  EXPECT_NEAR(d.offset().x(), r.drag_per_s * 6.0 / (r.hold_omega_rad_s * r.hold_omega_rad_s), 1e-3);
  EXPECT_NEAR(d.velocity().norm(), 0.0, 1e-4);
}
