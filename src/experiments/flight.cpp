#include "rmpcatch/experiments/flight.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>

#include "rmpcatch/control/tracking_controller.hpp"
#include "rmpcatch/experiments/mission.hpp"
#include "rmpcatch/experiments/output.hpp"
#include "rmpcatch/planner/planner.hpp"
#include "rmpcatch/render/detector.hpp"
#include "rmpcatch/render/renderer.hpp"
#include "rmpcatch/render/video.hpp"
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
    case Outcome::kError: return "error";
  }
  return "?";
}

FlightResources::FlightResources() = default;
FlightResources::~FlightResources() = default;

namespace {

using planner::Mode;

// Stream ids of the flight's random sub-streams (deriveSeed(seed, id)); the
// camera noise uses detector.noise.seed_stream (default 4).
enum Stream : std::uint64_t { kStreamTargetStart = 1, kStreamTargetPath = 2 };

Vec3 targetStart(const ScenarioParams& s, double focal_px) {
  if (s.target_start == "absolute") return s.target_position;
  Rng rng(deriveSeed(s.seed, kStreamTargetStart));
  const double d = rng.uniform(s.target_distance_min_m, s.target_distance_max_m);
  const double angle = rng.uniform(0.0, 2.0 * M_PI);
  return sim::relativeStart(s.carrier_start, s.carrier_yaw_rad, d, s.target_pixel_error_px, angle, focal_px);
}

double tiltDeg(const Quat& q) {
  return std::acos(std::clamp((q * Vec3::UnitZ()).z(), -1.0, 1.0)) * 180.0 / M_PI;
}

class CsvLog {
 public:
  void header() {
    os_ << "t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,qw,qx,qy,qz,wx_radps,wy_radps,wz_radps,yaw_deg,tilt_deg,"
           "ref_x_m,ref_y_m,ref_z_m,ref_vx_mps,ref_vy_mps,ref_vz_mps,ref_ax_mps2,ref_ay_mps2,ref_az_mps2,ref_yaw_deg,"
           "thrust0_n,thrust1_n,thrust2_n,thrust3_n,thrust4_n,thrust5_n,"
           "target_x_m,target_y_m,target_z_m,distance_m,clearance_m,"
           "mode,det_valid,det_u_px,det_v_px,det_d_m,uv0_u_px,uv0_v_px,plan_d_m,"
           "a_dist_x,a_dist_y,a_dist_z,a_img_x,a_img_y,a_img_z,a_gnd_x,a_gnd_y,a_gnd_z,a_sum_x,a_sum_y,a_sum_z\n";
  }
  void add(double x) { (first_ ? first_ = false : (os_ << ',', false)), os_ << fmtDouble(x); }
  void add(const Vec3& v) { add(v.x()), add(v.y()), add(v.z()); }
  void end() { os_ << '\n', first_ = true; }
  std::string str() const { return os_.str(); }

 private:
  std::ostringstream os_;
  bool first_ = true;
};

std::vector<render::Rgb> modeColours() {
  // Indexed by planner::Mode: follow white, catch green, recover red (Fig. 3.2),
  // prevent ground crash orange, recover distance blue.
  return {render::ModeColours::follow(), render::ModeColours::catching(), render::ModeColours::recover(),
          {255, 150, 0}, {60, 120, 255}};
}


}  // namespace

