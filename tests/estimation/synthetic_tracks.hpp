#pragma once
// Synthetic target tracks for the estimator's tests: a kinematic target (the
// SPEC paths: straight, heading random walk, a sudden 90° turn), a carrier that
// follows it 5–10 m below with a lag, tilt and yaw, and the project's own
// camera chain (perception::AnalyticDetector, then perception::GaussMarkovNoise
// with the SPEC defaults) at 30 Hz. Everything is seeded.
#include <cmath>
#include <cstdint>
#include <vector>

#include "rmpcatch/common/camera_model.hpp"
#include "rmpcatch/common/rng.hpp"
#include "rmpcatch/estimation/target_estimator.hpp"
#include "rmpcatch/perception/analytic_detector.hpp"
#include "rmpcatch/perception/noise.hpp"

namespace rmpcatch::test {

enum class PathKind {
  kStraight,
  kRandomWalk,         ///< SPEC random path
  kTurn90,             ///< level, heading +90° at once at turn_time_s
  kWhiteAcceleration,  ///< v += white acceleration of PSD white_accel_psd per axis (a CV model's truth)
};

struct TrackSpec {
  PathKind kind = PathKind::kStraight;
  double speed_mps = 2.0;
  double duration_s = 20.0;
  double camera_rate_hz = 30.0;
  double turn_time_s = 8.0;  ///< kTurn90: the heading jumps by 90° here
  double white_accel_psd = 0.3;  ///< kWhiteAcceleration, m²/s³
};

/// Truth at 0.01 s steps, velocity piecewise constant (as sim::TargetPath).
struct TruthPath {
  double dt_s = 0.01;
  std::vector<Vec3> p, v;
  Vec3 position(double t) const {
    const std::size_t k = std::min(p.size() - 1, static_cast<std::size_t>(std::floor(t / dt_s + 1e-9)));
    return p[k] + v[k] * (t - static_cast<double>(k) * dt_s);
  }
  Vec3 velocity(double t) const {
    const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(std::floor(t / dt_s + 1e-9)));
    return v[k];
  }
};

inline Vec3 direction(double phi, double theta) {
  return Vec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
}

inline TruthPath makeTruth(const TrackSpec& spec, Rng& rng) {
  TruthPath path;
  const int n = static_cast<int>(std::ceil(spec.duration_s / path.dt_s)) + 2;
  double phi = rng.uniform(0.0, 2.0 * M_PI);
  double theta = spec.kind == PathKind::kTurn90 ? 0.5 * M_PI : rng.uniform(M_PI / 3.0, 2.0 * M_PI / 3.0);
  Vec3 p(rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0), 20.0);
  const double d2r = M_PI / 180.0;
  for (int k = 0; k < n; ++k) {
    const double t = k * path.dt_s;
    if (spec.kind == PathKind::kRandomWalk) {  // SPEC random path
      phi += rng.uniform(-1.5 * d2r, 1.5 * d2r);
      theta += rng.uniform(-1.0 * d2r, 1.0 * d2r);
      theta = std::min(2.0 * M_PI / 3.0, std::max(M_PI / 3.0, theta));
    }
    const double heading = spec.kind == PathKind::kTurn90 && t >= spec.turn_time_s ? phi + 0.5 * M_PI : phi;
    Vec3 v = spec.speed_mps * direction(heading, theta);
    if (spec.kind == PathKind::kWhiteAcceleration) {
      if (k > 0) {
        const double s = std::sqrt(spec.white_accel_psd * path.dt_s);
        v = path.v.back() + Vec3(s * rng.normal(), s * rng.normal(), s * rng.normal());
      }
    }
    path.p.push_back(p);
    path.v.push_back(v);
    p += v * path.dt_s;
  }
  return path;
}

