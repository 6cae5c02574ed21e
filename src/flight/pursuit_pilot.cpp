#include "rmpcatch/flight/pursuit_pilot.hpp"

#include <cmath>

#include "rmpcatch/common/camera_model.hpp"
#include "rmpcatch/flight/point_mass.hpp"
#include "rmpcatch/planner/planner.hpp"

namespace rmpcatch::flight {

std::unique_ptr<Pilot> makePursuitPilot(const FlightParams& params) { return std::make_unique<PursuitPilot>(params); }

PursuitPilot::PursuitPilot(const FlightParams& params)
    : p_(params.pilot.pursuit), catching_(params.catch_enabled), camera_(params.perception.intrinsics) {}

void PursuitPilot::reset(const PilotSetup& setup) {
  camera_ = setup.camera;
  have_target_ = false;
  target_v_.setZero();
  goal_world_ = Vec3::Constant(kNaN);
}

Vec3 PursuitPilot::acceleration(const Vec3& p, const Vec3& v, const Vec3& goal, const Vec3& goal_v) const {
  Vec3 a = p_.gain_per_s2 * (goal - p) + p_.damping_per_s * (goal_v - v);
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
  if (have_target_ && det.t_s > target_t_s_) {
    const Vec3 v_sample = (target - target_p_) / (det.t_s - target_t_s_);
    target_v_ += p_.velocity_filter * (v_sample - target_v_);
  }
  have_target_ = true;
  target_t_s_ = det.t_s;
  target_p_ = target;

  const bool below = (target - s.p_world).head<2>().norm() < p_.catch_radius_m;
  const double standoff = catching_ && below ? 0.0 : p_.standoff_m;
  goal_world_ = target - Vec3(0, 0, standoff);

  // Semi-implicit Euler of the point mass towards the goal, which moves on at
  // the target's estimated velocity.
  Vec3 goal = goal_world_;
  rolloutPointMass(in.t_s, s.p_world, s.v_world, planner::yawOf(s.q_world_body), kPoints, kDt,
                   [this, &goal](double, const Vec3& p, const Vec3& v) {
                     const Vec3 a = acceleration(p, v, goal, target_v_);
                     goal += kDt * target_v_;
                     return a;
                   },
                   out);
  return true;
}

std::vector<std::string> PursuitPilot::logColumns() const {
  return {"goal_x_m", "goal_y_m", "goal_z_m", "target_vx_mps", "target_vy_mps", "target_vz_mps"};
}

void PursuitPilot::logValues(std::vector<double>& out) const {
  out.push_back(goal_world_.x()), out.push_back(goal_world_.y()), out.push_back(goal_world_.z());
  out.push_back(target_v_.x()), out.push_back(target_v_.y()), out.push_back(target_v_.z());
}

}  // namespace rmpcatch::flight
