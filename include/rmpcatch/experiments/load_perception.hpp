#pragma once
// Reads the `camera:`, `detector:` and `video:` sections (config/perception.yaml
// is their schema and defaults) into the perception and render parameter structs,
// and builds the configured detector.
#include <cstdint>
#include <memory>
#include <string>

#include "rmpcatch/experiments/config.hpp"
#include "rmpcatch/perception/camera_sensor.hpp"
#include "rmpcatch/render/detector.hpp"
#include "rmpcatch/render/video.hpp"

namespace rmpcatch {

struct PerceptionConfig {
  CameraIntrinsics intrinsics;              ///< nominal camera
  perception::SensorParams sensor;          ///< rate, latency
  perception::NoiseParams noise;
  std::string detector_kind = "rendered";   ///< "rendered" | "analytic"
  render::RenderedDetectorParams rendered;  ///< includes intrinsics and detection size
  render::AnalyticWorldDetectorParams analytic;
  render::VideoParams video;

  /// fovy for sim::WorldParams::camera_fovy_deg.
  double fovyDeg() const;
  /// Smallest off-screen buffer the renderer needs for detection (+ videos when
  /// `with_video`): for sim::WorldParams::offscreen_width_px/height_px.
  int offscreenWidth(bool with_video) const;
  int offscreenHeight(bool with_video) const;
};

/// `root` is the configuration's root node; every key is required (the embedded
/// defaults provide them). Throws ConfigError naming file, key and range.
PerceptionConfig loadPerception(const ConfigNode& root);

/// The configured detector. `renderer` is needed (and must outlive the detector)
/// for kind "rendered"; it may be null for "analytic".
std::unique_ptr<render::Detector> makeDetector(const PerceptionConfig& config, render::Renderer* renderer);

/// The camera sensor of one flight (noise seeded from the flight seed).
perception::CameraSensor makeCameraSensor(const PerceptionConfig& config, std::uint64_t flight_seed);

}  // namespace rmpcatch
