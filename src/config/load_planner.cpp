#include "rmpcatch/config/load_planner.hpp"


#include <string>
#include <vector>

#include "rmpcatch/common/number_format.hpp"

namespace rmpcatch::config {

namespace {

using planner::Mode;
using planner::ModeParams;
using planner::Summation;

ModeParams loadMode(const ConfigNode& m) {
  ModeParams p;
  p.a_u = m.getDouble("a_u", Range::atLeast(0.0));
  p.a_v = m.getDouble("a_v", Range::atLeast(0.0));
  p.a_d = m.getDouble("a_d", Range::atLeast(0.0));
  p.a_d2g = m.getDouble("a_d2g", Range::atLeast(0.0));
  p.image_z_column_scale = m.getDouble("image_z_column_scale", Range::closed(0.0, 100.0));
  p.d_goal_m = m.getDouble("d_goal_m", Range::closed(0.0, 1000.0));
  p.image_damper = m.getBool("image_damper");
  p.distance_damper = m.getBool("distance_damper");
  p.beta_d_scale = m.getDouble("beta_d_scale", Range::closed(0.0, 100.0));
  p.dampers_off_below_m = m.getDouble("dampers_off_below_m", Range::closed(0.0, 1000.0));
  p.summation = m.getEnum("summation", {"thesis", "metric_weighted"}) == "thesis"
                    ? Summation::kThesis
                    : Summation::kMetricWeighted;
  return p;
}

rmp::SoftNormalization loadSoft(const ConfigNode& n, const std::string& sigma_key) {
  rmp::SoftNormalization s;
  s.sigma = n.getDouble(sigma_key, Range::open(0.0, 1e9));
  s.c = n.getDouble("c", Range::open(0.0, 1e3));
  return s;
}

planner::InterceptorParams loadInterceptor(const ConfigNode& n, int num_points, double dt_s) {
  planner::InterceptorParams p;
  for (const planner::InterceptorField& f : planner::interceptorFields()) p.*f.member = n.getDouble(f.key, f.range);
  p.ground_lookahead_samples = n.getInt("ground_lookahead_samples", planner::kLookaheadSamples);
  requireAtLeast({n, "final_exit_radius_m"}, p.final_exit_radius_m, {n, "final_enter_radius_m"}, p.final_enter_radius_m,
                 "final_enter_radius_m");
  // The rest of planner::validate's rules across keys, here so that the error
  // names the key the user set, with its file, and is bad input (exit 2).
  if (!(p.final_view_open == 0.0 || p.final_view_open > p.final_view_slow)) {
    failAcross({{n, "final_view_open"}, {n, "final_view_slow"}},
               "must be 0 (off) or in (final_view_slow, 2] = (" + formatNumber(p.final_view_slow) + ", 2], got " +
                   formatNumber(p.final_view_open));
  }
  requireAtLeast({n, "final_abort_radius_m"}, p.final_abort_radius_m, {n, "final_commit_radius_m"},
                 p.final_commit_radius_m, "final_commit_radius_m");
  if (!(p.capture_speed_margin_mps < p.capture_speed_mps)) {
    failAcross({{n, "capture_speed_margin_mps"}, {n, "capture_speed_mps"}},
               "must be below capture_speed_mps (" + formatNumber(p.capture_speed_mps) + "), got " +
                   formatNumber(p.capture_speed_margin_mps));
  }
  p.num_points = num_points;  // the horizon is shared with the thesis planner (planner.horizon)
  p.dt_s = dt_s;
  return p;
}

// damping: Table 3.1, one list per row.
void loadDamping(const ConfigNode& damping, planner::PlannerParams& p) {
  const std::size_t ncol = p.damping.size();
  const std::vector<double> speeds = damping.getDoubles("column_speeds_mps", Range::closed(0.0, 1000.0), ncol, ncol);
  const std::vector<double> beta_uv = damping.getDoubles("beta_uv", Range::closed(0.0, 1000.0), ncol, ncol);
  const std::vector<double> beta_d = damping.getDoubles("beta_d", Range::closed(0.0, 1000.0), ncol, ncol);
  const std::vector<double> beta_d2g = damping.getDoubles("beta_d2g", Range::closed(0.0, 1000.0), ncol, ncol);
  const std::vector<double> alpha_d2g = damping.getDoubles("alpha_d2g", Range::closed(0.0, 1e6), ncol, ncol);
  for (std::size_t i = 0; i < ncol; ++i) {
    if (i > 0 && !(speeds[i] > speeds[i - 1])) {
      damping.fail("column_speeds_mps", "must be strictly increasing");
    }
    p.damping[i] = {speeds[i], beta_uv[i], beta_d[i], beta_d2g[i], alpha_d2g[i]};
  }
}

// switches: which safety modes may engage, the mode regions and hysteresis.
void loadSwitches(const ConfigNode& sw, planner::PlannerParams& p) {
  p.catching_enabled = sw.getBool("catching_enabled");
  p.recover_distance_enabled = sw.getBool("recover_distance_enabled");
  p.prevent_ground_crash_enabled = sw.getBool("prevent_ground_crash_enabled");
  p.catch_region_fraction = sw.getDouble("catch_region_fraction", Range{0.0, 1.0, true, false});
  p.follow_return_region_fraction =
      sw.getDouble("follow_return_region_fraction", Range{0.0, 1.0, true, false});
  p.recover_region_fraction = sw.getDouble("recover_region_fraction", Range{0.0, 1.0, true, false});
  if (!(p.catch_region_fraction < p.follow_return_region_fraction)) {
    failAcross({{sw, "follow_return_region_fraction"}, {sw, "catch_region_fraction"}},
               "must be larger than catch_region_fraction");
  }
  if (!(p.follow_return_region_fraction < p.recover_region_fraction)) {
    failAcross({{sw, "recover_region_fraction"}, {sw, "follow_return_region_fraction"}},
               "must be larger than follow_return_region_fraction");
  }
  p.ground_enter_altitude_m = sw.getDouble("ground_enter_altitude_m", Range::closed(0.0, 1000.0));
  p.ground_braking_decel_mps2 = sw.getDouble("ground_braking_decel_mps2", Range::closed(0.0, 100.0));
  p.ground_exit_altitude_m = sw.getDouble("ground_exit_altitude_m", Range::closed(0.0, 1000.0));
  if (!(p.ground_exit_altitude_m >= p.ground_enter_altitude_m)) {
    failAcross({{sw, "ground_exit_altitude_m"}, {sw, "ground_enter_altitude_m"}},
               "must be in " + Range::closed(p.ground_enter_altitude_m, 1000.0).str() +
                   " (>= ground_enter_altitude_m), got " + formatNumber(p.ground_exit_altitude_m));
  }
  p.recover_distance_enter_m = sw.getDouble("recover_distance_enter_m", Range::closed(0.0, 1e4));
  p.recover_distance_exit_m = sw.getDouble("recover_distance_exit_m", Range::closed(0.0, 1e4));
  if (!(p.recover_distance_exit_m <= p.recover_distance_enter_m)) {
    failAcross({{sw, "recover_distance_exit_m"}, {sw, "recover_distance_enter_m"}},
               "must be in " + Range::closed(0.0, p.recover_distance_enter_m).str() +
                   " (<= recover_distance_enter_m), got " + formatNumber(p.recover_distance_exit_m));
  }
  p.catch_no_recover_below_m = sw.getDouble("catch_no_recover_below_m", Range::closed(0.0, 1000.0));
}

}  // namespace

planner::PlannerParams loadPlannerParams(const ConfigNode& c) {
  planner::PlannerParams p;
  p.profile = c.getEnum("profile", {"thesis", "interceptor"}) == "interceptor" ? planner::Profile::kInterceptor
                                                                               : planner::Profile::kThesis;

  std::vector<std::string> mode_names;
  for (std::size_t i = 0; i < planner::kModeCount; ++i) {
    mode_names.emplace_back(planner::modeName(static_cast<Mode>(i)));
  }
  planner::modeFromName(c.getEnum("initial_mode", mode_names), &p.initial_mode);

  const ConfigNode horizon = c.child("horizon");
  p.num_points = horizon.getInt("num_points", Range::closed(2.0, 100000.0));
  p.dt_s = horizon.getDouble("dt_s", Range{0.0, 1.0, true, false});

  p.f_max_mps2 = c.getDouble("f_max_mps2", Range{0.0, 1000.0, true, false});
  p.target_speed_mps = c.getDouble("target_speed_mps", Range::closed(0.0, 1000.0));

  loadDamping(c.child("damping"), p);  // Table 3.1

  const ConfigNode soft = c.child("soft_normalization");
  p.soft_distance = loadSoft(soft.child("distance"), "sigma_m");
  p.soft_image = loadSoft(soft.child("image"), "sigma_px");

  const std::vector<double> goal = c.getDoubles("image_goal_px", Range::closed(-1e5, 1e5), 2, 2);
  p.u_goal_px = goal[0];
  p.v_goal_px = goal[1];

  const ConfigNode modes = c.child("modes");
  for (std::size_t i = 0; i < planner::kModeCount; ++i) {
    const Mode m = static_cast<Mode>(i);
    p.mode(m) = loadMode(modes.child(planner::modeName(m)));
  }

  loadSwitches(c.child("switches"), p);

  const ConfigNode num = c.child("numerics");
  p.min_target_height_m = num.getDouble("min_target_height_m", Range{0.0, 100.0, true, false});
  p.min_ground_distance_m = num.getDouble("min_ground_distance_m", Range{0.0, 100.0, true, false});
  p.metric_regularisation = num.getDouble("metric_regularisation", Range{0.0, 1.0, true, false});
  p.accel_limit_mps2 = num.getDouble("accel_limit_mps2", Range::closed(0.0, 1e4));
  p.interceptor = loadInterceptor(c.child("interceptor"), p.num_points, p.dt_s);
  return p;
}

}  // namespace rmpcatch::config
