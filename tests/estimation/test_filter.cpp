// The estimator's behaviour: gating, delayed measurements, prediction through
// gaps, loss and re-initialisation, determinism. Synthetic tracks as in
// test_consistency.cpp.
#include <gtest/gtest.h>

#include <iostream>

#include "estimation/monte_carlo.hpp"

using namespace rmpcatch;
using namespace rmpcatch::test;
using estimation::EstimatorParams;
using estimation::TargetEstimator;
using estimation::TargetTrack;
using estimation::TrackStatus;
using estimation::UpdateResult;

namespace {

TrackSpec spec(PathKind kind, double speed, double duration_s = 20.0) {
  TrackSpec s;
  s.kind = kind;
  s.speed_mps = speed;
  s.duration_s = duration_s;
  return s;
}

/// The detection of a point `offset_world` away from what `f` saw; invalid when
/// that point is not well in front of the camera (a point behind it would come
/// back mirrored in front, near the target: not a 10 m jump).
Detection shifted(const Frame& f, const Vec3& offset_world) {
  const Vec3 z = estimation::positionMeasurement(f.det, f.pose, CameraIntrinsics{}).z_world + offset_world;
  const Vec3 p_cam = cameraFromWorld(f.pose, z);
  if (!(p_cam.z() > 1.0)) {
    Detection none = f.det;
    none.valid = false;
    return none;
  }
  const Eigen::Vector2d uv = projectPinhole(CameraIntrinsics{}, p_cam);
  Detection d = f.det;
  d.u_px = uv.x();
  d.v_px = uv.y();
  d.d_m = p_cam.norm();
  return d;
}

}  // namespace

TEST(TargetEstimator, InitialisesFromTheFirstDetectionAtItsPosition) {
  const auto frames = makeFrames(spec(PathKind::kStraight, 2.0, 1.0), 1);
  TargetEstimator est(EstimatorParams{}, CameraIntrinsics{});
  EXPECT_EQ(est.track(0.0).status, TrackStatus::kNone);
  ASSERT_EQ(est.update(frames[0].det, frames[0].pose), UpdateResult::kInitialised);
  const TargetTrack tr = est.track(frames[0].t_s);
  EXPECT_EQ(tr.status, TrackStatus::kTracking);
  const Vec3 z = estimation::positionMeasurement(frames[0].det, frames[0].pose, CameraIntrinsics{}).z_world;
  EXPECT_LT((tr.p_world - z).norm(), 1e-12);
  EXPECT_EQ(tr.v_world, Vec3::Zero());
  EXPECT_NEAR(tr.covariance(3, 3), 9.0, 1e-12);  // init_velocity_std_m_s²
  EXPECT_EQ(est.update(frames[1].det, frames[1].pose), UpdateResult::kAccepted);
}

TEST(TargetEstimator, GateRejectsInjected10mJumpsWithoutLosingTheTrack) {
  constexpr int kRuns = 20;
  std::uint64_t injected = 0, rejected = 0, other_gated = 0, inits = 0;
  double se_v = 0;
  std::size_t n = 0;
  for (int r = 0; r < kRuns; ++r) {
    const auto frames = makeFrames(spec(PathKind::kRandomWalk, 4.0), 8000 + r);
    Rng rng(deriveSeed(8000 + r, 9));
    TargetEstimator est(EstimatorParams{}, CameraIntrinsics{});
    const std::uint64_t gated_before = rejected + other_gated;
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const Frame& f = frames[k];
      const bool outlier = f.t_s > 2.0 && k % 10 == 0;
      Detection d = f.det;
      if (outlier) {
        const Vec3 dir = Vec3(rng.normal(), rng.normal(), rng.normal()).normalized();
        d = shifted(f, 10.0 * dir);
        if (!d.valid) d = f.det;  // the jump landed behind the camera: no outlier this frame
      }
      const UpdateResult res = est.update(d, f.pose);
      if (outlier && d.d_m != f.det.d_m) {
        ++injected;
        rejected += res == UpdateResult::kGated;
      } else {
        other_gated += res == UpdateResult::kGated;
      }
      const TargetTrack tr = est.track(f.t_s);
      if (f.t_s > 2.0) {
        EXPECT_TRUE(tr.valid()) << "run " << r << " t " << f.t_s;
        se_v += (tr.v_world - f.v_true).squaredNorm();
        ++n;
      }
    }
    inits += est.counters().initialisations;
    EXPECT_EQ(est.counters().gated, rejected + other_gated - gated_before) << "every rejection is counted";
  }
  const double rmse_v = std::sqrt(se_v / n);
  std::cout << "[ gating ] injected " << injected << " rejected " << rejected << " other gated " << other_gated
            << " initialisations " << inits << " velocity RMSE " << rmse_v << " m/s\n";
  EXPECT_GT(injected, 500u);
  EXPECT_EQ(rejected, injected);
  EXPECT_LE(other_gated, injected / 100);
  EXPECT_EQ(inits, static_cast<std::uint64_t>(kRuns));
  EXPECT_LT(rmse_v, 0.6);
}

