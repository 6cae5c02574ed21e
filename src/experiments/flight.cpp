#include "rmpcatch/experiments/flight.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "rmpcatch/control/tracking_controller.hpp"
#include "rmpcatch/experiments/mission.hpp"
#include "rmpcatch/experiments/output.hpp"
#include "rmpcatch/sim/target_path.hpp"
#include "rmpcatch/sim/world.hpp"

namespace rmpcatch {

const char* outcomeName(Outcome o) {
  switch (o) {
    case Outcome::kFollowed: return "followed";
    case Outcome::kCaught: return "caught";
    case Outcome::kLost: return "lost";
    case Outcome::kCrashed: return "crashed";
    case Outcome::kTimeout: return "timeout";
    case Outcome::kDiverged: return "diverged";
  }
  return "?";
}

namespace {

// Stream ids of the flight's random sub-streams (deriveSeed(seed, id)).
enum Stream : std::uint64_t { kStreamTargetStart = 1, kStreamTargetPath = 2, kStreamNoise = 3 };

Vec3 targetStart(const ScenarioParams& s, double focal_px) {
  if (s.target_start == "absolute") return s.target_position;
  Rng rng(deriveSeed(s.seed, kStreamTargetStart));
  const double d = rng.uniform(s.target_distance_min_m, s.target_distance_max_m);
  const double angle = rng.uniform(0.0, 2.0 * M_PI);
  return sim::relativeStart(s.carrier_start, s.carrier_yaw_rad, d, s.target_pixel_error_px, angle, focal_px);
}

double yawOf(const Quat& q) {
  const Vec3 x = q * Vec3::UnitX();
  return std::atan2(x.y(), x.x());
}

class CsvLog {
 public:
  void header() {
    os_ << "t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,qw,qx,qy,qz,wx_radps,wy_radps,wz_radps,yaw_deg,tilt_deg,"
           "ref_x_m,ref_y_m,ref_z_m,ref_vx_mps,ref_vy_mps,ref_vz_mps,ref_ax_mps2,ref_ay_mps2,ref_az_mps2,ref_yaw_deg,"
           "thrust0_n,thrust1_n,thrust2_n,thrust3_n,thrust4_n,thrust5_n,"
           "target_x_m,target_y_m,target_z_m,distance_m,clearance_m\n";
  }
  template <typename... T>
  void row(const T&... values) {
    bool first = true;
    ((os_ << (first ? "" : ",") << fmtDouble(values), first = false), ...);
    os_ << '\n';
  }
  std::string str() const { return os_.str(); }

