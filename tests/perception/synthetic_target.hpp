#pragma once
// A test image generator with no renderer: the silhouette of models/target.xml
// seen from below (hull box, two arms, four rotor discs) as a planar, level shape
// at the target's height, ray-cast through every pixel centre.
#include <cmath>
#include <cstdint>
#include <vector>

#include "rmpcatch/common/camera_model.hpp"

namespace rmpcatch::test {

inline bool insideTargetSilhouette(double x, double y) {
  if (std::fabs(x) <= 0.05 && std::fabs(y) <= 0.05) return true;
  const double a = 0.1061;
  auto seg = [&](double ax, double ay, double bx, double by, double r) {
    const double dx = bx - ax, dy = by - ay;
    double t = ((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy);
    t = std::fmin(1.0, std::fmax(0.0, t));
    const double ex = x - ax - t * dx, ey = y - ay - t * dy;
    return ex * ex + ey * ey <= r * r;
  };
  if (seg(-a, -a, a, a, 0.012) || seg(-a, a, a, -a, 0.012)) return true;
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      const double ex = x - sx * a, ey = y - sy * a;
      if (ex * ex + ey * ey <= 0.035 * 0.035) return true;
    }
  }
  return false;
}

/// Top-down RGB image: sky-blue background, magenta target at p_level (world axes,
/// relative to the camera) with yaw target_yaw; R_world_cam is the camera attitude.
inline std::vector<std::uint8_t> renderSynthetic(const CameraModel& cam, const Mat3& R_world_cam,
                                                 const Vec3& p_level, double target_yaw) {
  const int w = cam.width(), h = cam.height();
  std::vector<std::uint8_t> img(static_cast<std::size_t>(3 * w * h));
  const double c = std::cos(target_yaw), s = std::sin(target_yaw);
  for (int row = 0; row < h; ++row) {
    for (int col = 0; col < w; ++col) {
      const Eigen::Vector2d uv = cam.uvFromPixel(col, row);
      const Vec3 r = R_world_cam * Vec3(uv.x(), uv.y(), cam.f());
      std::uint8_t* px = &img[static_cast<std::size_t>(3 * (row * w + col))];
      px[0] = 140; px[1] = 178; px[2] = 230;
      if (!(r.z() > 0)) continue;
      const double k = p_level.z() / r.z();
      const double dx = k * r.x() - p_level.x(), dy = k * r.y() - p_level.y();
      if (insideTargetSilhouette(c * dx + s * dy, -s * dx + c * dy)) {
        px[0] = 255; px[1] = 0; px[2] = 255;
      }
    }
  }
  return img;
}

}  // namespace rmpcatch::test
