#pragma once
// Monte Carlo consistency statistics of the estimator on synthetic tracks.
#include <cstdio>
#include <string>
#include <vector>

#include "estimation/synthetic_tracks.hpp"
#include "rmpcatch/estimation/chi_square.hpp"

namespace rmpcatch::test {

struct McStats {
  int runs = 0;
  double nees_pv = 0.0;      ///< mean NEES of (p, v), 6 dof, over runs and frames
  double nees_p = 0.0;       ///< position only, 3 dof
  double nees_v = 0.0;       ///< velocity only, 3 dof
  double nis = 0.0;          ///< mean NIS of accepted updates, 3 dof
  std::size_t nis_count = 0;
  double rmse_p_m = 0.0;
  double rmse_v_m_s = 0.0;
  double meas_rmse_m = 0.0;  ///< the raw back-projected detections' position error
  double frac_steps_in_band = 0.0;  ///< per-frame N-run mean NEES(p, v) inside the band
  double band_lo = 0.0, band_hi = 0.0;           ///< 95 % band of an N-run mean of NEES(p, v)
  double nis_band_lo = 0.0, nis_band_hi = 0.0;   ///< 95 % band of the mean NIS (its count)
  double max_step_nees = 0.0;
  std::uint64_t gated = 0, initialisations = 0;

  std::string str() const {
    char buf[640];
    std::snprintf(buf, sizeof buf,
                  "runs %d  NEES(p,v) %.3f [band %.3f, %.3f]  NEES(p) %.3f  NEES(v) %.3f  "
                  "NIS %.3f [band %.3f, %.3f]  steps in band %.1f %%  max step NEES %.2f  "
                  "RMSE p %.3f m (raw %.3f m)  v %.3f m/s  gated %llu  inits %llu",
                  runs, nees_pv, band_lo, band_hi, nees_p, nees_v, nis, nis_band_lo, nis_band_hi,
                  100.0 * frac_steps_in_band, max_step_nees, rmse_p_m, meas_rmse_m, rmse_v_m_s,
                  static_cast<unsigned long long>(gated), static_cast<unsigned long long>(initialisations));
    return buf;
  }
};

/// Runs `runs` seeded tracks; statistics over frames with t >= t_from_s.
inline McStats monteCarlo(const TrackSpec& spec, const estimation::EstimatorParams& params, int runs,
                          std::uint64_t seed0, double t_from_s = 1.0,
                          double noise_tau_s = 0.5, bool carrier_still = false) {
  McStats st;
  st.runs = runs;
  std::vector<double> step_sum;
  double sum_pv = 0, sum_p = 0, sum_v = 0, se_p = 0, se_v = 0, se_meas = 0, sum_nis = 0;
  std::size_t n = 0, n_meas = 0;
  for (int r = 0; r < runs; ++r) {
    const std::vector<Frame> frames = makeFrames(spec, seed0 + static_cast<std::uint64_t>(r), true, noise_tau_s, carrier_still);
    estimation::TargetEstimator est(params, CameraIntrinsics{});
    if (step_sum.empty()) step_sum.assign(frames.size(), 0.0);
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const Frame& f = frames[k];
      const auto res = est.update(f.det, f.pose);
      if (res == estimation::UpdateResult::kAccepted && f.t_s >= t_from_s) {
        sum_nis += est.lastNis();
        ++st.nis_count;
      }
      if (f.det.valid && f.t_s >= t_from_s) {
        const Vec3 z = estimation::positionMeasurement(f.det, f.pose, CameraIntrinsics{}).z_world;
        se_meas += (z - f.p_true).squaredNorm();
        ++n_meas;
      }
      const estimation::TargetTrack tr = est.track(f.t_s);
      if (!tr.valid() || f.t_s < t_from_s) continue;
      const double e = neesPV(tr, f.p_true, f.v_true);
      const Mat3 Pp = tr.covariance.block<3, 3>(0, 0), Pv = tr.covariance.block<3, 3>(3, 3);
      const Vec3 ep = tr.p_world - f.p_true, ev = tr.v_world - f.v_true;
      sum_pv += e;
      sum_p += ep.dot(Pp.ldlt().solve(ep));
      sum_v += ev.dot(Pv.ldlt().solve(ev));
      se_p += ep.squaredNorm();
      se_v += ev.squaredNorm();
      if (k < step_sum.size()) step_sum[k] += e;
      ++n;
    }
    st.gated += est.counters().gated;
    st.initialisations += est.counters().initialisations;
  }
  st.nees_pv = sum_pv / n;
  st.nees_p = sum_p / n;
  st.nees_v = sum_v / n;
  st.nis = st.nis_count ? sum_nis / st.nis_count : 0.0;
  st.rmse_p_m = std::sqrt(se_p / n);
  st.rmse_v_m_s = std::sqrt(se_v / n);
  st.meas_rmse_m = std::sqrt(se_meas / std::max<std::size_t>(1, n_meas));
  // An N-run average of a 6-dof NEES is chi-square(6N)/N when the filter is
  // consistent; the band is its 2.5 % and 97.5 % quantiles.
  st.band_lo = estimation::chiSquareQuantile(0.025, 6.0 * runs) / runs;
  st.band_hi = estimation::chiSquareQuantile(0.975, 6.0 * runs) / runs;
  st.nis_band_lo = estimation::chiSquareQuantile(0.025, 3.0 * runs) / runs;
  st.nis_band_hi = estimation::chiSquareQuantile(0.975, 3.0 * runs) / runs;
  std::size_t in = 0, steps = 0;
  for (std::size_t k = 0; k < step_sum.size(); ++k) {
    if (k / spec.camera_rate_hz < t_from_s) continue;
    const double m = step_sum[k] / runs;
    st.max_step_nees = std::max(st.max_step_nees, m);
    ++steps;
    if (m >= st.band_lo && m <= st.band_hi) ++in;
  }
  st.frac_steps_in_band = steps ? static_cast<double>(in) / steps : 0.0;
  return st;
}

}  // namespace rmpcatch::test
