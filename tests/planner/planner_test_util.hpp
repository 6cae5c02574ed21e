#pragma once
// Helpers shared by the planner tests: an independent camera model for making
// detections, and random attitudes.
#include <cmath>
#include <random>

#include "rmpcatch/common/types.hpp"

namespace rmpcatch::planner::testing {

/// The detection the real (tilted) camera makes of a world point: body frame =
/// camera frame, looking along body +z; u = fx xb/zb, v = fy yb/zb, d = ‖p_b‖.
inline Detection detect(const CarrierState& s, const Vec3& p_target_world,
                        const CameraIntrinsics& cam, double t_s = 0.0) {
  const Vec3 p_body = s.q_world_body.conjugate() * (p_target_world - s.p_world);
  Detection d;
  d.t_s = t_s;
  d.u_px = cam.fx_px * p_body.x() / p_body.z();
  d.v_px = cam.fy_px * p_body.y() / p_body.z();
  d.d_m = p_body.norm();
  d.valid = p_body.z() > 0.0;
  return d;
}

/// yaw about world z, then pitch about y, then roll about x (ZYX).
inline Quat attitude(double yaw, double pitch, double roll) {
  return Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
              Eigen::AngleAxisd(roll, Vec3::UnitX()));
}

inline Quat randomAttitude(std::mt19937_64& rng, double max_tilt_rad) {
  std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
  std::uniform_real_distribution<double> tilt(-max_tilt_rad, max_tilt_rad);
  return attitude(yaw(rng), tilt(rng), tilt(rng));
}

/// A hovering carrier at p with attitude q.
inline CarrierState carrierAt(const Vec3& p, const Quat& q = Quat::Identity(),
                              const Vec3& v = Vec3::Zero()) {
  CarrierState s;
  s.p_world = p;
  s.v_world = v;
  s.q_world_body = q;
  return s;
}

}  // namespace rmpcatch::planner::testing
