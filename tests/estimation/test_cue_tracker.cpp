// The cue's track manager (estimation::CueTracker) on synthetic scans: the
// converted measurement covariance, track confirmation and deletion, and the
// designation among false targets and clutter.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rmpcatch/common/rng.hpp"
#include "rmpcatch/estimation/cue_tracker.hpp"

using namespace rmpcatch;
using namespace rmpcatch::estimation;

namespace {

// A report of p from the site with noise of stds (sr, sa, se), labelled id.
CueReport noisy(Rng& rng, const Vec3& site, const Vec3& p, int id, double sr = 2.0, double sa = 0.01,
                double se = 0.01) {
  const Vec3 d = p - site;
  CueReport r;
  r.range_std_m = sr, r.azimuth_std_rad = sa, r.elevation_std_rad = se;
  r.range_m = d.norm() + sr * rng.normal();
  r.azimuth_rad = std::atan2(d.y(), d.x()) + sa * rng.normal();
  r.elevation_rad = std::atan2(d.z(), d.head<2>().norm()) + se * rng.normal();
  r.truth_id = id;
  return r;
}

struct Mover {
  Vec3 p, v;
  double heading_rate;  // rad/s, level turn
  void step(double dt) {
    const double a = heading_rate * dt;
    const Vec3 v2(std::cos(a) * v.x() - std::sin(a) * v.y(), std::sin(a) * v.x() + std::cos(a) * v.y(), v.z());
    p += 0.5 * (v + v2) * dt;
    v = v2;
  }
};

}  // namespace

TEST(CueTracker, ConvertedCovarianceMatchesTheSpreadOfConvertedNoisyReports) {
  Rng rng(1);
  const Vec3 site(0, 0, 2), p(150, 200, 60);
  std::vector<Vec3> pts;
  for (int i = 0; i < 20000; ++i) pts.push_back(cuePoint(site, noisy(rng, site, p, 0, 2.0, 0.004, 0.003)));
  Vec3 mean = Vec3::Zero();
  for (const Vec3& x : pts) mean += x;
  mean /= static_cast<double>(pts.size());
  Mat3 C = Mat3::Zero();
  for (const Vec3& x : pts) C += (x - mean) * (x - mean).transpose();
  C /= static_cast<double>(pts.size() - 1);
  CueReport at;
  const Vec3 d = p - site;
  at.range_m = d.norm(), at.azimuth_rad = std::atan2(d.y(), d.x()), at.elevation_rad = std::atan2(d.z(), d.head<2>().norm());
  at.range_std_m = 2.0, at.azimuth_std_rad = 0.004, at.elevation_std_rad = 0.003;
  const Mat3 R = cueCovariance(at);
  // Every direction's variance within 5 % (sample error ~1 % at n = 20000; the
  // linearisation error at r σ² ~ 5 mm is far below).
  for (const Vec3& u : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), d.normalized(), Vec3(-d.y(), d.x(), 0).normalized()}) {
    EXPECT_NEAR(u.dot(C * u) / u.dot(R * u), 1.0, 0.05) << u.transpose();
  }
}

TEST(CueTracker, ConfirmsAfterMOfNDeletesAfterMissesAndClutterNeverConfirms) {
  CueTrackerParams tp;
  tp.confirm_hits = 3, tp.confirm_window = 5, tp.delete_after_misses = 4;
  CueTracker tr(tp);
  Rng rng(2);
  Mover target{Vec3(100, 0, 30), Vec3(0, 5, 0), 0.0};
  const double dt = 0.5;
  // Scans 0 and 1: the target, tentative; scan 2 missed; scan 3 confirms (3 of 4).
  const bool seen[] = {true, true, false, true};
  for (int k = 0; k < 4; ++k) {
    CueScan s;
    s.t_s = k * dt;
    if (seen[k]) s.reports.push_back(noisy(rng, tp.site, target.p, 0));
    tr.onScan(s);
    target.step(dt);
    ASSERT_EQ(tr.tracks().size(), 1u) << k;
    EXPECT_EQ(tr.tracks()[0].confirmed, k == 3) << k;
  }
  EXPECT_EQ(tr.tracksConfirmed(), 1);
  // Then 3 misses keep it, the 4th deletes it.
  for (int k = 4; k < 8; ++k) {
    CueScan s;
    s.t_s = k * dt;
    tr.onScan(s);
    EXPECT_EQ(tr.tracks().size(), k < 7 ? 1u : 0u) << k;
  }
  // Clutter: 5 reports a scan uniform over 2 km for 200 scans: tracks are born
  // and none is ever confirmed (3 reports of one place within 5 scans).
  CueTracker clutter(tp);
  for (int k = 0; k < 200; ++k) {
    CueScan s;
    s.t_s = k * dt;
    for (int i = 0; i < 5; ++i) {
      CueReport r;
      r.range_m = rng.uniform(0, 2000), r.azimuth_rad = rng.uniform(-M_PI, M_PI), r.elevation_rad = rng.uniform(0, 0.78);
      r.range_std_m = 2.0, r.azimuth_std_rad = r.elevation_std_rad = 0.01;
      s.reports.push_back(r);
    }
    clutter.onScan(s);
  }
  EXPECT_GT(clutter.tracksBorn(), 900);  // a report may land in a tentative track's gate
  EXPECT_EQ(clutter.tracksConfirmed(), 0);
  EXPECT_EQ(clutter.designated(), nullptr);
}

