#pragma once
// The built-in waypoint mission (pilot: waypoints): straight legs between
// waypoints flown with a minimum-jerk profile, so position, velocity and
// acceleration are smooth and the acceleration feed-forward is exact.
#include <vector>

#include "rmpcatch/common/types.hpp"

namespace rmpcatch::flight {

/// The whole mission as one trajectory sampled every dt_s: from `start` through
/// each waypoint, each leg lasting 1.875 * length / cruise speed (the minimum-jerk
/// peak speed is 1.875 x the mean), holding hold_s at every waypoint.
Trajectory waypointMission(const Vec3& start, const std::vector<Vec3>& waypoints, double cruise_speed_mps,
                           double hold_s, double yaw_rad, double dt_s = 0.01);

}  // namespace rmpcatch::flight