FlightMetrics runFlight(const ScenarioParams& s, const FlightOptions& opt, FlightResources* resources) {
  const auto wall_start = std::chrono::steady_clock::now();
  if (!opt.out_dir.empty()) prepareOutputDir(opt.out_dir, opt.overwrite);
  const bool use_planner = s.pilot == "planner";
  const auto& pc = s.perception;
  const bool rendered = use_planner && pc.detector_kind == "rendered";
  const bool want_video = opt.video && !opt.out_dir.empty();

  sim::WorldParams wp = s.world;
  wp.offscreen_width_px = pc.offscreenWidth(want_video);
  wp.offscreen_height_px = pc.offscreenHeight(want_video);
  sim::World world(wp);
  const double dt = s.world.timestep_s;
  const Vec3 target0 = targetStart(s, pc.intrinsics.fx_px);
  world.reset(s.carrier_start, s.carrier_yaw_rad, target0);
  world.setHoverThrust();  // the carrier starts hovering (SPEC)
  sim::TargetPath target(s.target_path, target0, deriveSeed(s.seed, kStreamTargetPath),
                         [&world](double x, double y) { return world.terrainHeight(x, y); });

  // Rendering: one renderer, re-bound to this flight's model (kept by the caller).
  FlightResources local;
  FlightResources& res = resources ? *resources : local;
  if (rendered || want_video) {
    if (!res.renderer) res.renderer = std::make_unique<render::Renderer>(world.model());
    else res.renderer->bind(world.model());
  }
  // Only the planner pilot looks through the camera.
  std::unique_ptr<render::Detector> detector = use_planner ? makeDetector(pc, res.renderer.get()) : nullptr;
  // The analytic detector also runs beside the rendered one, to report their difference.
  render::AnalyticWorldDetector truth_detector(pc.intrinsics, pc.analytic);
  perception::CameraSensor sensor = makeCameraSensor(pc, s.seed);
  // A video that cannot be made never costs the flight: the error is kept,
  // the flight goes on without video, its results are written, then it is reported.
  std::string video_error;
  std::unique_ptr<render::FlightVideo> video;
  if (want_video) {
    try {
      video = std::make_unique<render::FlightVideo>(*res.renderer, pc.video, opt.out_dir);
    } catch (const render::VideoError& e) {
      video_error = e.what();
    }
  }

  control::TrackingController controller(s.controller, world.vehicle());
  planner::Planner plan(s.planner, pc.intrinsics);
  plan.setTerrain([&world](double x, double y) { return world.terrainHeight(x, y); });
  Trajectory traj;
  traj.points.reserve(static_cast<std::size_t>(s.planner.num_points));
  if (s.pilot == "waypoints") {
    controller.setTrajectory(
        waypointMission(s.carrier_start, s.carrier_waypoints, s.cruise_speed_mps, s.hold_s, s.carrier_yaw_rad));
  } else {
    // Hover pilot, and the planner's start: hold the start until a first plan.
    controller.setTrajectory(holdTrajectory(s.carrier_start, s.carrier_yaw_rad));
  }

  const int ctrl_steps = static_cast<int>(std::lround(1.0 / (s.controller.rate_hz * dt)));
  const int plan_steps = static_cast<int>(std::lround(1.0 / (s.planner_rate_hz * dt)));
  const int log_steps = static_cast<int>(std::lround(1.0 / (s.log_rate_hz * dt)));
  const int series_steps = static_cast<int>(std::lround(0.1 / dt));
  const auto n_steps = static_cast<std::uint64_t>(std::llround(s.duration_s / dt));

  FlightMetrics m;
  m.detector = use_planner ? detector->kind() : "none";
  CsvLog log;
  const bool logging = !opt.out_dir.empty() && opt.write_log;
  if (logging) log.header();
  double sq_err_sum = 0.0, dist_sum = 0.0, horiz_sum = 0.0, pix_sum = 0.0;
  std::uint64_t n_ctrl = 0, n_dist = 0, n_pix = 0;
  long n_valid = 0, n_both = 0;
  double diff_px_sum = 0, diff_px_max = 0, diff_d_sum = 0, diff_d_max = 0;
  double replan_us_sum = 0.0;
  bool ended = false;

  Detection last_frame;                   // last camera frame (for overlay/log)
  std::optional<Detection> fresh;         // delivered since the last replanning
  double last_valid_t = 0.0;              // time of the last valid delivered detection (start counts)
  planner::PlanReport report;
  control::ControlOutput u;

  const auto loop_start = std::chrono::steady_clock::now();
  for (std::uint64_t k = 0; k < n_steps && !ended; ++k) {
    const double t = static_cast<double>(k) * dt;
    const CarrierState state = world.carrierState();

    // Camera frame → detector → noise → delivery queue.
    if (use_planner) {
      if (sensor.frameDue(t)) {
        const Detection raw = detector->detect(world, t);
        if (rendered) {
          const Detection ref = truth_detector.detect(world, t);
          if (raw.valid && ref.valid) {
            const double dpx = std::hypot(raw.u_px - ref.u_px, raw.v_px - ref.v_px);
            const double dd = std::fabs(raw.d_m - ref.d_m);
            diff_px_sum += dpx, diff_d_sum += dd, ++n_both;
            diff_px_max = std::max(diff_px_max, dpx), diff_d_max = std::max(diff_d_max, dd);
          }
        }
        last_frame = sensor.submit(raw);
        if (last_frame.valid) {
          ++n_valid;
          pix_sum += std::hypot(last_frame.u_px, last_frame.v_px);
          ++n_pix;
        }
      }
      if (auto d = sensor.poll(t)) {
        fresh = *d;
        if (d->valid) last_valid_t = t;
      }
      m.max_detection_gap_s = std::max(m.max_detection_gap_s, t - last_valid_t);
      if (t - last_valid_t >= s.outcome.lost_after_s) {
        m.outcome = Outcome::kLost;
        m.sim_time_s = t;
        break;
      }
      // Replanning from the freshest detection (none: keep flying the last plan).
      if (k % static_cast<std::uint64_t>(plan_steps) == 0) {
        const Detection det = fresh ? *fresh : Detection{};
        fresh.reset();
        const auto t0 = std::chrono::steady_clock::now();
        const planner::PlanStatus st = plan.replan(state, det, t, traj, &report);
        replan_us_sum += std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
        ++m.replans;
        if (st == planner::PlanStatus::kPlanned) controller.setTrajectory(traj);
      }
      m.time_in_mode_s[static_cast<std::size_t>(plan.mode())] += dt;
    }

    if (k % static_cast<std::uint64_t>(ctrl_steps) == 0) {
      u = controller.update(state, t);
      const bool motors_off = s.motors_off_at_s >= 0.0 && t >= s.motors_off_at_s;
      sim::RotorArray cmd;
      for (int i = 0; i < sim::kNumRotors; ++i) cmd[i] = motors_off ? 0.0 : u.rotor_thrust_n[i];
      world.setRotorCommands(cmd);
      sq_err_sum += (state.p_world - u.reference.p_world).squaredNorm();
      ++n_ctrl;
    }

    const bool log_now = k % static_cast<std::uint64_t>(log_steps) == 0;
    const bool series_now = opt.keep_series && k % static_cast<std::uint64_t>(series_steps) == 0;
    if (log_now || series_now) {
      const double clearance = world.groundClearance();
      m.min_ground_clearance_m = std::min(m.min_ground_clearance_m, clearance);
      const Vec3 tp = world.targetPosition();
      const double dist = (tp - state.p_world).norm();
      const double horiz = (tp - state.p_world).head<2>().norm();
      if (log_now) {
        dist_sum += dist, horiz_sum += horiz;
        ++n_dist;
      }
      if (series_now) {
        SeriesSample smp;
        smp.t_s = t;
        smp.mode = static_cast<int>(plan.mode());
        // Pixel error: the truth as the real, tilted camera images it
        // (noise-free), like the thesis's "pixel error on the actual image".
        const Vec3 p_body = state.q_world_body.conjugate() * (tp - state.p_world);
        if (p_body.z() > s.planner.min_target_height_m) {
          smp.pixel_error_px = std::hypot(pc.intrinsics.fx_px * p_body.x(), pc.intrinsics.fy_px * p_body.y()) / p_body.z();
        }
        // u, v: the zero-tilt projection the mode switches use (SPEC).
        bool in_front = false;
        const Eigen::Vector2d uv = planner::projectZeroTilt(state.p_world, planner::yawOf(state.q_world_body), tp,
                                                            pc.intrinsics, s.planner.min_target_height_m, &in_front);
        if (in_front) smp.u_px = uv.x(), smp.v_px = uv.y();
        smp.horizontal_error_m = horiz;
        smp.distance_m = dist;
        smp.altitude_m = clearance;
        smp.target_clearance_m = tp.z() - world.terrainHeight(tp.x(), tp.y());
        m.series.push_back(smp);
      }
      if (logging && log_now) {
        const auto& q = state.q_world_body;
        const auto& r = u.reference;
        log.add(t), log.add(state.p_world), log.add(state.v_world);
        log.add(q.w()), log.add(q.x()), log.add(q.y()), log.add(q.z());
        log.add(state.omega_body), log.add(planner::yawOf(q) * 180.0 / M_PI), log.add(tiltDeg(q));
        log.add(r.p_world), log.add(r.v_world), log.add(r.a_world), log.add(r.yaw_rad * 180.0 / M_PI);
        for (double th : world.rotorThrusts()) log.add(th);
        log.add(tp), log.add(dist), log.add(clearance);
        log.add(use_planner ? static_cast<double>(plan.mode()) : kNaN);
        log.add(last_frame.valid ? 1.0 : 0.0);
        log.add(last_frame.valid ? last_frame.u_px : kNaN), log.add(last_frame.valid ? last_frame.v_px : kNaN);
        log.add(last_frame.valid ? last_frame.d_m : kNaN);
        log.add(report.target_known ? report.uv_zero_tilt_px.x() : kNaN);
        log.add(report.target_known ? report.uv_zero_tilt_px.y() : kNaN);
        log.add(report.target_known ? report.d_m : kNaN);
        log.add(report.first.a_distance_world), log.add(report.first.a_image_world);
        log.add(report.first.a_ground_world), log.add(report.first.a_sum_world);
        log.end();
      }
    }

    if (video && video->frameDue(t)) {
      render::OverlayInfo ov;
      ov.nominal = pc.intrinsics;
      const int mode = static_cast<int>(plan.mode());
      ov.grid_modes = render::fig32Grid(mode, static_cast<int>(Mode::kFollow), static_cast<int>(Mode::kRecover),
                                        static_cast<int>(Mode::kCatch), s.catch_enabled);
      ov.mode_colours = modeColours();
      ov.mode_id = mode;
      ov.mode_name = use_planner ? planner::modeName(plan.mode()) : s.pilot;
      ov.detection_valid = last_frame.valid;
      ov.u_px = last_frame.u_px, ov.v_px = last_frame.v_px, ov.d_m = last_frame.d_m;
      ov.t_s = t;
      try {
        video->addFrame(world, ov);
      } catch (const render::VideoError& e) {
        video_error = e.what();
        m.video_frames = video->frames();
        video.reset();  // the encoder is gone; fly on without video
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
    } else if (s.catch_enabled && use_planner) {
      const Vec3 d = world.targetPosition() - after.p_world;
      if (d.head<2>().norm() < s.outcome.catch_horizontal_m && std::fabs(d.z()) < s.outcome.catch_vertical_m) {
        m.outcome = Outcome::kCaught;
        m.time_to_catch_s = m.sim_time_s;
        ended = true;
      }
    }
  }
  m.loop_wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_start).count();
  if (!ended && m.outcome != Outcome::kLost) {
    m.outcome = (s.catch_enabled && use_planner) ? Outcome::kTimeout : Outcome::kFollowed;
  }

  const CarrierState fin = world.carrierState();
  m.final_distance_m = (world.targetPosition() - fin.p_world).norm();
  m.min_ground_clearance_m = std::min(m.min_ground_clearance_m, world.groundClearance());
  m.position_rms_error_m = n_ctrl ? std::sqrt(sq_err_sum / static_cast<double>(n_ctrl)) : 0.0;
  m.mean_distance_m = n_dist ? dist_sum / static_cast<double>(n_dist) : 0.0;
  m.mean_horizontal_error_m = n_dist ? horiz_sum / static_cast<double>(n_dist) : 0.0;
  m.mean_pixel_error_px = n_pix ? pix_sum / static_cast<double>(n_pix) : kNaN;
  m.camera_frames = sensor.framesTaken();
  m.detection_rate_hz = m.sim_time_s > 0 ? static_cast<double>(m.camera_frames) / m.sim_time_s : 0.0;
  m.valid_detection_fraction = m.camera_frames ? static_cast<double>(n_valid) / static_cast<double>(m.camera_frames) : 0.0;
  if (n_both) {
    m.mean_render_analytic_diff_px = diff_px_sum / static_cast<double>(n_both);
    m.max_render_analytic_diff_px = diff_px_max;
    m.mean_render_analytic_diff_d_m = diff_d_sum / static_cast<double>(n_both);
    m.max_render_analytic_diff_d_m = diff_d_max;
  }
  m.mean_replan_us = m.replans ? replan_us_sum / static_cast<double>(m.replans) : 0.0;

  if (video) {
    try {
      video->close();
    } catch (const std::exception& e) {
      video_error = e.what();
    }
    m.video_frames = video->frames();
  }
  m.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  m.real_time_factor = m.wall_time_s > 0 ? m.sim_time_s / m.wall_time_s : 0.0;

  if (!opt.out_dir.empty()) {
    namespace fs = std::filesystem;
    if (logging) writeFileAtomic((fs::path(opt.out_dir) / "log.csv").string(), log.str());
    nlohmann::json j = summaryJson(s, m);
    if (!video_error.empty()) j["video_error"] = video_error;
    // summary.json last: its presence marks a complete flight folder.
    writeFileAtomic((fs::path(opt.out_dir) / "summary.json").string(), j.dump(2) + "\n");
  }
  if (!video_error.empty()) throw render::VideoError(video_error + " (the flight's summary.json was written)");
  return m;
}