TEST(TargetEstimator, WithoutTheGateTheSameOutliersRuinTheEstimate) {
  // The counter-test of the one above: a gate that accepts everything.
  EstimatorParams p;
  p.gate_probability = 1.0 - 1e-15;
  p.gate_extra_std_m = 1e3;
  const auto frames = makeFrames(spec(PathKind::kRandomWalk, 4.0), 8000);
  Rng rng(deriveSeed(8000, 9));
  TargetEstimator est(p, CameraIntrinsics{});
  double se_p = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const Frame& f = frames[k];
    Detection d = f.det;
    if (f.t_s > 2.0 && k % 10 == 0) {
      d = shifted(f, 10.0 * Vec3(rng.normal(), rng.normal(), rng.normal()).normalized());
      if (!d.valid) d = f.det;
    }
    est.update(d, f.pose);
    if (f.t_s > 2.0) {
      se_p += (est.track(f.t_s).p_world - f.p_true).squaredNorm();
      ++n;
    }
  }
  EXPECT_GT(std::sqrt(se_p / n), 0.8) << "outliers accepted must show";
}

TEST(TargetEstimator, DelayedMeasurementGivesTheSameEstimateAsInTimeOrder) {
  const auto frames = makeFrames(spec(PathKind::kRandomWalk, 4.0, 6.0), 42);
  TargetEstimator in_order(EstimatorParams{}, CameraIntrinsics{});
  TargetEstimator delayed(EstimatorParams{}, CameraIntrinsics{});
  // Every 7th frame reaches `delayed` 50 ms late: after the frames that follow
  // it within 50 ms (one or two at 30 Hz), out of time order.
  std::vector<std::size_t> order;
  std::vector<std::size_t> held;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    for (auto it = held.begin(); it != held.end();) {
      if (frames[*it].t_s + 0.05 <= frames[k].t_s + 1e-9) {
        order.push_back(*it);
        it = held.erase(it);
      } else {
        ++it;
      }
    }
    if (k > 3 && k % 7 == 0) held.push_back(k); else order.push_back(k);
  }
  for (std::size_t k : held) order.push_back(k);
  std::size_t out_of_order = 0;
  for (std::size_t i = 1; i < order.size(); ++i) out_of_order += order[i] < order[i - 1];
  ASSERT_GT(out_of_order, 20u);
  for (const Frame& f : frames) in_order.update(f.det, f.pose);
  for (std::size_t k : order) delayed.update(frames[k].det, frames[k].pose);
  EXPECT_GT(delayed.counters().replays, 20u);
  for (double t : {3.0, 5.0, frames.back().t_s, frames.back().t_s + 0.1}) {
    const TargetTrack a = in_order.track(t), b = delayed.track(t);
    EXPECT_LT((a.p_world - b.p_world).norm(), 1e-9) << t;
    EXPECT_LT((a.v_world - b.v_world).norm(), 1e-9) << t;
    EXPECT_LT((a.covariance - b.covariance).norm(), 1e-9) << t;
  }
  EXPECT_EQ(in_order.counters().accepted, delayed.counters().accepted);
}

