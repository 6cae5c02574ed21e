#include "rmpcatch/flight/rmp_pilot.hpp"

#include <limits>

namespace rmpcatch::flight {

std::unique_ptr<Pilot> makeInterceptorPilot(const FlightParams& params);

// planner.profile picks the RMP planner: the thesis's or the interceptor. Its
// settings are planner.* (experiments/load_planner.cpp), not a pilot section.
PilotEntry rmpPilot() {
  return {"rmp",
          [](const FlightParams& params) -> std::unique_ptr<Pilot> {
            if (params.planner.profile == planner::Profile::kInterceptor) return makeInterceptorPilot(params);
            return std::make_unique<RmpPilot>(params);
          },
          nullptr};
}

namespace {
// The flight's catch switch is the one knob: the planner's follow → catch rule follows it.
planner::PlannerParams plannerParams(const FlightParams& p) {
  planner::PlannerParams pp = p.planner;
  pp.catching_enabled = p.catch_enabled;
  return pp;
}
}  // namespace

RmpPilot::RmpPilot(const FlightParams& params)
    : params_(plannerParams(params)), planner_(std::make_unique<planner::Planner>(params_, params.perception.intrinsics)) {}

void RmpPilot::reset(const PilotSetup& setup) {
  // A new planner: the mode machine starts again from params.initial_mode.
  planner_ = std::make_unique<planner::Planner>(params_, setup.camera);
  planner_->setTerrain(setup.terrain);
  report_ = planner::PlanReport{};
}

bool RmpPilot::plan(const PilotInput& in, Trajectory& out) {
  // No new frame: the planner still runs (the ground rule needs no target).
  const Detection det = in.detection ? *in.detection : Detection{};
  return planner_->replan(*in.carrier, det, in.t_s, out, &report_) == planner::PlanStatus::kPlanned;
}

// The thesis's modes keep their names (planner::modeName), so thesis results
// keep their meaning: follow, catch, recover, prevent_ground_crash, recover_distance.
std::vector<std::string> RmpPilot::modeNames() const {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < planner::kModeCount; ++i) names.emplace_back(planner::modeName(static_cast<planner::Mode>(i)));
  return names;
}

int RmpPilot::mode() const { return static_cast<int>(planner_->mode()); }

std::vector<std::string> RmpPilot::logColumns() const {
  return {"uv0_u_px", "uv0_v_px", "plan_d_m", "a_dist_x", "a_dist_y", "a_dist_z", "a_img_x", "a_img_y",
          "a_img_z",  "a_gnd_x",  "a_gnd_y",  "a_gnd_z",  "a_sum_x",  "a_sum_y",  "a_sum_z"};
}

void RmpPilot::logValues(std::vector<double>& out) const {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const planner::PlanReport& r = report_;
  out.push_back(r.target_known ? r.uv_zero_tilt_px.x() : nan);
  out.push_back(r.target_known ? r.uv_zero_tilt_px.y() : nan);
  out.push_back(r.target_known ? r.d_m : nan);
  for (const Vec3* a : {&r.first.a_distance_world, &r.first.a_image_world, &r.first.a_ground_world,
                        &r.first.a_sum_world}) {
    out.push_back(a->x()), out.push_back(a->y()), out.push_back(a->z());
  }
}

}  // namespace rmpcatch::flight
