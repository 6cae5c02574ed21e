// The measurement model against the project's own camera chain: the world point
// from a detection, and the noise model against perception's SPEC noise.
#include <gtest/gtest.h>

#include <cmath>

#include "rmpcatch/common/camera_model.hpp"
#include "rmpcatch/estimation/measurement.hpp"
#include "rmpcatch/estimation/motion_model.hpp"
#include "rmpcatch/perception/analytic_detector.hpp"
#include "rmpcatch/perception/noise.hpp"

using namespace rmpcatch;
using namespace rmpcatch::estimation;

TEST(Measurement, ADetectionBackProjectsToTheTargetThroughTheTiltedCamera) {
  const CameraModel cam(CameraIntrinsics{});
  const perception::AnalyticDetector det(cam, perception::ValidityParams{}, perception::TargetGeometry{});
  CarrierState pose;
  pose.p_world = Vec3(1.0, -2.0, 10.0);
  pose.q_world_body = Quat(Eigen::AngleAxisd(0.7, Vec3::UnitZ()) * Eigen::AngleAxisd(0.15, Vec3::UnitX()) *
                           Eigen::AngleAxisd(-0.1, Vec3::UnitY()));
  const Vec3 target(2.5, -1.0, 17.0);
  const Detection d = det.detect(pose, target, 1.0);
  ASSERT_TRUE(d.valid);
  const PositionMeasurement z = positionMeasurement(d, pose, CameraIntrinsics{});
  EXPECT_LT((z.z_world - target).norm(), 1e-9);
  EXPECT_LT((z.p_cam - cameraFromWorld(pose, target)).norm(), 1e-9);
  EXPECT_EQ(z.t_s, 1.0);
}

TEST(Measurement, NoiseStdsEqualPerceptionsSpecFormulas) {
  // The estimation layer may not include perception: the formulas are written
  // twice, and this test keeps the two equal.
  const perception::NoiseParams pn;
  const SensorNoiseModel en;
  for (double z : {2.0, 5.0, 7.5, 10.0, 15.0, 25.0}) {
    EXPECT_DOUBLE_EQ(lateralNoiseStdM(en, 1140.0, z), perception::lateralNoiseStdM(pn, 1140.0, z)) << z;
    EXPECT_DOUBLE_EQ(depthNoiseStdM(en, 1140.0, z), perception::depthNoiseStdM(pn, 1140.0, z)) << z;
  }
}

TEST(Measurement, NoiseGainReproducesTheCovarianceOfPerceptionsNoise) {
  // A still target seen off-axis at 8 m: the sample covariance of the noisy
  // camera-frame points over a long run equals N Nᵀ within 5 % (200 000 frames,
  // ~6 700 correlation times).
  const CameraModel cam(CameraIntrinsics{});
  perception::GaussMarkovNoise noise(perception::NoiseParams{}, cam, 21);
  const Vec3 p_cam(1.5, -1.0, 8.0);
  const Eigen::Vector2d uv = cam.project(p_cam);
  Mat3 C = Mat3::Zero();
  Vec3 mean = Vec3::Zero();
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const Detection d = noise.apply(Detection{k / 30.0, uv.x(), uv.y(), p_cam.norm(), true});
    const Vec3 e = backProjectPinhole(CameraIntrinsics{}, Eigen::Vector2d(d.u_px, d.v_px), d.d_m) - p_cam;
    mean += e;
    C += e * e.transpose();
  }
  mean /= n;
  C = C / n - mean * mean.transpose();
  const Mat3 N = noiseGainCamera(SensorNoiseModel{}, 1140.0, p_cam);
  const Mat3 model = N * N.transpose();
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(C(i, i), model(i, i), 0.05 * model(i, i)) << "axis " << i;
  }
  // The depth error moves the point along its ray: x–z correlation as modelled.
  EXPECT_NEAR(C(0, 2), model(0, 2), 0.07 * model(0, 2));
}