 private:
  std::ostringstream os_;
};

}  // namespace

FlightMetrics runFlight(const ScenarioParams& s, const FlightOptions& opt) {
  const auto wall_start = std::chrono::steady_clock::now();
  if (!opt.out_dir.empty()) prepareOutputDir(opt.out_dir, opt.overwrite);

  sim::World world(s.world);
  const double dt = s.world.timestep_s;
  const double focal_px = 1140.0;
  const Vec3 target0 = targetStart(s, focal_px);
  world.reset(s.carrier_start, s.carrier_yaw_rad, target0);
  world.setHoverThrust();  // the carrier starts hovering (SPEC)
  sim::TargetPath target(s.target_path, target0, deriveSeed(s.seed, kStreamTargetPath),
                         [&world](double x, double y) { return world.terrainHeight(x, y); });

  control::TrackingController controller(s.controller, world.vehicle());
  if (s.pilot == "waypoints") {
    controller.setTrajectory(
        waypointMission(s.carrier_start, s.carrier_waypoints, s.cruise_speed_mps, s.hold_s, s.carrier_yaw_rad));
  } else if (s.pilot == "hover") {
    controller.setTrajectory(holdTrajectory(s.carrier_start, s.carrier_yaw_rad));
  } else {
    throw ConfigError("scenario.pilot: 'planner' needs the RMP planner, which this build does not have yet");
  }

  const ConfigNode sim_node = s.config.section("sim");
  const int ctrl_steps = stepsPerPeriod(s.controller.rate_hz, dt, s.config.section("controller"), "rate_hz");
  const int log_steps = stepsPerPeriod(s.log_rate_hz, dt, sim_node, "log_rate_hz");
  const auto n_steps = static_cast<std::uint64_t>(std::llround(s.duration_s / dt));

  FlightMetrics m;
  CsvLog log;
  const bool logging = !opt.out_dir.empty() && opt.write_log;
  if (logging) log.header();
  double sq_err_sum = 0.0;
  std::uint64_t n_ctrl = 0, n_dist = 0;
  double dist_sum = 0.0;
  bool ended = false;

  control::ControlOutput u;
  for (std::uint64_t k = 0; k < n_steps && !ended; ++k) {
    const double t = static_cast<double>(k) * dt;
    const CarrierState state = world.carrierState();
    if (k % static_cast<std::uint64_t>(ctrl_steps) == 0) {
      u = controller.update(state, t);
      const bool motors_off = s.motors_off_at_s >= 0.0 && t >= s.motors_off_at_s;
      sim::RotorArray cmd;
      for (int i = 0; i < sim::kNumRotors; ++i) cmd[i] = motors_off ? 0.0 : u.rotor_thrust_n[i];
      world.setRotorCommands(cmd);
      sq_err_sum += (state.p_world - u.reference.p_world).squaredNorm();
      ++n_ctrl;
    }
    if (k % static_cast<std::uint64_t>(log_steps) == 0) {
      const double clearance = world.groundClearance();
      m.min_ground_clearance_m = std::min(m.min_ground_clearance_m, clearance);
      const Vec3 tp = world.targetPosition();
      const double dist = (tp - state.p_world).norm();
      dist_sum += dist;
      ++n_dist;
      if (logging) {
        const auto& q = state.q_world_body;
        const double tilt = std::acos(std::clamp((q * Vec3::UnitZ()).z(), -1.0, 1.0)) * 180.0 / M_PI;
        const auto& r = u.reference;
        const auto& th = world.rotorThrusts();
        log.row(t, state.p_world.x(), state.p_world.y(), state.p_world.z(), state.v_world.x(), state.v_world.y(),
                state.v_world.z(), q.w(), q.x(), q.y(), q.z(), state.omega_body.x(), state.omega_body.y(),
                state.omega_body.z(), yawOf(q) * 180.0 / M_PI, tilt, r.p_world.x(), r.p_world.y(), r.p_world.z(),
                r.v_world.x(), r.v_world.y(), r.v_world.z(), r.a_world.x(), r.a_world.y(), r.a_world.z(),
                r.yaw_rad * 180.0 / M_PI, th[0], th[1], th[2], th[3], th[4], th[5], tp.x(), tp.y(), tp.z(), dist,
                clearance);
      }
    }

    world.step();
    target.advance(dt);
    world.setTargetPosition(target.position());
    m.physics_steps = k + 1;
    m.sim_time_s = static_cast<double>(k + 1) * dt;

    const CarrierState after = world.carrierState();
    if (world.diverged() || after.p_world.norm() > s.outcome.max_distance_m ||
        after.v_world.norm() > s.outcome.max_speed_mps) {
      m.outcome = Outcome::kDiverged;
      ended = true;
    } else if (world.carrierTouchesTerrain()) {
      m.outcome = Outcome::kCrashed;
      ended = true;
    } else if (s.catch_enabled && s.pilot == "planner") {
      const Vec3 d = world.targetPosition() - after.p_world;
      if (d.head<2>().norm() < s.outcome.catch_horizontal_m && std::fabs(d.z()) < s.outcome.catch_vertical_m) {
        m.outcome = Outcome::kCaught;
        m.time_to_catch_s = m.sim_time_s;
        ended = true;
      }
    }
  }
  if (!ended) m.outcome = (s.catch_enabled && s.pilot == "planner") ? Outcome::kTimeout : Outcome::kFollowed;

  const CarrierState fin = world.carrierState();
  m.final_distance_m = (world.targetPosition() - fin.p_world).norm();
  m.min_ground_clearance_m = std::min(m.min_ground_clearance_m, world.groundClearance());
  m.position_rms_error_m = n_ctrl ? std::sqrt(sq_err_sum / static_cast<double>(n_ctrl)) : 0.0;
  m.mean_distance_m = n_dist ? dist_sum / static_cast<double>(n_dist) : 0.0;
  m.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  m.real_time_factor = m.wall_time_s > 0 ? m.sim_time_s / m.wall_time_s : 0.0;

  if (!opt.out_dir.empty()) {
    namespace fs = std::filesystem;
    if (logging) writeFileAtomic((fs::path(opt.out_dir) / "log.csv").string(), log.str());
    nlohmann::json j;
    j["outcome"] = outcomeName(m.outcome);
    j["seed"] = s.seed;
    j["scenario"] = s.name;
    j["sim_time_s"] = m.sim_time_s;
    j["wall_time_s"] = m.wall_time_s;
    j["real_time_factor"] = m.real_time_factor;
    j["physics_steps"] = m.physics_steps;
    j["min_ground_clearance_m"] = m.min_ground_clearance_m;
    j["position_rms_error_m"] = m.position_rms_error_m;
    j["time_to_catch_s"] = std::isnan(m.time_to_catch_s) ? nlohmann::json(nullptr) : nlohmann::json(m.time_to_catch_s);
    j["mean_distance_m"] = m.mean_distance_m;
    j["final_distance_m"] = m.final_distance_m;
    j["config"] = yamlToJson(s.config.tree());
    // summary.json last: its presence marks a complete flight folder.
    writeFileAtomic((fs::path(opt.out_dir) / "summary.json").string(), j.dump(2) + "\n");
  }
  return m;
}

}  // namespace rmpcatch
