#include "rmpcatch/flight/point_mass.hpp"

namespace rmpcatch::flight {

void rolloutPointMass(double t_start_s, const Vec3& p_world, const Vec3& v_world, double yaw_rad, int n_points,
                      double dt_s, const AccelerationLaw& law, Trajectory& out) {
  out.t_start_s = t_start_s;
  out.dt_s = dt_s;
  out.points.resize(static_cast<std::size_t>(n_points));
  Vec3 p = p_world, v = v_world;
  for (int i = 0; i < n_points; ++i) {
    const Vec3 a = law(t_start_s + i * dt_s, p, v);
    TrajectoryPoint& tp = out.points[static_cast<std::size_t>(i)];
    tp.p_world = p, tp.v_world = v, tp.a_world = a, tp.yaw_rad = yaw_rad;
    v += dt_s * a;
    p += dt_s * v;
  }
}

}  // namespace rmpcatch::flight
