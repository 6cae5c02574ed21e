#pragma once
// Value types shared by every layer: the carrier's state, a planned trajectory,
// a detection and the camera's intrinsics. Frames: world = ENU, z up; body =
// x forward, y left, z up (the camera is the body frame, looking along body +z).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace rmpcatch {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

/// Rigid-body state of the carrier as the controller and planner see it.
struct CarrierState {
  Vec3 p_world = Vec3::Zero();
  Vec3 v_world = Vec3::Zero();
  Quat q_world_body = Quat::Identity();  ///< rotates body vectors into world
  Vec3 omega_body = Vec3::Zero();        ///< angular velocity in body frame, rad/s
};

/// One point of a reference trajectory (world frame).
struct TrajectoryPoint {
  Vec3 p_world = Vec3::Zero();
  Vec3 v_world = Vec3::Zero();
  Vec3 a_world = Vec3::Zero();
  double yaw_rad = 0.0;
};

/// Time-stamped points at a fixed spacing: point i is at t_start_s + i * dt_s.
/// `sample` interpolates linearly between points; past the end it holds the last
/// position at rest (zero velocity and acceleration), before the start the first point.
struct Trajectory {
  double t_start_s = 0.0;
  double dt_s = 0.01;
  std::vector<TrajectoryPoint> points;

  bool empty() const { return points.empty(); }
  double duration_s() const {
    return points.empty() ? 0.0 : dt_s * static_cast<double>(points.size() - 1);
  }
  TrajectoryPoint sample(double t_s) const;
};

/// A trajectory point from its parts (world frame).
inline TrajectoryPoint trajectoryPoint(const Vec3& p_world, const Vec3& v_world, const Vec3& a_world, double yaw_rad) {
  TrajectoryPoint pt;
  pt.p_world = p_world;
  pt.v_world = v_world;
  pt.a_world = a_world;
  pt.yaw_rad = yaw_rad;
  return pt;
}

/// A single trajectory point held forever (e.g. hover at a position).
Trajectory holdTrajectory(const Vec3& p_world, double yaw_rad, double t_start_s = 0.0);

/// From p0 at v0, decelerating at `decel_mps2` along −v0 to rest, then holding
/// there (points every 0.01 s; a hold when v0 is zero).
Trajectory brakingTrajectory(const Vec3& p0, const Vec3& v0, double yaw_rad, double t_start_s, double decel_mps2);

/// Pinhole intrinsics in the thesis convention: principal point at the image
/// centre (u0 = v0 = 0), u along body +x, v along body +y.
struct CameraIntrinsics {
  int width_px = 2048;
  int height_px = 1536;
  double fx_px = 1140.0;
  double fy_px = 1140.0;
};

/// What a detector reports about the target in one camera frame, in the real
/// (tilted) camera: image position relative to the image centre and distance.
struct Detection {
  double t_s = 0.0;   ///< time of the frame the detection was made from
  double u_px = 0.0;
  double v_px = 0.0;
  double d_m = 0.0;
  bool valid = false;
};

}  // namespace rmpcatch