TEST(CueTracker, TheDesignatedTrackFollowsTheTargetWithinItsStatedAccuracy) {
  // A target crossing at 8 m/s 300 m out, reports at 2 Hz with detection
  // probability 0.9: after confirmation the designated track is the target's,
  // and its position error is consistent with its covariance (mean NEES of the
  // position within the 3-dof 99 % band of 100 runs).
  double nees_sum = 0.0;
  long nees_n = 0;
  for (int run = 0; run < 100; ++run) {
    Rng rng(100 + run);
    CueTrackerParams tp;
    tp.site = Vec3(0, 0, 2);
    tp.handover = true;
    tp.handover_p = Vec3(300, -50, 40);
    tp.accel_std_mps2 = 1.0;
    CueTracker tr(tp);
    Mover target{Vec3(300, -50, 40), Vec3(0, 8, 0), 0.0};
    for (int k = 0; k < 60; ++k) {
      CueScan s;
      s.t_s = 0.5 * k;
      if (rng.uniform01() < 0.9) s.reports.push_back(noisy(rng, tp.site, target.p, 0, 2.0, 0.005, 0.005));
      tr.onScan(s);
      const CueTrack* d = tr.designated();
      if (k >= 6) {
        ASSERT_NE(d, nullptr) << run << " " << k;
        EXPECT_EQ(d->truth_id, 0);
        Vec3 p, v;
        Mat6 P;
        tr.predict(*d, s.t_s, p, v, P);
        const Vec3 e = p - target.p;
        nees_sum += e.dot(P.topLeftCorner<3, 3>().ldlt().solve(e));
        ++nees_n;
      }
      target.step(0.5);
    }
  }
  // Per-sample NEES ~ chi²(3); the samples of one run are correlated, so the band
  // is at most that of 100 independent values (one per run): [2.47, 3.59] at 99 %.
  // Never overconfident (below 3.59); on a straight path the white acceleration
  // has nothing to model, so it may be conservative, but not grossly (above 2).
  const double nees = nees_sum / static_cast<double>(nees_n);
  EXPECT_GT(nees, 2.0);
  EXPECT_LT(nees, 3.59);
  std::printf("[ cue ] designated track NEES(p) %.2f over %ld samples\n", nees, nees_n);
}

