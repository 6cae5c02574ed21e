#include "rmpcatch/perception/gimbal.hpp"

#include <algorithm>
#include <cmath>

namespace rmpcatch::perception {

const char* gimbalParamsError(const GimbalParams& p) {
  if (!(p.max_angle_rad > 0.0 && p.max_angle_rad <= M_PI / 2.0)) return "max_angle must be in (0, 90] deg";
  if (!(p.rate_rad_s > 0.0 && std::isfinite(p.rate_rad_s))) return "rate must be > 0";
  return "";
}

namespace {

// The unit vector at angle `angle` from +z towards the horizontal direction of `d`.
Vec3 onCone(const Vec3& d, double angle) {
  Vec3 h(d.x(), d.y(), 0.0);
  const double n = h.norm();
  if (n < 1e-12) return Vec3::UnitZ();
  return std::cos(angle) * Vec3::UnitZ() + std::sin(angle) * (h / n);
}

}  // namespace

void Gimbal::point(const Quat& q_world_body, const Vec3& aim_world, double dt_s) {
  const double n = aim_world.norm();
  if (!(n > 1e-12) || !std::isfinite(n)) return;
  Vec3 goal = q_world_body.conjugate() * (aim_world / n);
  const double goal_angle = std::acos(std::clamp(goal.z(), -1.0, 1.0));
  if (goal_angle > p_.max_angle_rad) goal = onCone(goal, p_.max_angle_rad);
  const double turn = std::acos(std::clamp(axis_.dot(goal), -1.0, 1.0));
  const double step = p_.rate_rad_s * std::max(dt_s, 0.0);
  if (turn <= step) {
    axis_ = goal;
    return;
  }
  // Along the great circle from axis_ to goal (both within the cone, which is
  // convex on the sphere for angles <= 90 deg, so the path stays inside it).
  Vec3 ortho = goal - axis_.dot(goal) * axis_;
  const double on = ortho.norm();
  if (on < 1e-12) return;  // antipodal: cannot happen inside a cone of <= 90 deg
  axis_ = (std::cos(step) * axis_ + std::sin(step) * (ortho / on)).normalized();
}

Quat Gimbal::mount() const { return Quat::FromTwoVectors(Vec3::UnitZ(), axis_); }

double Gimbal::angle() const { return std::acos(std::clamp(axis_.z(), -1.0, 1.0)); }

}  // namespace rmpcatch::perception