TEST(TargetEstimator, MeasurementOlderThanTheHistoryIsRejectedAsTooOld) {
  const auto frames = makeFrames(spec(PathKind::kStraight, 2.0, 3.0), 3);
  TargetEstimator est(EstimatorParams{}, CameraIntrinsics{});
  for (const Frame& f : frames) est.update(f.det, f.pose);
  const TargetTrack before = est.track(3.0);
  const Frame& old = frames[frames.size() - 30];  // ~1 s old, history 0.5 s
  EXPECT_EQ(est.update(old.det, old.pose), UpdateResult::kTooOld);
  EXPECT_EQ(est.counters().too_old, 1u);
  EXPECT_EQ(est.track(3.0).p_world, before.p_world);
}

// Through a gap the IMM's model probabilities relax towards the chain's
// stationary distribution, so the manoeuvre model's large spread enters the
// prediction: conservative (NEES far below the band), never overconfident.
TEST(TargetEstimator, PredictionThroughA1sGapGrowsTheCovarianceAndNeverBecomesOverconfident) {
  constexpr int kRuns = 50;
  const double t0 = 5.0, t1 = 6.0;  // no detections in (t0, t1)
  double nees_end = 0.0;
  int accepted_after = 0;
  for (int r = 0; r < kRuns; ++r) {
    const auto frames = makeFrames(spec(PathKind::kRandomWalk, 4.0, 8.0), 8100 + r);
    TargetEstimator est(EstimatorParams{}, CameraIntrinsics{});
    bool gap_closed = false;
    for (const Frame& f : frames) {
      if (f.t_s > t0 && f.t_s < t1) continue;
      if (f.t_s >= t1 && !gap_closed) {
        gap_closed = true;
        // The prediction at the end of the gap, before the next detection.
        double prev_trace = 0.0;
        for (double t = t0; t < t1; t += 0.1) {
          const TargetTrack tr = est.track(t);
          EXPECT_EQ(tr.status, TrackStatus::kTracking) << t;
          const double trace = tr.covariance.topLeftCorner<6, 6>().trace();
          EXPECT_GT(trace, prev_trace) << "covariance must grow through the gap, t " << t;
          prev_trace = trace;
        }
        const TargetTrack tr = est.track(f.t_s);
        nees_end += neesPV(tr, f.p_true, f.v_true);
        accepted_after += est.update(f.det, f.pose) == UpdateResult::kAccepted;
        continue;
      }
      est.update(f.det, f.pose);
    }
  }
  nees_end /= kRuns;
  const double lo = estimation::chiSquareQuantile(0.025, 6.0 * kRuns) / kRuns;
  const double hi = estimation::chiSquareQuantile(0.975, 6.0 * kRuns) / kRuns;
  std::cout << "[ gap ] NEES(p,v) after a 1 s gap " << nees_end << " band [" << lo << ", " << hi << "], "
            << accepted_after << "/" << kRuns << " next detections accepted\n";
  EXPECT_LE(nees_end, hi);
  EXPECT_GT(nees_end, 0.2) << "conservative, but not by more than ~30x";
  EXPECT_EQ(accepted_after, kRuns);
}

