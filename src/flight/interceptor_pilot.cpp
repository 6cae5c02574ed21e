#include "rmpcatch/flight/interceptor_pilot.hpp"

#include <limits>

namespace rmpcatch::flight {

planner::TargetPrediction predictionOf(const estimation::TargetTrack* track, double accel_weight) {
  planner::TargetPrediction out;
  if (!track || !track->valid()) return out;
  out.valid = true;
  out.t_s = track->t_s;
  out.p_world = track->p_world;
  out.v_world = track->v_world;
  out.a_world = accel_weight * track->a_world;
  return out;
}

// Registered as "interceptor"; the rmp pilot's factory makes one too when
// planner.profile is interceptor (its kind is then "rmp", as configured). Its
// settings stay planner.interceptor.* (experiments/load_planner.cpp).
std::unique_ptr<Pilot> makeInterceptorPilot(const FlightParams& params) {
  return std::make_unique<InterceptorPilot>(params);
}

PilotEntry interceptorPilot() { return {"interceptor", makeInterceptorPilot, nullptr}; }

InterceptorPilot::InterceptorPilot(const FlightParams& params)
    : kind_(params.pilot.kind),
      params_(params.planner.interceptor),
      catching_(params.catch_enabled) {
  planner::validate(params_);
}

void InterceptorPilot::reset(const PilotSetup& setup) {
  planner::InterceptorParams p = params_;
  if (setup.camera_pointed) {  // the gimbal keeps the view: no body-fixed view terms
    p.view_metric = 0.0;          // the keep-in-view leaf
    p.final_view_open = 0.0;      // the final climb's view guard
    p.watch_cone_fraction = 0.0;  // the watch's view cone
  }
  planner_ = std::make_unique<planner::InterceptorPlanner>(p, setup.camera, setup.envelope, catching_);
  planner_->setTerrain(setup.terrain);
  planner_->setCaptureHeight(setup.capture_height_m);
  prediction_ = planner::TargetPrediction{};
}

bool InterceptorPilot::plan(const PilotInput& in, Trajectory& out) {
  prediction_ = predictionOf(in.target, params_.target_accel_feedforward);
  planner_->plan(in.t_s, *in.carrier, prediction_, out);
  return true;
}

void InterceptorPilot::onEnvelopeChange(const AccelerationEnvelope& envelope) {
  if (planner_) planner_->setEnvelope(envelope);
}

int InterceptorPilot::mode() const { return planner_ ? static_cast<int>(planner_->phase()) : 0; }

std::vector<std::string> InterceptorPilot::modeNames() const {
  using planner::InterceptPhase;
  std::vector<std::string> names = {planner::phaseName(InterceptPhase::kNoTarget),
                                    planner::phaseName(InterceptPhase::kApproach),
                                    planner::phaseName(InterceptPhase::kFinal)};
  // The strike phase exists only with the strike on (planner.interceptor.strike_horizon_s > 0).
  if (params_.strike_horizon_s > 0.0) names.emplace_back(planner::phaseName(InterceptPhase::kStrike));
  return names;
}

std::vector<std::string> InterceptorPilot::logColumns() const {
  return {"est_x_m",   "est_y_m",   "est_z_m",   "est_vx_mps", "est_vy_mps", "est_vz_mps", "goal_x_m",
          "goal_y_m",  "goal_z_m",  "t_go_s",    "clear_ahead_m", "a_att_x", "a_att_y",  "a_att_z",
          "a_view_x",  "a_view_y",  "a_view_z",  "a_gnd_z",    "a_sum_x",   "a_sum_y",    "a_sum_z",
          "committed", "dist_x_mps2", "dist_y_mps2", "replay_s"};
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
  // Stage and commit: 1 once the final climb has committed to the capture.
  out.push_back(planner_ && planner_->phase() == planner::InterceptPhase::kFinal && planner_->committed() ? 1.0 : 0.0);
  // The disturbance estimate d̂ (docs/PLANNER.md "A steady push"), m/s².
  const Eigen::Vector2d d = planner_ ? planner_->disturbance() : Eigen::Vector2d::Zero();
  out.push_back(d.x()), out.push_back(d.y());
  // The track memory's replay: how far ahead it predicts, s (0: none).
  const planner::TargetPrediction* tp = planner_ ? &planner_->lastTarget() : nullptr;
  out.push_back(tp && tp->replaying() ? tp->replay.span_s : 0.0);
}

}  // namespace rmpcatch::flight
