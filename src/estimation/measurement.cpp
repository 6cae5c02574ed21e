#include "rmpcatch/estimation/measurement.hpp"

#include <cmath>
#include <limits>

#include "rmpcatch/common/camera_model.hpp"

namespace rmpcatch::estimation {

double lateralNoiseStdM(const SensorNoiseModel& m, double f, double z) { return std::fabs(z) * m.std_px / f; }

double depthNoiseStdM(const SensorNoiseModel& m, double f, double z) {
  const double az = std::fabs(z);
  if (!(az > 0.0)) return 0.0;
  const double D = m.target_size_m;
  return std::fabs(D * f / (m.size_error_px + f * D / az) - az);
}

Mat3 noiseGainCamera(const SensorNoiseModel& m, double f, const Vec3& p_cam) {
  const double s_xy = lateralNoiseStdM(m, f, p_cam.z());
  const double s_z = depthNoiseStdM(m, f, p_cam.z());
  Mat3 N = Mat3::Zero();
  N(0, 0) = s_xy;
  N(1, 1) = s_xy;
  N.col(2) = s_z * p_cam / p_cam.z();  // the depth error moves the point along its ray
  return N;
}

Mat3 whiteNoiseCovCamera(const SensorNoiseModel& m, double f, const Vec3& p_cam) {
  const double s_xy = std::fabs(p_cam.z()) * m.white_std_px / f;
  const double s_z = m.white_depth_fraction * depthNoiseStdM(m, f, p_cam.z());
  Mat3 N = Mat3::Zero();
  N(0, 0) = s_xy;
  N(1, 1) = s_xy;
  N.col(2) = s_z * p_cam / p_cam.z();
  // A floor keeps the covariance positive definite when both white terms are 0.
  Mat3 W = N * N.transpose() + 1e-10 * Mat3::Identity();
  if (m.pose_position_std_m > 0.0 || m.pose_attitude_std_rad > 0.0) {
    // Pose error: position, isotropic; attitude δθ ~ N(0, σ² I) moves p by δθ × p,
    // whose covariance is σ² (|p|² I − p pᵀ).
    const double sp = m.pose_position_std_m, sa = m.pose_attitude_std_rad;
    W += sp * sp * Mat3::Identity() + sa * sa * (p_cam.squaredNorm() * Mat3::Identity() - p_cam * p_cam.transpose());
  }
  return W;
}

PositionMeasurement positionMeasurement(const Detection& det, const CarrierState& pose, const CameraIntrinsics& k) {
  PositionMeasurement out;
  out.t_s = det.t_s;
  out.p_cam = backProjectPinhole(k, Eigen::Vector2d(det.u_px, det.v_px), det.d_m);
  out.camera_p_world = pose.p_world;
  out.R_world_cam = pose.q_world_body.normalized().toRotationMatrix();
  out.z_world = out.camera_p_world + out.R_world_cam * out.p_cam;
  return out;
}

double associationDistance2(const Vec3& p_pred, const Mat3& P_pp, const Detection& det, const CarrierState& pose,
                            const CameraIntrinsics& k, const SensorNoiseModel& m) {
  const PositionMeasurement z = positionMeasurement(det, pose, k);
  if (!(z.p_cam.z() > 0.0) || !z.z_world.allFinite()) return std::numeric_limits<double>::infinity();
  const Mat3 N = z.R_world_cam * noiseGainCamera(m, k.fx_px, z.p_cam);
  const Mat3 S = P_pp + N * N.transpose() + z.R_world_cam * whiteNoiseCovCamera(m, k.fx_px, z.p_cam) * z.R_world_cam.transpose();
  const Vec3 nu = z.z_world - p_pred;
  return nu.dot(S.ldlt().solve(nu));
}

}  // namespace rmpcatch::estimation