nlohmann::json summaryJson(const ScenarioParams& s, const FlightMetrics& m) {
  auto num = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
  nlohmann::json j;
  j["outcome"] = outcomeName(m.outcome);
  j["seed"] = s.seed;
  j["scenario"] = s.name;
  j["sim_time_s"] = m.sim_time_s;
  j["wall_time_s"] = m.wall_time_s;
  j["real_time_factor"] = m.real_time_factor;
  j["loop_wall_time_s"] = m.loop_wall_time_s;
  j["physics_steps"] = m.physics_steps;
  j["min_ground_clearance_m"] = num(m.min_ground_clearance_m);
  j["position_rms_error_m"] = m.position_rms_error_m;
  j["time_to_catch_s"] = num(m.time_to_catch_s);
  j["mean_distance_m"] = m.mean_distance_m;
  j["final_distance_m"] = m.final_distance_m;
  j["mean_horizontal_error_m"] = m.mean_horizontal_error_m;
  j["mean_pixel_error_px"] = num(m.mean_pixel_error_px);
  nlohmann::json modes;
  for (std::size_t i = 0; i < planner::kModeCount; ++i) {
    modes[planner::modeName(static_cast<planner::Mode>(i))] = m.time_in_mode_s[i];
  }
  j["time_in_mode_s"] = modes;
  j["detector"] = m.detector;
  j["camera_frames"] = m.camera_frames;
  j["detection_rate_hz"] = m.detection_rate_hz;
  j["valid_detection_fraction"] = m.valid_detection_fraction;
  j["max_detection_gap_s"] = m.max_detection_gap_s;
  j["render_vs_analytic"] = {{"mean_px", num(m.mean_render_analytic_diff_px)},
                             {"max_px", num(m.max_render_analytic_diff_px)},
                             {"mean_d_m", num(m.mean_render_analytic_diff_d_m)},
                             {"max_d_m", num(m.max_render_analytic_diff_d_m)}};
  j["replans"] = m.replans;
  j["mean_replan_us"] = m.mean_replan_us;
  j["video_frames"] = m.video_frames;
  j["config"] = yamlToJson(s.config.tree());
  return j;
}

}  // namespace rmpcatch