/// The carrier follows the target `height_m` below with a first-order lag on
/// the horizontal position, rolls and pitches a few degrees and yaws slowly.
struct CarrierMotion {
  double height_m = 7.0;
  double lag_s = 0.4;
  double tilt_amp_rad = 5.0 * M_PI / 180.0;
  double yaw0_rad = 0.0;
  double yaw_rate_radps = 0.1;
};

/// One camera frame: what the estimator is given and the truth at frame time.
struct Frame {
  double t_s = 0.0;
  Detection det;            ///< noisy, as the flight would deliver it
  CarrierState pose;        ///< carrier pose at t_s
  Vec3 p_true = Vec3::Zero();
  Vec3 v_true = Vec3::Zero();
};

inline std::vector<Frame> makeFrames(const TrackSpec& spec, std::uint64_t seed, bool noise_on = true,
                                     double noise_tau_s = 0.5, bool carrier_still = false) {
  Rng rng(deriveSeed(seed, 1));
  const TruthPath truth = makeTruth(spec, rng);
  CarrierMotion cm;
  cm.height_m = rng.uniform(5.0, 10.0);
  cm.yaw0_rad = rng.uniform(-M_PI, M_PI);
  const double tilt_phase = rng.uniform(0.0, 2.0 * M_PI);
  const CameraModel camera(CameraIntrinsics{});
  const perception::AnalyticDetector detector(camera, perception::ValidityParams{}, perception::TargetGeometry{});
  perception::NoiseParams np;
  np.enabled = noise_on;
  np.correlation_time_s = noise_tau_s;
  if (carrier_still) {
    cm.tilt_amp_rad = 0.0;
    cm.yaw_rate_radps = 0.0;
  }
  perception::GaussMarkovNoise noise(np, camera, deriveSeed(seed, 2));

  std::vector<Frame> frames;
  Vec3 c = truth.p.front() - Vec3(0, 0, cm.height_m);
  const double dt = 0.01;
  double next_frame = 0.0;
  for (std::size_t k = 0; k + 1 < truth.p.size(); ++k) {
    const double t = k * dt;
    // Frames falling inside this 0.01 s step, carrier advanced to them.
    while (next_frame < t + dt - 1e-12 && next_frame <= spec.duration_s) {
      Frame f;
      f.t_s = next_frame;
      f.p_true = truth.position(next_frame);
      f.v_true = truth.velocity(next_frame);
      const Vec3 c_now = c + (Vec3(f.p_true.x(), f.p_true.y(), 0) - Vec3(c.x(), c.y(), 0)) * ((next_frame - t) / cm.lag_s);
      f.pose.p_world = Vec3(c_now.x(), c_now.y(), f.p_true.z() - cm.height_m);
      const double roll = cm.tilt_amp_rad * std::sin(2.0 * M_PI * 0.5 * next_frame + tilt_phase);
      const double pitch = cm.tilt_amp_rad * std::cos(2.0 * M_PI * 0.3 * next_frame + tilt_phase);
      const double yaw = cm.yaw0_rad + cm.yaw_rate_radps * next_frame;
      f.pose.q_world_body = Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
                                 Eigen::AngleAxisd(roll, Vec3::UnitX()));
      f.det = noise.apply(detector.detect(f.pose, f.p_true, next_frame));
      frames.push_back(f);
      next_frame = static_cast<double>(frames.size()) / spec.camera_rate_hz;
    }
    const Vec3 p_next = truth.p[k + 1];
    c += (Vec3(p_next.x(), p_next.y(), 0) - Vec3(c.x(), c.y(), 0)) * (dt / cm.lag_s);
  }
  return frames;
}

/// Normalised estimation error squared of (p, v) against the truth (6 dof).
inline double neesPV(const estimation::TargetTrack& tr, const Vec3& p, const Vec3& v) {
  Eigen::Matrix<double, 6, 1> e;
  e << tr.p_world - p, tr.v_world - v;
  const Eigen::Matrix<double, 6, 6> P = tr.covariance.topLeftCorner<6, 6>();
  return e.dot(P.ldlt().solve(e));
}

}  // namespace rmpcatch::test