TEST(TargetEstimator, TrackIsLostAfterLostAfterSecondsAndReinitialisesOnTheNextDetection) {
  const auto frames = makeFrames(spec(PathKind::kRandomWalk, 2.0, 10.0), 5);
  TargetEstimator est(EstimatorParams{}, CameraIntrinsics{});
  for (const Frame& f : frames) {
    if (f.t_s > 4.0) break;
    est.update(f.det, f.pose);
  }
  const double t_last = est.lastUpdateTime();
  EXPECT_EQ(est.track(t_last + 1.0).status, TrackStatus::kTracking);
  EXPECT_EQ(est.track(t_last + 2.1).status, TrackStatus::kLost);
  // Which criterion fired: with the default 4 m the position std ends the track
  // before lost_after_s; without it, lost_after_s alone.
  const TargetTrack at19 = est.track(t_last + 1.9);
  EXPECT_EQ(at19.status, at19.position_std_m > 4.0 ? TrackStatus::kLost : TrackStatus::kTracking);
  EstimatorParams time_only;
  time_only.lost_position_std_m = 1e3;
  TargetEstimator est2(time_only, CameraIntrinsics{});
  for (const Frame& f : frames) {
    if (f.t_s > 4.0) break;
    est2.update(f.det, f.pose);
  }
  EXPECT_EQ(est2.track(t_last + 1.99).status, TrackStatus::kTracking);
  EXPECT_EQ(est2.track(t_last + 2.01).status, TrackStatus::kLost);
  const Frame& later = frames[static_cast<std::size_t>(7.0 * 30.0)];
  EXPECT_EQ(est.update(later.det, later.pose), UpdateResult::kInitialised);
  EXPECT_EQ(est.counters().initialisations, 2u);
  EXPECT_EQ(est.track(later.t_s).status, TrackStatus::kTracking);
  EXPECT_LT((est.track(later.t_s).p_world - later.p_true).norm(), 2.0);
}

TEST(TargetEstimator, TrackingThroughSudden90DegTurnAt4mpsRecoversWithoutRestart) {
  constexpr int kRuns = 50;
  TrackSpec s = spec(PathKind::kTurn90, 4.0, 14.0);
  double err_v_after[4] = {0, 0, 0, 0};  // mean |v error| at turn + 0.3, 0.5, 1, 2 s
  const double lags[4] = {0.3, 0.5, 1.0, 2.0};
  std::uint64_t inits = 0, gated = 0;
  for (int r = 0; r < kRuns; ++r) {
    const auto frames = makeFrames(s, 8200 + r);
    TargetEstimator est(EstimatorParams{}, CameraIntrinsics{});
    for (const Frame& f : frames) {
      est.update(f.det, f.pose);
      for (int i = 0; i < 4; ++i) {
        if (std::fabs(f.t_s - (s.turn_time_s + lags[i])) < 0.51 / 30.0) {
          err_v_after[i] += (est.track(f.t_s).v_world - f.v_true).norm() / kRuns;
        }
      }
    }
    inits += est.counters().initialisations;
    gated += est.counters().gated;
  }
  std::cout << "[ turn ] mean velocity error after the turn: " << err_v_after[0] << " (0.3 s) " << err_v_after[1]
            << " (0.5 s) " << err_v_after[2] << " (1 s) " << err_v_after[3] << " (2 s) m/s; gated " << gated
            << " initialisations " << inits << "\n";
  EXPECT_EQ(inits, static_cast<std::uint64_t>(kRuns)) << "the turn must not restart the track";
  EXPECT_LT(err_v_after[1], 2.0);
  EXPECT_LT(err_v_after[2], 0.8);
  EXPECT_LT(err_v_after[3], 0.5);
  // After the turn the consistency is back: NEES over [turn + 2 s, end].
  estimation::EstimatorParams p;
  const McStats st = monteCarlo(s, p, kRuns, 8200, s.turn_time_s + 2.0);
  std::cout << "[ turn ] from turn + 2 s: " << st.str() << "\n";
  EXPECT_LE(st.nees_pv, st.band_hi);
}

TEST(TargetEstimator, QueryingTheTrackDoesNotChangeTheFilter) {
  const auto frames = makeFrames(spec(PathKind::kRandomWalk, 4.0, 4.0), 77);
  TargetEstimator a(EstimatorParams{}, CameraIntrinsics{}), b(EstimatorParams{}, CameraIntrinsics{});
  for (const Frame& f : frames) {
    a.update(f.det, f.pose);
    b.update(f.det, f.pose);
    (void)b.track(f.t_s + 0.5);
    (void)b.track(f.t_s - 0.2);
  }
  estimation::StateVec xa, xb;
  estimation::StateCov Pa, Pb;
  a.combinedState(xa, Pa);
  b.combinedState(xb, Pb);
  EXPECT_EQ(xa, xb);
  EXPECT_EQ(Pa, Pb);
}

