#include "rmpcatch/flight/params.hpp"

#include <algorithm>

#include "rmpcatch/common/camera_model.hpp"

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

}  // namespace rmpcatch::flight
