// The designation track (estimation/designation_track.hpp): its per-axis
// constant-velocity filter against a textbook 6-state Kalman filter written
// out with matrices, and its consistency (NEES) on tracks drawn from its own
// model.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "rmpcatch/estimation/chi_square.hpp"
#include "rmpcatch/estimation/designation_track.hpp"

using namespace rmpcatch;
using estimation::DesignationTrack;
using estimation::DesignationTrackParams;

namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

// State (p, v) stacked, F = [I dt I; 0 I], Q = q [dt³/3 I, dt²/2 I; dt²/2 I, dt I], H = [I 0].
struct ReferenceKf {
  Vec6 x = Vec6::Zero();
  Mat6 P = Mat6::Zero();
  double t = 0.0;
  bool init = false;
  void update(const DesignationTrackParams& prm, double ts, const Vec3& z) {
    const double r = prm.position_std_m * prm.position_std_m;
    if (!init) {
      init = true, t = ts;
      x << z, Vec3::Zero();
      P.setZero();
      P.topLeftCorner<3, 3>() = r * Mat3::Identity();
      P.bottomRightCorner<3, 3>() = prm.initial_speed_std_mps * prm.initial_speed_std_mps * Mat3::Identity();
      return;
    }
    const double dt = ts - t, q = prm.accel_std_mps2 * prm.accel_std_mps2;
    Mat6 F = Mat6::Identity();
    F.topRightCorner<3, 3>() = dt * Mat3::Identity();
    Mat6 Q;
    Q << q * dt * dt * dt / 3 * Mat3::Identity(), q * dt * dt / 2 * Mat3::Identity(), q * dt * dt / 2 * Mat3::Identity(),
        q * dt * Mat3::Identity();
    x = F * x;
    P = F * P * F.transpose() + Q;
    Eigen::Matrix<double, 3, 6> H = Eigen::Matrix<double, 3, 6>::Zero();
    H.leftCols<3>().setIdentity();
    const Mat3 S = H * P * H.transpose() + r * Mat3::Identity();
    const Eigen::Matrix<double, 6, 3> K = P * H.transpose() * S.inverse();
    x += K * (z - H * x);
    P = (Mat6::Identity() - K * H) * P;
    t = ts;
  }
};

}  // namespace

TEST(DesignationTrack, MatchesAMatrixKalmanFilter) {
  DesignationTrackParams prm;
  prm.position_std_m = 1.5, prm.initial_speed_std_mps = 4.0, prm.accel_std_mps2 = 1.2;
  DesignationTrack trk(prm);
  ReferenceKf ref;
  EXPECT_FALSE(trk.initialised());
  std::mt19937_64 gen(7);
  std::normal_distribution<double> n;
  double t = 0.0;
  for (int i = 0; i < 12; ++i) {
    const Vec3 z(3.0 + 2.0 * t + n(gen), -1.0 + 0.5 * t + n(gen), 15.0 + n(gen));
    trk.update(t, z);
    ref.update(prm, t, z);
    ASSERT_TRUE(trk.initialised());
    EXPECT_LT((trk.position(t) - ref.x.head<3>()).norm(), 1e-12) << i;
    EXPECT_LT((trk.velocity() - ref.x.tail<3>()).norm(), 1e-12) << i;
    EXPECT_LT((trk.positionCovariance(t) - ref.P.topLeftCorner<3, 3>()).norm(), 1e-12) << i;
    // Prediction 0.3 s ahead.
    const double dt = 0.3, q = prm.accel_std_mps2 * prm.accel_std_mps2;
    const Vec3 p_ahead = ref.x.head<3>() + dt * ref.x.tail<3>();
    const double pp_ahead = ref.P(0, 0) + 2 * dt * ref.P(0, 3) + dt * dt * ref.P(3, 3) + q * dt * dt * dt / 3;
    EXPECT_LT((trk.position(t + dt) - p_ahead).norm(), 1e-12);
    EXPECT_NEAR(trk.positionCovariance(t + dt)(1, 1), pp_ahead, 1e-12);
    t += (i % 2) ? 0.5 : 0.25;  // uneven report intervals
  }
  // Mahalanobis distance: a point one predicted σ away on one axis (no extra covariance) is 1.
  const double s = std::sqrt(trk.positionCovariance(t)(0, 0));
  EXPECT_NEAR(trk.distance2(t, trk.position(t) + Vec3(s, 0, 0), Mat3::Zero()), 1.0, 1e-9);
}

TEST(DesignationTrack, IsConsistentOnTracksOfItsOwnModel) {
  // Targets with white acceleration of the filter's intensity, reports with its
  // noise: the position NEES averages 3 (3 dof) within the 99 % band of 400 runs.
  DesignationTrackParams prm;
  prm.position_std_m = 2.0, prm.initial_speed_std_mps = 3.0, prm.accel_std_mps2 = 2.0;
  const int runs = 400, reports = 20;
  const double dt = 0.5, substep = 0.005;
  std::mt19937_64 gen(2026);
  std::normal_distribution<double> n;
  double nees_sum = 0.0;
  for (int r = 0; r < runs; ++r) {
    DesignationTrack trk(prm);
    Vec3 p(0, 0, 10), v(n(gen) * prm.initial_speed_std_mps, n(gen) * prm.initial_speed_std_mps,
                        n(gen) * prm.initial_speed_std_mps);
    double t = 0.0;
    for (int k = 0; k < reports; ++k) {
      trk.update(t, p + prm.position_std_m * Vec3(n(gen), n(gen), n(gen)));
      // White acceleration, discretised finely.
      for (int s = 0; s < static_cast<int>(dt / substep + 0.5); ++s) {
        const Vec3 a = prm.accel_std_mps2 / std::sqrt(substep) * Vec3(n(gen), n(gen), n(gen));
        p += v * substep + 0.5 * a * substep * substep;
        v += a * substep;
      }
      t += dt;
    }
    // NEES of the prediction to the next report time against the truth there.
    nees_sum += trk.distance2(t, p, Mat3::Zero());
  }
  const double mean = nees_sum / runs;
  const double lo = estimation::chiSquareQuantile(0.005, 3.0 * runs) / runs;
  const double hi = estimation::chiSquareQuantile(0.995, 3.0 * runs) / runs;
  EXPECT_GT(mean, lo);
  EXPECT_LT(mean, hi);
}
