#include "rmpcatch/rmp/task_maps.hpp"

#include <cmath>

namespace rmpcatch::rmp {

TaskPoint<1> DistanceMap::at(const Vec3& p_world) const {
  TaskPoint<1> t;
  const Vec3 delta = p_world - p_target_world;  // p − p_tm
  const double d = delta.norm();
  t.x(0) = d;
  if (d > 0.0) t.J = delta.transpose() / d;  // eq. 3.4; J = 0 at d = 0
  return t;
}

ImageMap ImageMap::make(const Vec3& p_target_world, double yaw_rad, double fx_px, double fy_px,
                        double min_height_m) {
  ImageMap m;
  m.p_target_world = p_target_world;
  m.cos_yaw = std::cos(yaw_rad);
  m.sin_yaw = std::sin(yaw_rad);
  m.fx_px = fx_px;
  m.fy_px = fy_px;
  m.min_height_m = min_height_m;
  return m;
}

double ImageMap::height(const Vec3& p_world) const {
  return std::fmax(p_target_world.z() - p_world.z(), min_height_m);
}

bool ImageMap::inFront(const Vec3& p_world) const {
  return p_target_world.z() - p_world.z() > min_height_m;
}

TaskPoint<2> ImageMap::at(const Vec3& p_world) const {
  TaskPoint<2> t;
  const double dx = p_target_world.x() - p_world.x();
  const double dy = p_target_world.y() - p_world.y();
  const double dz = p_target_world.z() - p_world.z();
  const bool clamped = !(dz > min_height_m);
  const double inv_dz = 1.0 / (clamped ? min_height_m : dz);
  const double bx = dx * cos_yaw + dy * sin_yaw;   // target in the yaw-only body frame
  const double by = -dx * sin_yaw + dy * cos_yaw;
  const double u = fx_px * bx * inv_dz;
  const double v = fy_px * by * inv_dz;
  t.x << u, v;
  t.J << -fx_px * cos_yaw * inv_dz, -fx_px * sin_yaw * inv_dz, clamped ? 0.0 : u * inv_dz,
      fy_px * sin_yaw * inv_dz, -fy_px * cos_yaw * inv_dz, clamped ? 0.0 : v * inv_dz;
  return t;
}

TaskPoint<1> GroundMap::at(const Vec3& p_world) const {
  TaskPoint<1> t;
  t.x(0) = p_world.z() - z_ground_m;
  t.J << 0.0, 0.0, 1.0;
  return t;
}

}  // namespace rmpcatch::rmp
