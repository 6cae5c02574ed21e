#include "rmpcatch/flight/mission.hpp"

#include <cmath>

namespace rmpcatch::flight {

Trajectory waypointMission(const Vec3& start, const std::vector<Vec3>& waypoints, double speed, double hold_s,
                           double yaw, double dt) {
  Trajectory tr;
  tr.dt_s = dt;
  auto push = [&](const Vec3& p, const Vec3& v, const Vec3& a) { tr.points.push_back(trajectoryPoint(p, v, a, yaw)); };
  auto hold = [&](const Vec3& p) {
    const int n = static_cast<int>(std::lround(hold_s / dt));
    for (int i = 0; i < n; ++i) push(p, Vec3::Zero(), Vec3::Zero());
  };
  Vec3 from = start;
  hold(from);
  for (const Vec3& to : waypoints) {
    const Vec3 d = to - from;
    const double len = d.norm();
    if (len > 1e-9) {
      const double T = 1.875 * len / speed;
      const int n = static_cast<int>(std::ceil(T / dt));
      for (int i = 0; i < n; ++i) {
        // Minimum jerk: s(τ) = 10τ³ - 15τ⁴ + 6τ⁵.
        const double tau = i * dt / T;
        const double s = tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
        const double ds = 30 * tau * tau * (1 - tau) * (1 - tau) / T;
        const double dds = 60 * tau * (1 - tau) * (1 - 2 * tau) / (T * T);
        push(from + s * d, ds * d, dds * d);
      }
    }
    from = to;
    hold(from);
  }
  push(from, Vec3::Zero(), Vec3::Zero());
  return tr;
}

}  // namespace rmpcatch::flight
