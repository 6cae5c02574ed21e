#include "rmpcatch/common/types.hpp"

#include <algorithm>
#include <cmath>

namespace rmpcatch {

TrajectoryPoint Trajectory::sample(double t_s) const {
  if (points.empty()) return TrajectoryPoint{};
  const double s = (t_s - t_start_s) / dt_s;
  if (!(s > 0.0)) return points.front();  // also catches NaN
  const auto last = static_cast<double>(points.size() - 1);
  if (s > last + 1e-9) {
    // Past the end the carrier holds the last position: zero velocity and
    // acceleration, or it would chase a velocity while pinned to a point.
    TrajectoryPoint hold = points.back();
    if (points.size() > 1) {
      hold.v_world.setZero();
      hold.a_world.setZero();
    }
    return hold;
  }
  if (s >= last) return points.back();  // at the last point (up to rounding of t)
  const auto i = static_cast<std::size_t>(std::floor(s));
  const double w = s - static_cast<double>(i);
  const TrajectoryPoint& a = points[i];
  const TrajectoryPoint& b = points[i + 1];
  TrajectoryPoint out;
  out.p_world = (1.0 - w) * a.p_world + w * b.p_world;
  out.v_world = (1.0 - w) * a.v_world + w * b.v_world;
  out.a_world = (1.0 - w) * a.a_world + w * b.a_world;
  // Interpolate yaw along the shorter arc.
  const double dyaw = std::remainder(b.yaw_rad - a.yaw_rad, 2.0 * M_PI);
  out.yaw_rad = a.yaw_rad + w * dyaw;
  return out;
}

Trajectory holdTrajectory(const Vec3& p_world, double yaw_rad, double t_start_s) {
  Trajectory tr;
  tr.t_start_s = t_start_s;
  tr.points.push_back(trajectoryPoint(p_world, Vec3::Zero(), Vec3::Zero(), yaw_rad));
  return tr;
}

Trajectory brakingTrajectory(const Vec3& p0, const Vec3& v0, double yaw_rad, double t_start_s, double decel_mps2) {
  Trajectory tr = holdTrajectory(p0, yaw_rad, t_start_s);
  const double speed = v0.norm();
  if (speed < 1e-6) return tr;
  const Vec3 u = v0 / speed;
  const double T = speed / decel_mps2;
  const int n = static_cast<int>(std::ceil(T / tr.dt_s));
  tr.points.clear();
  for (int i = 0; i <= n; ++i) {
    const double t = std::min(static_cast<double>(i) * tr.dt_s, T);
    const Vec3 a = i < n ? Vec3(-decel_mps2 * u) : Vec3::Zero();
    tr.points.push_back(trajectoryPoint(p0 + v0 * t - 0.5 * decel_mps2 * t * t * u, v0 - decel_mps2 * t * u, a, yaw_rad));
  }
  return tr;
}

}  // namespace rmpcatch
