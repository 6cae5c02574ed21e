#pragma once
// Task maps of the planner (thesis §3.2.2): value and Jacobian with respect to
// the carrier position p = (x, y, z) in world frame (ENU). A map is a small
// value type; `at(p)` evaluates it, and the planner re-evaluates it at every
// integration step (the Jacobian is never frozen over the horizon).
#include <Eigen/Core>

#include "rmpcatch/rmp/rmp.hpp"

namespace rmpcatch::rmp {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

/// The value x = φ(p) and Jacobian J = ∂φ/∂p of an M-dimensional task map.
template <int M>
struct TaskPoint {
  Vec<M> x = Vec<M>::Zero();
  Jac<M, 3> J = Jac<M, 3>::Zero();
};

/// Distance to the target, eq. 3.3: d = ‖p_tm − p‖, J = (p − p_tm)ᵀ / d (3.4).
/// At d = 0 (carrier exactly at the target) the map is not differentiable;
/// there J = 0, so the leaf contributes nothing (its pullback is zero).
struct DistanceMap {
  Vec3 p_target_world = Vec3::Zero();

  TaskPoint<1> at(const Vec3& p_world) const {
    TaskPoint<1> t;
    const Vec3 delta = p_world - p_target_world;  // p − p_tm
    const double d = delta.norm();
    t.x(0) = d;
    if (d > 0.0) t.J = delta.transpose() * (1.0 / d);  // eq. 3.4; J = 0 at d = 0
    return t;
  }
};

/// Image position of the target for a carrier with zero roll and pitch and
/// yaw ψ (SPEC, thesis eq. A.12; camera = body frame, looking up):
///   b_x = (x_tm − x) cosψ + (y_tm − y) sinψ,  b_y = −(x_tm − x) sinψ + (y_tm − y) cosψ,
///   Δz = z_tm − z,  u = fx b_x / Δz,  v = fy b_y / Δz.
/// Jacobian, derived from A.12 (eq. 3.10's v row has the z-entry sign slip):
///   J = 1/Δz [ −fx cosψ  −fx sinψ  u ]
///            [  fy sinψ  −fy cosψ  v ].
/// The projection is singular at Δz = 0 and a target at or below the camera
/// plane is not visible, so the map uses Δz_eff = max(Δz, min_height_m): below
/// that height the map is the projection at the clamped height, whose z
/// derivative is zero (the z column of J is zero there). Everything stays
/// finite; the horizontal rows still point the carrier at the target.
struct ImageMap {
  Vec3 p_target_world = Vec3::Zero();
  double cos_yaw = 1.0;
  double sin_yaw = 0.0;
  double fx_px = 1140.0;
  double fy_px = 1140.0;
  double min_height_m = 0.1;

  static ImageMap make(const Vec3& p_target_world, double yaw_rad, double fx_px, double fy_px,
                       double min_height_m);

  /// Δz_eff = max(z_tm − z, min_height_m), the depth the projection uses.
  double height(const Vec3& p_world) const {
    const double dz = p_target_world.z() - p_world.z();
    return dz > min_height_m ? dz : min_height_m;
  }
  /// True when the target is above the camera by more than min_height_m
  /// (the projection is then the exact one, not the clamped one).
  bool inFront(const Vec3& p_world) const {
    return p_target_world.z() - p_world.z() > min_height_m;
  }
  // Inline: evaluated once per integration point.
  TaskPoint<2> at(const Vec3& p_world) const {
    TaskPoint<2> t;
    const double dx = p_target_world.x() - p_world.x();
    const double dy = p_target_world.y() - p_world.y();
    const double dz = p_target_world.z() - p_world.z();
    const bool clamped = !(dz > min_height_m);
    const double inv_dz = 1.0 / (clamped ? min_height_m : dz);
    const double bx = dx * cos_yaw + dy * sin_yaw;  // target in the yaw-only body frame
    const double by = -dx * sin_yaw + dy * cos_yaw;
    const double u = fx_px * bx * inv_dz;
    const double v = fy_px * by * inv_dz;
    t.x << u, v;
    t.J << -fx_px * cos_yaw * inv_dz, -fx_px * sin_yaw * inv_dz, clamped ? 0.0 : u * inv_dz,
        fy_px * sin_yaw * inv_dz, -fy_px * cos_yaw * inv_dz, clamped ? 0.0 : v * inv_dz;
    return t;
  }
};

/// The per-mode shaping of the image pullback (thesis §3.5): the z column of
/// J_uv multiplied by k (follow 0.5, catch 0, recover 2, recover distance 0).
/// Only the pullback uses it; task velocities use the unscaled J (SPEC).
inline Jac<2, 3> scaleZColumn(const Jac<2, 3>& J, double k) {
  Jac<2, 3> Js = J;
  Js.col(2) *= k;
  return Js;
}

/// Distance to the ground below the carrier, eq. 3.11: d_gnd = z − z_gnd with
/// J = [0 0 1] (eq. 3.12). z_gnd is the terrain height straight below the
/// carrier, re-read at every integration step; like the thesis, J ignores the
/// terrain slope.
struct GroundMap {
  double z_ground_m = 0.0;

  TaskPoint<1> at(const Vec3& p_world) const {
    TaskPoint<1> t;
    t.x(0) = p_world.z() - z_ground_m;
    t.J << 0.0, 0.0, 1.0;
    return t;
  }
};

}  // namespace rmpcatch::rmp
