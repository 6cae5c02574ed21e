// Filter consistency by Monte Carlo (Bar-Shalom, Li & Kirubarajan 2001, §5.4):
// with N runs, the N-run mean of a d-dof NEES of a consistent filter is
// chi-square(dN)/N; its 95 % band is computed with chiSquareQuantile. The
// grand mean over all frames of the track is an average of such per-frame
// means and cannot have a larger spread, so the same band is a (conservative)
// 95 % band for it. Frames from t = 1 s on (the first second is the start
// from one detection). Truth: tests/estimation/synthetic_tracks.hpp (the
// project's analytic detector and SPEC Gauss–Markov noise at 30 Hz, carrier
// 5–10 m below). Every test prints its numbers (docs/ESTIMATION.md quotes them).
#include <gtest/gtest.h>

#include <iostream>

#include "estimation/monte_carlo.hpp"

using namespace rmpcatch;
using namespace rmpcatch::test;
using estimation::EstimatorParams;
using estimation::MotionModelKind;

namespace {

constexpr int kRuns = 50;

McStats run(const char* name, const TrackSpec& spec, const EstimatorParams& p, std::uint64_t seed0) {
  const McStats st = monteCarlo(spec, p, kRuns, seed0);
  std::cout << "[ consistency ] " << name << ": " << st.str() << "\n";
  return st;
}

TrackSpec spec(PathKind kind, double speed) {
  TrackSpec s;
  s.kind = kind;
  s.speed_mps = speed;
  return s;
}

EstimatorParams singleCv(double q) {
  EstimatorParams p;
  p.models = {{MotionModelKind::kConstantVelocity, q, 5.0, 1.0}};
  return p;
}

}  // namespace

// The measurement model (augmented Gauss–Markov noise states) checked alone: the
// truth is a constant-velocity model's own process (white acceleration, PSD 0.3
// m²/s³), the filter that one model.
TEST(Consistency, MatchedConstantVelocityFilterIsConsistentUnderSpecNoise) {
  const McStats st = run("matched CV, white-acceleration truth", spec(PathKind::kWhiteAcceleration, 2.0), singleCv(0.3), 7000);
  EXPECT_GE(st.nees_pv, st.band_lo);
  EXPECT_LE(st.nees_pv, st.band_hi);
  EXPECT_GE(st.nis, st.nis_band_lo);
  EXPECT_LE(st.nis, st.nis_band_hi);
  EXPECT_EQ(st.gated, 0u);
}

// The same data through a filter that treats the 0.5 s-correlated noise as white
// (the η states re-drawn every frame): overconfident, far above the band. This is
// what the consistency tests catch.
TEST(Consistency, TreatingTheCorrelatedNoiseAsWhiteIsInconsistent) {
  EstimatorParams p = singleCv(0.3);
  p.noise.correlation_time_s = 0.0;
  const McStats st = run("white-noise filter (wrong), white-acceleration truth", spec(PathKind::kWhiteAcceleration, 2.0), p, 7000);
  EXPECT_GT(st.nees_pv, 1.5 * st.band_hi);
  EXPECT_LT(st.nis, st.nis_band_lo);  // innovations correlated in time: NIS alone looks "too good"
}

// The default IMM on the SPEC random path (heading random walk).
TEST(Consistency, ImmIsConsistentOnTheSpecRandomPathAt2And4mps) {
  for (double v : {2.0, 4.0}) {
    const McStats st = run(v == 2.0 ? "IMM, random 2 m/s" : "IMM, random 4 m/s", spec(PathKind::kRandomWalk, v),
                           EstimatorParams{}, 7100 + static_cast<std::uint64_t>(v));
    EXPECT_GE(st.nees_pv, st.band_lo) << v << " m/s";
    EXPECT_LE(st.nees_pv, st.band_hi) << v << " m/s";
    EXPECT_GE(st.nis, st.nis_band_lo) << v << " m/s";
    EXPECT_LE(st.nis, st.nis_band_hi) << v << " m/s";
    EXPECT_LT(st.rmse_v_m_s, 0.5) << v << " m/s";
    EXPECT_LT(st.rmse_p_m, st.meas_rmse_m) << "the filter must beat the raw detections";
    EXPECT_EQ(st.initialisations, static_cast<std::uint64_t>(kRuns)) << "one start per run, never lost";
  }
}

// Straight tracks have no process noise at all, which no IMM model with q > 0
// matches: the IMM is conservative there (NEES and NIS below their bands, never
// above).
TEST(Consistency, ImmIsConservativeNeverOverconfidentOnStraightTracks) {
  for (double v : {2.0, 4.0}) {
    const McStats st = run(v == 2.0 ? "IMM, straight 2 m/s" : "IMM, straight 4 m/s", spec(PathKind::kStraight, v),
                           EstimatorParams{}, 7200 + static_cast<std::uint64_t>(v));
    EXPECT_LE(st.nees_pv, st.band_hi) << v << " m/s";
    EXPECT_GT(st.nees_pv, 0.5 * st.band_lo) << v << " m/s: far too conservative";
    EXPECT_LE(st.nis, st.nis_band_hi) << v << " m/s";
    EXPECT_LT(st.rmse_v_m_s, 0.25) << v << " m/s";
    EXPECT_EQ(st.initialisations, static_cast<std::uint64_t>(kRuns));
  }
}

// A single matched CV filter with q → 0 on straight tracks, for comparison: what
// the IMM gives up to stay able to follow turns.
TEST(Consistency, NearlyZeroProcessNoiseFilterOnStraightTracksForComparison) {
  const McStats st = run("single CV q=1e-6, straight 4 m/s", spec(PathKind::kStraight, 4.0), singleCv(1e-6), 7204);
  EXPECT_LE(st.nees_pv, st.band_hi);
  EXPECT_LT(st.rmse_v_m_s, 0.15);
}