TEST(MotionModel, NoiseStatesFollowTheExactGaussMarkovDiscretisation) {
  Eigen::Matrix<double, 12, 12> F, Q;
  stateTransition(MotionModelParams{}, 1.0 / 30.0, 0.0025, 0.5, F, Q);
  const double a = std::exp(-1.0 / 15.0);
  EXPECT_DOUBLE_EQ(F(9, 9), a);
  EXPECT_DOUBLE_EQ(Q(9, 9), 1.0 - a * a);
  EXPECT_DOUBLE_EQ(F(0, 3), 1.0 / 30.0);  // p += v dt
  // dt = 0 changes nothing.
  stateTransition(MotionModelParams{}, 0.0, 0.0025, 0.5, F, Q);
  EXPECT_EQ(F, (Eigen::Matrix<double, 12, 12>::Identity()));
  EXPECT_EQ(Q, (Eigen::Matrix<double, 12, 12>::Zero()));
}

TEST(MotionModel, ConstantAccelerationProcessNoiseIsTheWhiteJerkIntegral) {
  MotionModelParams m;
  m.kind = MotionModelKind::kConstantAcceleration;
  m.process_noise_psd = 2.0;
  Eigen::Matrix3d F1, Q1;
  const double dt = 0.1;
  axisTransition(m, dt, 0.0, F1, Q1);
  // Q = ∫₀^dt e^{Aτ} L q Lᵀ e^{Aᵀτ} dτ with e^{Aτ} L = (τ²/2, τ, 1): midpoint rule, fine grid.
  Eigen::Matrix3d Qn = Eigen::Matrix3d::Zero();
  const int steps = 20000;
  for (int i = 0; i < steps; ++i) {
    const double t = (i + 0.5) * dt / steps;
    const Eigen::Vector3d g(0.5 * t * t, t, 1.0);
    Qn += m.process_noise_psd * g * g.transpose() * (dt / steps);
  }
  EXPECT_LT((Qn - Q1).norm(), 1e-8 * Q1.norm() + 1e-12);
  EXPECT_DOUBLE_EQ(F1(0, 2), 0.5 * dt * dt);
}

TEST(Measurement, PoseNoiseAddsPositionAndAttitudeCovariance) {
  // Hand-derived: position std s_p adds s_p² I; attitude std s_a adds
  // s_a² (|p|² I − p pᵀ), e.g. for p on the optical axis: s_a² z² in x and y, 0 in z.
  SensorNoiseModel base;
  SensorNoiseModel posed = base;
  posed.pose_position_std_m = 0.02;
  posed.pose_attitude_std_rad = 0.01;
  const Vec3 p(0, 0, 10);
  const Mat3 d = whiteNoiseCovCamera(posed, 1140, p) - whiteNoiseCovCamera(base, 1140, p);
  EXPECT_NEAR(d(0, 0), 0.02 * 0.02 + 0.01 * 0.01 * 100, 1e-15);
  EXPECT_NEAR(d(1, 1), 0.02 * 0.02 + 0.01 * 0.01 * 100, 1e-15);
  EXPECT_NEAR(d(2, 2), 0.02 * 0.02, 1e-15);
  EXPECT_NEAR(d(0, 1), 0.0, 1e-15);
  // Off-axis: the attitude part has no component along p.
  posed.pose_position_std_m = 0.0;
  const Vec3 q(3, -4, 12);
  const Mat3 e = whiteNoiseCovCamera(posed, 1140, q) - whiteNoiseCovCamera(base, 1140, q);
  EXPECT_NEAR(q.normalized().dot(e * q.normalized()), 0.0, 1e-15);
  EXPECT_NEAR(e.trace(), 2 * 0.01 * 0.01 * q.squaredNorm(), 1e-14);
  // Off by default: bit-identical to the SPEC model.
  EXPECT_EQ(whiteNoiseCovCamera(base, 1140, q), whiteNoiseCovCamera(SensorNoiseModel{}, 1140, q));
}
