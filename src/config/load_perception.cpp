#include "rmpcatch/config/load_perception.hpp"

#include <algorithm>

#include "rmpcatch/common/number_format.hpp"

#include "rmpcatch/common/camera_model.hpp"
#include "rmpcatch/render/gl_context.hpp"
#include "rmpcatch/render/video.hpp"

namespace rmpcatch::config {

namespace {

// camera: intrinsics, timing, dropouts, exposure and the detection size.
void loadCamera(const ConfigNode& cam, flight::PerceptionParams& c) {
  c.intrinsics.width_px = cam.getInt("width_px", Range::closed(16, 8192));
  c.intrinsics.height_px = cam.getInt("height_px", Range::closed(16, 8192));
  c.intrinsics.fx_px = cam.getDouble("fx_px", Range::above(0.0));
  c.intrinsics.fy_px = cam.getDouble("fy_px", Range::above(0.0));
  try {
    validateIntrinsics(c.intrinsics);
  } catch (const CameraError& e) {
    failAcross({{cam, "fy_px"}, {cam, "fx_px"}}, e.what());
  }
  // At least 0.1 frames per second: a slower camera is no camera (and a rate
  // near 0 is a frame period of ~forever).
  c.timing.rate_hz = cam.getDouble("rate_hz", Range::closed(0.1, 500.0));
  c.timing.latency_s = cam.getDouble("latency_s", Range::closed(0.0, 1.0));
  c.dropouts.rate = cam.getDouble("dropout_rate", Range::closed(0.0, 0.9));
  c.dropouts.mean_burst_frames = cam.getDouble("dropout_mean_burst_frames", Range::closed(1.0, 1000.0));
  if (c.dropouts.rate / (1.0 - c.dropouts.rate) > c.dropouts.mean_burst_frames) {
    failAcross({{cam, "dropout_mean_burst_frames"}, {cam, "dropout_rate"}},
               "must be >= dropout_rate / (1 - dropout_rate) = " + formatNumber(c.dropouts.rate / (1.0 - c.dropouts.rate)) +
                   ", got " + formatNumber(c.dropouts.mean_burst_frames));
  }
  c.exposure.exposure_s = cam.getDouble("exposure_s", Range::closed(0.0, 0.1));
  c.exposure.samples = cam.getInt("exposure_samples", Range::closed(2, 32));
  const int dw = cam.getInt("detection_width_px", Range::closed(0, 8192));
  const int dh = cam.getInt("detection_height_px", Range::closed(0, 8192));
  if ((dw == 0) != (dh == 0)) {
    failAcross({{cam, "detection_height_px"}, {cam, "detection_width_px"}},
               "detection_width_px and _height_px must both be 0 or both set");
  }
  if (dw > 0) {
    try {
      (void)CameraModel(c.intrinsics).scaled(dw, dh);
    } catch (const CameraError& e) {
      failAcross({{cam, "detection_width_px"}, {cam, "detection_height_px"}, {cam, "width_px"}, {cam, "height_px"},
                  {cam, "fx_px"}, {cam, "fy_px"}},
                 e.what());
    }
  }
  c.rendered.width_px = dw;
  c.rendered.height_px = dh;
  const ConfigNode gim = cam.child("gimbal");
  c.gimbal.enabled = gim.getBool("enabled");
  c.gimbal.max_angle_rad = gim.getDouble("max_angle_deg", Range::openClosed(0.0, 90.0)) * M_PI / 180.0;
  c.gimbal.rate_rad_s = gim.getDouble("rate_dps", Range::openClosed(0.0, 3600.0)) * M_PI / 180.0;
}

// detector: the analytic and the rendered detector (border blobs: the world's
// `auto`), and the pixel noise added to either.
void loadDetector(const ConfigNode& det, bool thesis_world, flight::PerceptionParams& c) {
  c.detector = det.getEnum("kind", {"rendered", "analytic"}) == "analytic" ? flight::PerceptionParams::Detector::kAnalytic
                                                                          : flight::PerceptionParams::Detector::kRendered;
  perception::ValidityParams validity;
  validity.max_range_m = det.getDouble("max_range_m", Range::above(0.0));
  validity.min_area_px = det.getDouble("min_area_px", Range::atLeast(0.0));
  validity.min_depth_m = det.getDouble("min_depth_m", Range::atLeast(0.0));
  perception::TargetGeometry target;
  target.size_m = det.getDouble("target_size_m", Range::above(0.0));
  target.area_m2 = det.getDouble("target_area_m2", Range::above(0.0));

  c.analytic.validity = validity;
  c.analytic.target = target;
  c.analytic.terrain_occlusion = det.getBool("analytic_terrain_occlusion");

  render::RenderedDetectorParams& r = c.rendered;
  r.nominal = c.intrinsics;
  r.validity = validity;
  r.hide_non_target = det.getBool("hide_non_target");
  r.occlusion_margin_m = det.getDouble("occlusion_margin_m", Range::atLeast(0.0));
  r.roi = det.getBool("roi");
  r.calibrate = det.getBool("calibrate");
  // auto: dropped unless in the thesis's world (its rule: every blob measured).
  const std::string border = det.getEnum("border_blobs", {"auto", "keep", "drop"});
  r.drop_border_blobs = border == "drop" || (border == "auto" && !thesis_world);
  det.record("border_blobs", r.drop_border_blobs ? "drop" : "keep");
  r.shape.area_m2 = target.area_m2;
  const ConfigNode colour = det.child("colour");
  r.colour.min_r = colour.getInt("min_r", Range::closed(0, 255));
  r.colour.max_g = colour.getInt("max_g", Range::closed(0, 255));
  r.colour.min_b = colour.getInt("min_b", Range::closed(0, 255));

  const ConfigNode noise = det.child("noise");
  c.noise.enabled = noise.getBool("enabled");
  c.noise.std_px = noise.getDouble("std_px", Range::atLeast(0.0));
  c.noise.size_error_px = noise.getDouble("size_error_px", Range::atLeast(0.0));
  c.noise.correlation_time_s = noise.getDouble("correlation_time_s", Range::atLeast(0.0));
  c.noise.target_size_m = target.size_m;
}

// video: the camera and chase videos and their encoder.
void loadVideo(const ConfigNode& v, flight::PerceptionParams& c) {
  c.video.camera_enabled = v.getBool("camera");
  c.video.chase_enabled = v.getBool("chase");
  auto even = [&](const char* key) {
    const int x = v.getInt(key, Range::closed(16, 8192));
    if (x % 2) v.fail(key, "must be even (H.264 yuv420p), got " + std::to_string(x));
    return x;
  };
  c.video.camera_width_px = even("camera_width_px");
  c.video.camera_height_px = even("camera_height_px");
  c.video.chase_width_px = even("chase_width_px");
  c.video.chase_height_px = even("chase_height_px");
  c.video.fps = v.getDouble("fps", Range::closed(1.0, 240.0));
  c.video.encoder.ffmpeg = render::ffmpegProgram();  // never from a scenario: it would choose a program to run
  c.video.encoder.crf = v.getInt("crf", Range::closed(0, 51));
  c.video.encoder.preset = v.getEnum("preset", {"ultrafast", "superfast", "veryfast", "faster", "fast", "medium",
                                                "slow", "slower", "veryslow"});
  c.video.chase_distance_m = v.getDouble("chase_distance_m", Range::above(0.0));
  c.video.chase_azimuth_deg = v.getDouble("chase_azimuth_deg", Range::closed(-360.0, 360.0));
  c.video.chase_elevation_deg = v.getDouble("chase_elevation_deg", Range::closed(-90.0, 90.0));
  c.video.chase_trail_s = v.getDouble("chase_trail_s", Range::closed(0.0, 60.0));
  c.video.chase_inset_fraction = v.getDouble("chase_inset_fraction", Range::closed(0.0, 0.5));
  c.video.chase_telemetry = v.getBool("chase_telemetry");
  const ConfigNode f = v.child("chase_framing");
  render::ChaseFramingParams& cf = c.video.chase_framing;
  cf.min_fill = f.getDouble("min_fill", Range::closed(0.0, 0.95));
  cf.closest_distance_m = f.getDouble("closest_distance_m", Range::openClosed(0.0, 100.0));
  if (cf.closest_distance_m > c.video.chase_distance_m) {
    failAcross({{f, "closest_distance_m"}, {v, "chase_distance_m"}},
               "must be at most video.chase_distance_m (" + formatNumber(c.video.chase_distance_m) + "), got " +
                   formatNumber(cf.closest_distance_m));
  }
  cf.box_ndc = f.getDouble("box_ndc", Range::openClosed(0.0, 1.0));
  cf.aim_box_ndc = f.getDouble("aim_box_ndc", Range::openClosed(0.0, 1.0));
  if (cf.aim_box_ndc > cf.box_ndc) {
    failAcross({{f, "aim_box_ndc"}, {f, "box_ndc"}},
               "must be at most box_ndc (" + formatNumber(cf.box_ndc) + "), got " + formatNumber(cf.aim_box_ndc));
  }
  cf.body_radius_m = f.getDouble("body_radius_m", Range::openClosed(0.0, 5.0));
  cf.time_constant_s = f.getDouble("time_constant_s", Range::closed(0.0, 10.0));
  cf.closing_time_constant_s = f.getDouble("closing_time_constant_s", Range::closed(0.0, 10.0));
  cf.min_side_angle_deg = f.getDouble("min_side_angle_deg", Range::closed(0.0, 90.0));
}

// replay: the HTML report's 3D replay settings. The flight does not use them
// (the report's page reads them from summary.json's config); checked here so a
// bad value is the same one-line error as any other key.
void checkReplay(const ConfigNode& r) {
  r.getDouble("trail_s", Range::closed(0.0, 3600.0));
  r.getDouble("frustum_depth_m", Range::openClosed(0.0, 100.0));
  const double lo = r.getDouble("follow_min_distance_m", Range::openClosed(0.0, 1000.0));
  const double hi = r.getDouble("follow_max_distance_m", Range::openClosed(0.0, 1000.0));
  if (!(hi > lo)) {
    failAcross({{r, "follow_max_distance_m"}, {r, "follow_min_distance_m"}},
               "must be above follow_min_distance_m (" + formatNumber(lo) + "), got " + formatNumber(hi));
  }
  static const std::vector<std::string> kLayers = {"trails", "estimate", "frustum", "plan",
                                                   "covariance", "decoys", "terrain"};
  const YAML::Node h = r.yaml()["hidden_layers"];
  nlohmann::json names = nlohmann::json::array();
  if (h && !h.IsNull()) {
    if (!h.IsSequence()) r.fail("hidden_layers", "must be a list of layer names (allowed: trails, estimate, frustum, plan, covariance, decoys, terrain)");
    for (const auto& x : h) {
      const std::string name = x.IsScalar() ? x.as<std::string>() : std::string("(not a name)");
      if (std::find(kLayers.begin(), kLayers.end(), name) == kLayers.end()) {
        r.fail("hidden_layers", "unknown layer '" + name + "' (allowed: trails, estimate, frustum, plan, covariance, decoys, terrain)");
      }
      names.push_back(name);
    }
  }
  r.record("hidden_layers", names);  // summary.json's config has it, as every key read
}

}  // namespace

flight::PerceptionParams loadPerception(const ConfigNode& root, bool thesis_world) {
  flight::PerceptionParams c;
  loadCamera(root.child("camera"), c);
  loadDetector(root.child("detector"), thesis_world, c);
  loadVideo(root.child("video"), c);
  checkReplay(root.child("replay"));
  const ConfigNode rnd = root.child("render");
  c.render_backend = render::backendFromName(rnd.getEnum("backend", {"osmesa", "egl", "auto"}));
  if (c.render_backend == render::Backend::kEgl && !render::eglBuilt()) {
    rnd.fail("backend", "egl: this build has no EGL backend (CMake found no EGL: install libegl-dev and rebuild); use osmesa or auto");
  }
  return c;
}

}  // namespace rmpcatch::config
