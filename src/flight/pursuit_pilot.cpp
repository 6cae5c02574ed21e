#include "rmpcatch/flight/pursuit_pilot.hpp"

#include <cmath>

#include "rmpcatch/common/camera_model.hpp"
#include "rmpcatch/planner/planner.hpp"

namespace rmpcatch::flight {

std::unique_ptr<Pilot> makePursuitPilot(const FlightParams& params) { return std::make_unique<PursuitPilot>(params); }

PursuitPilot::PursuitPilot(const FlightParams& params) : p_(params.pilot.pursuit), camera_(params.perception.intrinsics) {}

void PursuitPilot::reset(const PilotSetup& setup) {
  camera_ = setup.camera;
  goal_world_ = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
}

Vec3 PursuitPilot::acceleration(const Vec3& p, const Vec3& v, const Vec3& goal) const {
  Vec3 a = p_.gain_per_s2 * (goal - p) - p_.damping_per_s * v;
  const double n = a.norm();
  if (n > p_.max_accel_mps2) a *= p_.max_accel_mps2 / n;
  return a;
}

bool PursuitPilot::plan(const PilotInput& in, Trajectory& out) {
  // Without a new valid detection keep flying the last plan (it ends at rest).
  if (!in.detection || !in.detection->valid || !(in.detection->d_m > 0.0)) return false;
  const Detection& det = *in.detection;
  const CarrierState& s = *in.carrier;
  // The target in the world: the detection's ray in the real, tilted camera.
  const Vec3 target = s.p_world + s.q_world_body.normalized() *
                                      backProjectPinhole(camera_, Eigen::Vector2d(det.u_px, det.v_px), det.d_m);
  goal_world_ = target - Vec3(0, 0, p_.standoff_m);

  // Semi-implicit Euler of the point mass towards the goal, target held still.
  out.t_start_s = in.t_s;
  out.dt_s = kDt;
  out.points.resize(kPoints);
  const double yaw = planner::yawOf(s.q_world_body);
  Vec3 p = s.p_world, v = s.v_world;
  for (int i = 0; i < kPoints; ++i) {
    const Vec3 a = acceleration(p, v, goal_world_);
    TrajectoryPoint& tp = out.points[static_cast<std::size_t>(i)];
    tp.p_world = p;
    tp.v_world = v;
    tp.a_world = a;
    tp.yaw_rad = yaw;
    v += kDt * a;
    p += kDt * v;
  }
  return true;
}

void PursuitPilot::logValues(std::vector<double>& out) const {
  out.push_back(goal_world_.x()), out.push_back(goal_world_.y()), out.push_back(goal_world_.z());
}

}  // namespace rmpcatch::flight
