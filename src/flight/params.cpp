#include "rmpcatch/flight/params.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "rmpcatch/common/camera_model.hpp"
#include "rmpcatch/common/rng.hpp"
#include "rmpcatch/common/seed_streams.hpp"

namespace rmpcatch::flight {

double PerceptionParams::fovyDeg() const { return rmpcatch::fovyDeg(intrinsics); }

int PerceptionParams::offscreenWidth(bool with_video) const {
  int w = rendered.width_px > 0 ? rendered.width_px : intrinsics.width_px;
  if (with_video && video.camera_enabled) w = std::max(w, video.camera_width_px);
  if (with_video && video.chase_enabled) w = std::max(w, video.chase_width_px);
  return w;
}

int PerceptionParams::offscreenHeight(bool with_video) const {
  int h = rendered.height_px > 0 ? rendered.height_px : intrinsics.height_px;
  if (with_video && video.camera_enabled) h = std::max(h, video.camera_height_px);
  if (with_video && video.chase_enabled) h = std::max(h, video.chase_height_px);
  return h;
}

Quat RandomDraw::cameraMount() const {
  if (camera_tilt_rad == 0.0) return Quat::Identity();
  const Vec3 axis(std::cos(camera_tilt_azimuth_rad), std::sin(camera_tilt_azimuth_rad), 0.0);
  return Quat(Eigen::AngleAxisd(camera_tilt_rad, axis));
}

sim::WorldParams cameraWorld(const FlightParams& p, bool with_video) {
  sim::WorldParams w = p.world;
  w.camera_fovy_deg = p.perception.fovyDeg();
  w.offscreen_width_px = p.perception.offscreenWidth(with_video);
  w.offscreen_height_px = p.perception.offscreenHeight(with_video);
  return w;
}

sim::TargetSceneParams targetSceneParams(const FlightParams& p) {
  if (p.decoys.count > 0 && p.decoys.kinds.empty()) {
    throw ParamError("decoys.kinds", "must list at least one kind when decoys.count > 0");
  }
  sim::TargetSceneParams s;
  s.path = p.target_path;
  s.evader = p.target_evader;
  s.evader.cruise_speed_mps = p.target_path.speed_mps;
  s.wind = p.wind.enabled();
  s.wind_response = p.target_wind;
  s.decoy_count = p.decoys.count;
  s.decoy_distance_min_m = p.decoys.distance_min_m;
  s.decoy_distance_max_m = p.decoys.distance_max_m;
  s.decoy_kinds = p.decoys.kinds;
  return s;
}

Vec3 targetStart(const FlightParams& s, std::uint64_t seed) {
  if (s.target_start == FlightParams::TargetStart::kAbsolute) return s.target_position;
  Rng rng(streamSeed(seed, SeedStream::kTargetStart));
  const double d = rng.uniform(s.target_distance_min_m, s.target_distance_max_m);
  const double angle = rng.uniform(0.0, 2.0 * M_PI);
  return sim::relativeStart(s.carrier_start, s.carrier_yaw_rad, d, s.target_pixel_error_px, angle,
                            s.perception.intrinsics);
}

void checkThrustLimits(const control::ControllerParams& c, const VehicleParams& v) {
  const double capacity_n = static_cast<double>(v.rotors.size()) * v.rotor_thrust_max_n;
  const double weight_fraction = v.mass_kg * v.gravity_mps2 / capacity_n;
  if (!(c.thrust_max_fraction > weight_fraction)) {
    throw ParamError("controller.thrust.max_fraction",
                     "must be above the hover fraction " + std::to_string(weight_fraction) + " of this airframe (" +
                         std::to_string(v.mass_kg) + " kg, " + std::to_string(capacity_n) + " N), got " +
                         std::to_string(c.thrust_max_fraction));
  }
  if (!(c.thrust_min_fraction < weight_fraction)) {
    throw ParamError("controller.thrust.min_fraction",
                     "must be below the hover fraction " + std::to_string(weight_fraction) + " of this airframe, got " +
                         std::to_string(c.thrust_min_fraction));
  }
}

void checkAcrossKeys(const FlightParams& p, bool net_rule) {
  const sim::NetPhysicsParams& net = p.world.net_physics;
  if (net.enabled && !net_rule) {
    throw ParamError("net.physics", "needs the net catch rule (outcome.catch_rule: net) and a pilot that uses the camera");
  }
  if (net.enabled && !(net.target_thrust_max_n > net.target_mass_kg * 9.81)) {
    throw ParamError("target.thrust_max_n", "must exceed the target's weight (target.mass_kg x 9.81 N)");
  }
  // The designation of decoys.designation_* is the old cue, used only among
  // decoys; the cue sensor (cue.*) replaces it and designates without decoys.
  if (p.decoys.designation_std_m > 0.0 && p.decoys.count == 0) {
    throw ParamError("decoys.designation_std_m",
                     "is used only among decoys (decoys.count > 0); for a ground sensor's designation without decoys "
                     "set cue.enabled: true instead (docs/CONFIG.md \"cue\")");
  }
  if (p.cue.enabled && p.decoys.designation_std_m > 0.0) {
    throw ParamError("cue.enabled", "cannot be combined with decoys.designation_std_m > 0 (two designations); set "
                                    "decoys.designation_std_m: 0, the cue designates the target (docs/CONFIG.md \"cue\")");
  }
}

RandomDraw drawRandomization(const RandomizeParams& r, std::uint64_t seed) {
  RandomDraw d;
  if (!r.enabled) return d;
  Rng rng(streamSeed(seed, SeedStream::kRandomize));
  auto around1 = [&](double f) { return rng.uniform(1.0 - f, 1.0 + f); };
  d.physics.mass_scale = around1(r.mass_fraction);
  for (int i = 0; i < 3; ++i) d.physics.inertia_scale[i] = around1(r.inertia_fraction);
  for (double& t : d.physics.thrust_scale) t = around1(r.thrust_coeff_fraction);
  d.physics.motor_tau_scale = around1(r.motor_tau_fraction);
  d.camera_tilt_rad = rng.uniform(0.0, r.camera_tilt_max_rad);
  d.camera_tilt_azimuth_rad = rng.uniform(0.0, 2.0 * M_PI);
  return d;
}

}  // namespace rmpcatch::flight
