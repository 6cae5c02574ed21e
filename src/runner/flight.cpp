#include "rmpcatch/runner/flight.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include "rmpcatch/runner/output.hpp"
#include "rmpcatch/flight/csv_log.hpp"
#include "rmpcatch/flight/replay_log.hpp"
#include "rmpcatch/flight/video_observer.hpp"
#include "rmpcatch/planner/params.hpp"
#include "rmpcatch/sim/compiled_scene.hpp"

namespace rmpcatch::runner {

using namespace rmpcatch::config;

FlightMetrics runFlight(const ScenarioParams& s, const FlightOptions& opt, FlightResources* resources,
                        std::unique_ptr<flight::Pilot> pilot) {
  const auto wall_start = std::chrono::steady_clock::now();
  // Declared first, destroyed last: the videos' encoders have exited before an
  // uncommitted staging folder is removed.
  std::unique_ptr<FlightFolder> own_folder;
  FlightFolder* folder = opt.folder;
  if (!folder && !opt.out_dir.empty()) {
    own_folder = std::make_unique<FlightFolder>(opt.out_dir, opt.overwrite);
    folder = own_folder.get();
  }
  const bool want_video = opt.video && folder;

  const std::unique_ptr<flight::Flight> made = makeFlight(s, want_video, std::move(pilot), resources);
  flight::Flight& f = *made;

  flight::MetricsObserver metrics(opt.keep_series);
  f.attach(metrics);
  flight::CsvLogObserver log;
  const bool logging = folder && opt.write_log;
  if (logging || opt.log_csv) f.attach(log);
  flight::ReplayLogObserver replay_log;  // replay.csv beside log.csv: what the 3D replay draws (10 Hz)
  if (logging) f.attach(replay_log);
  std::unique_ptr<flight::VideoObserver> video;
  if (want_video) {
    video = std::make_unique<flight::VideoObserver>(f, s.perception.video, folder->staging());
    f.attach(*video);
  }

  f.reset(s.seed);
  while (f.step()) {
    if (opt.cancel && opt.cancel->load(std::memory_order_relaxed)) throw FlightCancelled("flight interrupted");
  }

  FlightMetrics m = metrics.metrics();
  std::string video_error;
  if (video) {
    video->close();
    video_error = video->error();
    m.video_frames = video->frames();
  }
  m.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  m.real_time_factor = m.wall_time_s > 0 ? m.sim_time_s / m.wall_time_s : 0.0;

  if (opt.log_csv) *opt.log_csv = log.text();
  if (folder) {
    namespace fs = std::filesystem;
    const fs::path dir(folder->staging());
    nlohmann::json j = summaryJson(s, m);
    if (!video_error.empty()) {
      // A video that failed is not kept, finished or not: the summary says why.
      std::error_code ec;
      for (const char* v : {"camera.mp4", "chase.mp4"}) fs::remove(dir / v, ec);
      j["video_error"] = video_error;
    }
    try {
      if (logging) writeFileAtomic((dir / "log.csv").string(), log.text());
      if (logging) writeFileAtomic((dir / "replay.csv").string(), replay_log.text());
      if (logging && !replay_log.terrainJson().empty()) {
        writeFileAtomic((dir / "terrain.json").string(), replay_log.terrainJson());
      }
      writeFileAtomic((dir / "summary.json").string(), j.dump(2) + "\n");
    } catch (const std::runtime_error& e) {
      // The staging folder goes with the folder object: say what the user asked for.
      std::string why = e.what();
      const auto open = why.rfind(" (");
      throw std::runtime_error(folder->dir() + ": cannot write the flight" +
                               (open == std::string::npos ? std::string() : why.substr(open)) + "; nothing was written");
    }
    folder->commit();
  }
  if (!video_error.empty()) throw render::VideoError(video_error + " (the flight's summary.json was written)");
  return m;
}

namespace {

/// The world parameters of the scene a scenario's flight compiles (before the pilot's own choices).
sim::WorldParams modelParams(const ScenarioParams& s) {
  sim::WorldParams w = flight::cameraWorld(s, false);
  w.decoys = flight::targetSceneParams(s).decoyLooks();
  return w;
}

}  // namespace

std::string modelKey(const ScenarioParams& s) { return sim::sceneKey(modelParams(s)); }

void checkModel(const ScenarioParams& s, sim::SceneCache& scenes) { scenes.get(modelParams(s)); }

std::unique_ptr<flight::Flight> makeFlight(const ScenarioParams& s, bool with_video, std::unique_ptr<flight::Pilot> pilot,
                                           FlightResources* resources) {
  flight::FlightParams params = s;
  params.world = flight::cameraWorld(s, with_video);
  try {
    if (pilot) return std::make_unique<flight::Flight>(params, std::move(pilot), resources);
    return std::make_unique<flight::Flight>(params, resources);
  } catch (const flight::ParamError& e) {
    throw ConfigError(s.config.root().fileOf(e.key()) + ": " + e.key() + ": " + e.what());
  }
}

namespace {

nlohmann::json num(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

/// The relative state at capture (null where there was none).
nlohmann::json captureJson(const FlightMetrics& m) {
  return {{"relative_speed_mps", num(m.capture_relative_speed_mps)},
          {"horizontal_miss_m", num(m.capture_horizontal_miss_m)},
          {"vertical_offset_m", num(m.capture_vertical_offset_m)},
          {"relative_velocity_mps", {num(m.capture_relative_velocity_mps.x()), num(m.capture_relative_velocity_mps.y()),
                                     num(m.capture_relative_velocity_mps.z())}}};
}

/// Net physics: the target's entry into the net and what it did to the carrier.
nlohmann::json netJson(const FlightMetrics& m) {
  return {{"entry_time_s", num(m.net_entry_time_s)},     {"capture_impulse_ns", num(m.capture_impulse_ns)},
          {"peak_force_n", num(m.capture_peak_force_n)},   {"altitude_loss_m", num(m.capture_altitude_loss_m)},
          {"peak_tilt_deg", num(m.capture_peak_tilt_deg)}, {"retention_s", num(m.net_retention_s)}};
}

/// The cue's designation record (flights with a cue).
nlohmann::json cueJson(const FlightMetrics& m) {
  return {{"designated_s", m.cue_designated_s},
          {"designated_target_fraction", num(m.cue_designated_target_fraction)},
          {"first_designation_s", num(m.cue_first_designation_s)},
          {"target_at_handover", m.cue_target_at_handover < 0 ? nlohmann::json(nullptr)
                                                              : nlohmann::json(m.cue_target_at_handover == 1)},
          {"tracks_born", m.cue_tracks_born},
          {"tracks_confirmed", m.cue_tracks_confirmed},
          {"designations", m.cue_designations},
          {"tracks_dropped_by_designation", m.reacquisitions}};
}

/// The engagement from the pad: its times (from t = 0 unless named "from"), the cruise and top speeds, the touchdown.
nlohmann::json engagementJson(const FlightMetrics& m) {
  const flight::EngagementRecord& e = m.engagement_record;
  const double cue0 = e.first_designation_s;
  return {{"phase", m.engagement_phase},
          {"top_speed_mps", num(e.top_speed_mps)},
          {"cruise_speed_mps", num(e.cruise_speed_mps)},
          {"first_designation_s", num(e.first_designation_s)},
          {"launch_s", num(e.launch_s)},
          {"handover_s", num(e.handover_s)},
          {"handover_on_camera", e.handover_on_camera},
          {"capture_s", num(e.capture_s)},
          {"cue_to_capture_s", num(e.capture_s - cue0)},
          {"touchdown_s", num(e.touchdown_s)},
          {"time_to_land_s", num(e.touchdown_s - e.capture_s)},
          {"touchdown_speed_mps", num(e.touchdown_speed_mps)},
          {"touchdown_vertical_speed_mps", num(e.touchdown_vertical_speed_mps)},
          {"pad_error_m", num(e.pad_error_m)},
          {"max_speed_mps", num(m.max_speed_mps)},
          {"released_s", num(e.released_s)},
          {"release_mass_estimate_kg", num(e.release_mass_estimate_kg)},
          {"release_rule", e.release_rule == flight::ReleaseRule::kNone
                               ? nlohmann::json(nullptr)
                               : nlohmann::json(flight::releaseRuleName(e.release_rule))}};
}

/// What domain randomisation drew for this flight.
nlohmann::json randomizedJson(const FlightMetrics& m) {
  const sim::PhysicalVariation& v = m.random_draw.physics;
  return {{"mass_scale", v.mass_scale},
          {"inertia_scale", {v.inertia_scale.x(), v.inertia_scale.y(), v.inertia_scale.z()}},
          {"thrust_scale", v.thrust_scale},
          {"motor_tau_scale", v.motor_tau_scale},
          {"camera_tilt_deg", m.random_draw.camera_tilt_rad * 180.0 / M_PI},
          {"camera_tilt_azimuth_deg", m.random_draw.camera_tilt_azimuth_rad * 180.0 / M_PI}};
}

/// Time in each of the pilot's modes, by its own mode names.
nlohmann::json modesJson(const FlightMetrics& m) {
  nlohmann::json modes = nlohmann::json::object();
  for (std::size_t i = 0; i < m.mode_names.size(); ++i) modes[m.mode_names[i]] = m.time_in_mode_s[i];
  return modes;
}

/// How well the plans were tracked, and how far they asked beyond the envelope.
void addPlanTracking(nlohmann::json& j, const FlightMetrics& m) {
  j["tracking"] = {{"plan_error_0p5s_m", num(m.plan_error_0p5s_m)},
                   {"plan_error_1s_m", num(m.plan_error_1s_m)},
                   {"tracking_rms_vs_active_plan_m", num(m.tracking_rms_vs_active_plan_m)},
                   {"accel_cmd_vs_achieved_rms_mps2", num(m.accel_cmd_vs_achieved_rms_mps2)},
                   {"accel_ref_vs_achieved_rms_mps2", num(m.accel_ref_vs_achieved_rms_mps2)},
                   {"time_at_limit_s", m.time_at_limit_s}};
  j["plans"] = {{"max_planned_accel_mps2", num(m.max_planned_accel_mps2)},
                {"max_planned_up_accel_mps2", num(m.max_planned_up_accel_mps2)},
                {"planned_outside_envelope_fraction", num(m.planned_outside_envelope_fraction)},
                {"envelope_up_accel_mps2", num(m.envelope_up_accel_mps2)},
                {"envelope_horizontal_accel_mps2", num(m.envelope_horizontal_accel_mps2)}};
}

/// The camera, the detector and the target estimate.
void addSensing(nlohmann::json& j, const FlightMetrics& m) {
  j["detector"] = m.detector;
  j["render"] = {{"backend", m.render_backend}};
  if (!m.render_device.empty()) j["render"]["device"] = m.render_device;
  j["camera_frames"] = m.camera_frames;
  j["detection_rate_hz"] = m.detection_rate_hz;
  j["valid_detection_fraction"] = m.valid_detection_fraction;
  j["max_detection_gap_s"] = m.max_detection_gap_s;
  j["render_vs_analytic"] = {{"mean_px", num(m.mean_render_analytic_diff_px)},
                             {"max_px", num(m.max_render_analytic_diff_px)},
                             {"mean_d_m", num(m.mean_render_analytic_diff_d_m)},
                             {"max_d_m", num(m.max_render_analytic_diff_d_m)}};
  j["estimate"] = {{"estimate_rmse_position_m", num(m.estimate_rmse_position_m)},
                   {"estimate_rmse_velocity_m_s", num(m.estimate_rmse_velocity_m_s)},
                   {"estimate_ticks", m.estimate_ticks}};
}

/// The scheduled rotor failures, when detected and what they cost.
nlohmann::json rotorFailuresJson(const FlightMetrics& m) {
  nlohmann::json failures = nlohmann::json::array();
  for (const flight::ScheduledRotorFailure& r : m.rotor_failures) {
    failures.push_back({{"rotor", r.failure.rotor},
                        {"efficiency", r.failure.efficiency},
                        {"at_s", r.at_s},
                        {"detected_s", r.detected_s}});
  }
  return {{"failures", failures},
          {"altitude_loss_m", num(m.failure_altitude_loss_m)},
          {"max_tilt_deg", num(m.failure_max_tilt_deg)},
          {"max_yaw_rate_radps", num(m.failure_max_yaw_rate_radps)}};
}

}  // namespace

nlohmann::json summaryJson(const ScenarioParams& s, const FlightMetrics& m) {
  nlohmann::json j;
  j["outcome"] = outcomeName(m.outcome);
  if (!m.error.empty()) j["error"] = m.error;
  j["seed"] = s.seed;
  j["scenario"] = s.name;
  j["pilot"] = s.pilot.kind;
  j["sim_time_s"] = m.sim_time_s;
  j["wall_time_s"] = m.wall_time_s;
  j["real_time_factor"] = m.real_time_factor;
  j["loop_wall_time_s"] = m.loop_wall_time_s;
  j["physics_steps"] = m.physics_steps;
  j["min_ground_clearance_m"] = num(m.min_ground_clearance_m);
  j["time_to_catch_s"] = num(m.time_to_catch_s);
  j["energy"] = {{"rotor_energy_j", m.rotor_energy_j},
                 {"mean_rotor_power_w", m.sim_time_s > 0.0 ? m.rotor_energy_j / m.sim_time_s : 0.0},
                 {"peak_rotor_power_w", m.peak_rotor_power_w}};
  if (m.feasibility_known) {
    j["feasibility"] = {{"feasible", m.feasible}, {"earliest_feasible_s", num(m.earliest_feasible_s)}};
  }
  j["capture"] = captureJson(m);
  if (m.net_physics) j["net"] = netJson(m);
  if (s.decoys.count > 0) {
    j["decoys"] = {{"count", s.decoys.count}, {"frames_associated_to_a_decoy", m.decoy_frames}};
    if (s.decoys.designation_std_m > 0) j["decoys"]["tracks_dropped_by_designation"] = m.reacquisitions;
  }
  if (m.cue) j["cue"] = cueJson(m);
  if (m.engagement) j["engagement"] = engagementJson(m);
  if (m.randomized) j["randomized"] = randomizedJson(m);
  if (m.outcome == Outcome::kCollision) {
    j["collision"] = {{"relative_speed_mps", num(m.collision_relative_speed_mps)},
                      {"body_contact", m.collision_contact}};
  }
  j["mean_distance_m"] = m.mean_distance_m;
  j["final_distance_m"] = m.final_distance_m;
  j["mean_horizontal_error_m"] = m.mean_horizontal_error_m;
  j["mean_pixel_error_px"] = num(m.mean_pixel_error_px);
  j["time_in_mode_s"] = modesJson(m);
  j["modes"] = m.mode_names;  // in the pilot's order: log.csv's `mode` is an index into it
  addPlanTracking(j, m);
  addSensing(j, m);
  if (!m.rotor_failures.empty()) j["rotor_failures"] = rotorFailuresJson(m);
  j["replans"] = m.replans;
  j["mean_replan_us"] = m.mean_replan_us;
  j["video_frames"] = m.video_frames;
  // The configuration flown: every key in its declared type, each `auto` as
  // resolved, the seed this flight used; and the tree as given (docs/CONFIG.md).
  j["config"] = s.config.resolved();
  j["config"]["scenario"]["seed"] = s.seed;
  // render.backend: auto resolved to the backend that drew (kept as given when nothing was drawn).
  if (m.render_backend != "none") j["config"]["render"]["backend"] = m.render_backend;
  j["config_given"] = yamlToJson(s.config.tree());
  return j;
}

}  // namespace rmpcatch::runner