TEST(TargetEstimator, SameSeedSameEstimateBitForBit) {
  auto final_state = [](std::uint64_t seed) {
    const auto frames = makeFrames(spec(PathKind::kRandomWalk, 4.0, 5.0), seed);
    TargetEstimator est(EstimatorParams{}, CameraIntrinsics{});
    for (const Frame& f : frames) est.update(f.det, f.pose);
    return est.track(5.5);
  };
  const TargetTrack a = final_state(11), b = final_state(11), c = final_state(12);
  EXPECT_EQ(a.p_world, b.p_world);
  EXPECT_EQ(a.v_world, b.v_world);
  EXPECT_EQ(a.covariance, b.covariance);
  EXPECT_NE(a.p_world, c.p_world);
}

TEST(TargetEstimator, InvalidDetectionsAreCountedAndIgnored) {
  const auto frames = makeFrames(spec(PathKind::kStraight, 2.0, 1.0), 2);
  TargetEstimator est(EstimatorParams{}, CameraIntrinsics{});
  Detection d = frames[0].det;
  d.valid = false;
  EXPECT_EQ(est.update(d, frames[0].pose), UpdateResult::kInvalid);
  EXPECT_EQ(est.counters().invalid, 1u);
  EXPECT_EQ(est.track(0.0).status, TrackStatus::kNone);
}

// trackMean: the metrics' cheap sampler. Its mean and model probabilities are
// track()'s bit for bit, its position std equals the one from the full
// covariance to rounding, and its status agrees, over tracks of every path kind,
// at queries ahead of, at and behind the filter time (history), through a 3 s
// gap to a lost track, and with several model sets (1 model, and a CA model).
TEST(TargetEstimator, TrackMeanIsTrackWithoutTheFullCovariance) {
  std::vector<EstimatorParams> sets(3);
  sets[1].models = {{estimation::MotionModelKind::kConstantVelocity, 0.3, 2.0, 1.0}};
  sets[2].models.push_back({estimation::MotionModelKind::kConstantAcceleration, 2.0, 1.0, 0.1});
  int compared = 0, lost = 0;
  for (const EstimatorParams& params : sets) {
    for (PathKind kind : {PathKind::kStraight, PathKind::kRandomWalk, PathKind::kTurn90}) {
      const auto frames = makeFrames(spec(kind, 4.0, 10.0), 91);
      TargetEstimator est(params, CameraIntrinsics{});
      EXPECT_EQ(est.trackMean(0.0).status, TrackStatus::kNone);
      for (std::size_t k = 0; k < frames.size(); ++k) {
        const Frame& f = frames[k];
        if (f.t_s > 5.0 && f.t_s < 8.0) continue;  // a 3 s gap: the track is lost in it
        est.update(f.det, f.pose);
        for (double dt : {-0.2, -0.01, 0.0, 0.013, 0.3, 2.5}) {
          const double t = f.t_s + dt;
          const TargetTrack a = est.track(t), b = est.trackMean(t);
          ASSERT_EQ(a.status, b.status) << t;
          EXPECT_EQ(a.p_world, b.p_world) << t;
          EXPECT_EQ(a.v_world, b.v_world) << t;
          EXPECT_EQ(a.a_world, b.a_world) << t;
          EXPECT_EQ(a.model_probability, b.model_probability) << t;
          EXPECT_EQ(a.time_since_update_s, b.time_since_update_s) << t;
          EXPECT_NEAR(a.position_std_m, b.position_std_m, 1e-9 * a.position_std_m) << t;
          EXPECT_EQ(b.covariance, TargetTrack{}.covariance);
          ++compared;
          lost += a.status == TrackStatus::kLost;
        }
      }
    }
  }
  EXPECT_GT(compared, 4000);
  EXPECT_GT(lost, 100) << "the comparison must include lost tracks";
}
