#include "rmpcatch/config/load_cue.hpp"

#include <cmath>

#include "rmpcatch/common/number_format.hpp"


namespace rmpcatch::config {

flight::CueParams loadCue(const ConfigNode& c) {
  constexpr double kDeg = M_PI / 180.0;
  flight::CueParams p;
  p.enabled = c.getBool("enabled");
  p.site = c.getVec3("site", Range::closed(-1e4, 1e4));
  p.rate_hz = c.getDouble("rate_hz", Range::closed(0.1, 100));
  p.latency_s = c.getDouble("latency_s", Range::closed(0, 10));
  p.detection_probability = c.getDouble("detection_probability", Range::closed(0, 1));
  p.max_range_m = c.getDouble("max_range_m", Range::openClosed(0, 1e5));
  const ConfigNode n = c.child("noise");
  p.range_std_m = n.getDouble("range_std_m", Range::closed(0, 1000));
  p.range_std_per_km_m = n.getDouble("range_std_per_km_m", Range::closed(0, 1000));
  p.azimuth_std_rad = n.getDouble("azimuth_std_deg", Range::closed(0, 30)) * kDeg;
  p.azimuth_std_per_km_rad = n.getDouble("azimuth_std_per_km_deg", Range::closed(0, 30)) * kDeg;
  p.elevation_std_rad = n.getDouble("elevation_std_deg", Range::closed(0, 30)) * kDeg;
  p.elevation_std_per_km_rad = n.getDouble("elevation_std_per_km_deg", Range::closed(0, 30)) * kDeg;
  const ConfigNode f = c.child("false_targets");
  p.false_targets = f.getInt("count", Range::closed(0, 100));
  p.false_distance_min_m = f.getDouble("distance_min_m", Range::closed(0, 1e4));
  p.false_distance_max_m = f.getDouble("distance_max_m", Range::closed(0, 1e4));
  requireAtLeast({f, "distance_max_m"}, p.false_distance_max_m, {f, "distance_min_m"}, p.false_distance_min_m);
  p.false_speed_mps = f.getDouble("speed_mps", Range::closed(0, 50));
  p.false_turn_std_rad_per_sqrt_s = f.getDouble("turn_std_deg_per_sqrt_s", Range::closed(0, 360)) * kDeg;
  p.clutter_per_scan = c.getDouble("clutter_per_scan", Range::closed(0, 100));
  p.acquire_timeout_s = c.getDouble("acquire_timeout_s", Range::closed(0, 600));
  const ConfigNode t = c.child("track");
  auto& tp = p.tracker;
  tp.gate_probability = t.getDouble("gate_probability", Range::open(0, 1));
  tp.confirm_window = t.getInt("confirm_window", Range::closed(1, 32));
  tp.confirm_hits = t.getInt("confirm_hits", Range::closed(1, tp.confirm_window));
  tp.delete_after_misses = t.getInt("delete_after_misses", Range::closed(1, 1000));
  tp.delete_position_std_m = t.getDouble("delete_position_std_m", Range::openClosed(0, 1e4));
  tp.accel_std_mps2 = t.getDouble("accel_std_mps2", Range::closed(0, 100));
  tp.initial_speed_std_mps = t.getDouble("initial_speed_std_mps", Range::openClosed(0, 100));
  const ConfigNode d = c.child("designate");
  p.designate = d.getEnum("rule", {"handover", "first"}) == "handover" ? flight::CueParams::Designate::kHandover
                                                                       : flight::CueParams::Designate::kFirst;
  p.handover_std_m = d.getDouble("handover_std_m", Range::closed(0, 1000));
  tp.handover_radius_m = d.getDouble("radius_m", Range::closed(0, 1e4));
  tp.handover_speed_mps = d.getDouble("speed_mps", Range::closed(0, 100));
  tp.handover_ambiguity_ratio = d.getDouble("ambiguity_ratio", Range::closed(0, 1));
  return p;
}

}  // namespace rmpcatch::config