TEST(CueTracker, FalseTargetsAreRejectedByTheHandoverDesignation) {
  // Two birds 10-60 m from the target's start flying at 8 m/s with random
  // turns, clutter 1 per scan, detection probability 0.95, the hand-over point
  // 3 m off: over 200 runs of 30 s the designated track is the target's in
  // >= 95 % of the scans after the first designation. The rule "first
  // confirmed" cannot tell them apart: birds and target are born in the same
  // scan, and the tie goes to the lowest id, i.e. to the report listed first
  // (the birds here): it does worse.
  auto fraction = [](bool handover) {
    long good = 0, all = 0;
    for (int run = 0; run < 200; ++run) {
      Rng rng(5000 + run);
      CueTrackerParams tp;
      tp.site = Vec3(-30, 0, 2);
      const Vec3 start(rng.uniform(100, 300), rng.uniform(-100, 100), rng.uniform(15, 40));
      tp.handover = handover;
      tp.handover_p = start + 3.0 * Vec3(rng.normal(), rng.normal(), rng.normal());
      CueTracker tr(tp);
      const double heading = rng.uniform(0, 2 * M_PI);
      Mover target{start, 6.0 * Vec3(std::cos(heading), std::sin(heading), 0), 0.0};
      std::vector<Mover> birds;
      for (int b = 0; b < 2; ++b) {
        const double d = rng.uniform(10, 60), a = rng.uniform(0, 2 * M_PI), h = rng.uniform(0, 2 * M_PI);
        birds.push_back({start + Vec3(d * std::cos(a), d * std::sin(a), rng.uniform(-5, 5)),
                         8.0 * Vec3(std::cos(h), std::sin(h), 0), rng.uniform(-0.3, 0.3)});
      }
      bool designated = false;
      for (int k = 0; k < 60; ++k) {
        CueScan s;
        s.t_s = 0.5 * k;
        // The birds first, the target last: the report order must not matter.
        for (int b = 0; b < 2; ++b) {
          if (rng.uniform01() < 0.95) s.reports.push_back(noisy(rng, tp.site, birds[b].p, b + 1));
        }
        if (rng.uniform01() < 0.95) s.reports.push_back(noisy(rng, tp.site, target.p, 0));
        if (rng.uniform01() < 0.63) {  // ~Poisson(1) thinned to at most one: clutter
          CueReport r;
          r.range_m = rng.uniform(0, 1500), r.azimuth_rad = rng.uniform(-M_PI, M_PI), r.elevation_rad = rng.uniform(0, 0.78);
          r.range_std_m = 2.0, r.azimuth_std_rad = r.elevation_std_rad = 0.01;
          s.reports.push_back(r);
        }
        tr.onScan(s);
        const CueTrack* d = tr.designated();
        designated = designated || d;
        if (designated) {
          ++all;
          if (d && d->truth_id == 0) ++good;
        }
        target.step(0.5);
        for (Mover& b : birds) b.step(0.5);
      }
    }
    return static_cast<double>(good) / static_cast<double>(all);
  };
  const double with_handover = fraction(true), first = fraction(false);
  std::printf("[ cue ] target designated: handover %.4f, first confirmed %.4f\n", with_handover, first);
  EXPECT_GE(with_handover, 0.95);
  EXPECT_LT(first, with_handover);
}

TEST(CueTracker, WhenTheDesignatedTrackDiesTheNextNearItsLastEstimateIsDesignated) {
  CueTrackerParams tp;
  tp.handover = true;
  tp.handover_p = Vec3(200, 0, 30);
  CueTracker tr(tp);
  Rng rng(9);
  Mover target{Vec3(200, 0, 30), Vec3(0, 4, 0), 0.0};
  const Vec3 bird(150, 40, 30);  // a stationary false target, confirmed too
  int first_id = 0;
  for (int k = 0; k < 40; ++k) {
    CueScan s;
    s.t_s = 0.5 * k;
    // Scans 10-15: the target is missed (long enough to delete its track).
    if (k < 10 || k > 15) s.reports.push_back(noisy(rng, tp.site, target.p, 0));
    s.reports.push_back(noisy(rng, tp.site, bird, 1));
    tr.onScan(s);
    const CueTrack* d = tr.designated();
    if (k == 9) {
      ASSERT_NE(d, nullptr);
      EXPECT_EQ(d->truth_id, 0);
      first_id = d->id;
    }
    if (k >= 13 && k <= 17) {  // deleted at 13, the new one confirmed at 18
      EXPECT_EQ(d, nullptr) << k;
    }
    if (k >= 18) {
      ASSERT_NE(d, nullptr) << k;
      EXPECT_EQ(d->truth_id, 0) << k;
      EXPECT_NE(d->id, first_id);
    }
    target.step(0.5);
  }
  EXPECT_EQ(tr.designations(), 2);
}

TEST(CueTracker, ParamsAreValidated) {
  CueTrackerParams tp;
  tp.confirm_hits = 6;  // > window 5
  EXPECT_THROW(CueTracker{tp}, std::invalid_argument);
  tp = CueTrackerParams{};
  tp.gate_probability = 1.0;
  EXPECT_THROW(CueTracker{tp}, std::invalid_argument);
}
