#include "rmpcatch/flight/interceptor_pilot.hpp"

#include <cmath>
#include <limits>

#include "rmpcatch/common/camera_model.hpp"
#include "rmpcatch/planner/planner.hpp"

namespace rmpcatch::flight {

void TrackFilter::update(double t_s, const Vec3& z, double d_m) {
  const double sigma = cfg_.noise_base_m + cfg_.noise_per_m * d_m;
  const double r = sigma * sigma;
  if (valid_ && t_s - t_last_update_s_ > cfg_.drop_after_s) valid_ = false;
  if (!valid_) {
    valid_ = true;
    t_s_ = t_last_update_s_ = t_s;
    p_ = z;
    v_.setZero();
    Ppp_.setConstant(r);
    Ppv_.setZero();
    Pvv_.setConstant(cfg_.init_velocity_std_mps * cfg_.init_velocity_std_mps);
    return;
  }
  if (t_s < t_s_) return;  // older than the filter: the pilot only sees the newest frames
  // Predict to the frame time.
  const double dt = t_s - t_s_, q = cfg_.accel_psd;
  p_ += v_ * dt;
  Ppp_ += 2.0 * dt * Ppv_ + dt * dt * Pvv_ + Vec3::Constant(q * dt * dt * dt / 3.0);
  Ppv_ += dt * Pvv_ + Vec3::Constant(0.5 * q * dt * dt);
  Pvv_ += Vec3::Constant(q * dt);
  t_s_ = t_s;
  // Gate: the squared Mahalanobis distance of the innovation (3 axes).
  const Vec3 y = z - p_;
  const Vec3 S = Ppp_ + Vec3::Constant(r);
  const double m2 = (y.array().square() / S.array()).sum();
  if (!(m2 < cfg_.gate_sigma * cfg_.gate_sigma)) return;
  const Vec3 kp = Ppp_.cwiseQuotient(S), kv = Ppv_.cwiseQuotient(S);
  p_ += kp.cwiseProduct(y);
  v_ += kv.cwiseProduct(y);
  Pvv_ -= kv.cwiseProduct(Ppv_);
  Ppp_ = (Vec3::Ones() - kp).cwiseProduct(Ppp_);
  Ppv_ = (Vec3::Ones() - kp).cwiseProduct(Ppv_);
  t_last_update_s_ = t_s;
}

planner::TargetPrediction TrackFilter::predict(double t_s) const {
  planner::TargetPrediction out;
  if (!valid_ || t_s - t_last_update_s_ > cfg_.drop_after_s) return out;
  out.valid = true;
  out.t_s = t_s;
  out.p_world = p_ + v_ * std::max(0.0, t_s - t_s_);
  out.v_world = v_;
  return out;
}

// Registered as "interceptor"; the rmp pilot's factory makes one named "rmp"
// when planner.profile is interceptor.
std::unique_ptr<Pilot> makeInterceptorPilot(const FlightParams& params) {
  return std::make_unique<InterceptorPilot>(params, params.pilot.kind == "rmp" ? "rmp" : "interceptor");
}

InterceptorPilot::InterceptorPilot(const FlightParams& params) : InterceptorPilot(params, "interceptor") {}

InterceptorPilot::InterceptorPilot(const FlightParams& params, std::string kind)
    : kind_(std::move(kind)),
      params_(params.planner.interceptor),
      catching_(params.catch_enabled),
      camera_(params.perception.intrinsics),
      filter_(TrackFilter::Params{}) {
  planner::validate(params_);
}

void InterceptorPilot::reset(const PilotSetup& setup) {
  camera_ = setup.camera;
  planner_ = std::make_unique<planner::InterceptorPlanner>(params_, setup.camera, setup.envelope, catching_);
  planner_->setTerrain(setup.terrain);
  filter_.reset();
  prediction_ = planner::TargetPrediction{};
}

bool InterceptorPilot::plan(const PilotInput& in, Trajectory& out) {
  const CarrierState& s = *in.carrier;
  if (in.detection && in.detection->valid && in.detection->d_m > 0.0) {
    const Detection& det = *in.detection;
    const Vec3 z = s.p_world + s.q_world_body.normalized() *
                                   backProjectPinhole(camera_, Eigen::Vector2d(det.u_px, det.v_px), det.d_m);
    filter_.update(det.t_s, z, det.d_m);
  }
  prediction_ = filter_.predict(in.t_s);
  planner_->plan(in.t_s, s, prediction_, out);
  return true;
}

int InterceptorPilot::mode() const { return planner_ ? static_cast<int>(planner_->phase()) : 0; }

std::string InterceptorPilot::modeName() const {
  return planner::phaseName(planner_ ? planner_->phase() : planner::InterceptPhase::kNoTarget);
}

std::vector<std::string> InterceptorPilot::logColumns() const {
  return {"est_x_m",   "est_y_m",   "est_z_m",   "est_vx_mps", "est_vy_mps", "est_vz_mps", "goal_x_m",
          "goal_y_m",  "goal_z_m",  "t_go_s",    "clear_ahead_m", "a_att_x", "a_att_y",  "a_att_z",
          "a_view_x",  "a_view_y",  "a_view_z",  "a_gnd_z",    "a_sum_x",   "a_sum_y",    "a_sum_z"};
}

void InterceptorPilot::logValues(std::vector<double>& out) const {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const planner::TargetPrediction& e = prediction_;
  for (int i = 0; i < 3; ++i) out.push_back(e.valid ? e.p_world(i) : nan);
  for (int i = 0; i < 3; ++i) out.push_back(e.valid ? e.v_world(i) : nan);
  const planner::InterceptLeaves& l = planner_ ? planner_->firstLeaves() : planner::InterceptLeaves{};
  for (int i = 0; i < 3; ++i) out.push_back(e.valid ? l.goal_world(i) : nan);
  out.push_back(e.valid ? l.time_to_go_s : nan);
  out.push_back(l.clearance_ahead_m);
  for (const Vec3* a : {&l.a_attractor, &l.a_view}) {
    out.push_back(a->x()), out.push_back(a->y()), out.push_back(a->z());
  }
  out.push_back(l.a_ground.z());
  out.push_back(l.a_sum.x()), out.push_back(l.a_sum.y()), out.push_back(l.a_sum.z());
}

}  // namespace rmpcatch::flight
