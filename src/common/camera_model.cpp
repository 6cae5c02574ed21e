#include "rmpcatch/common/camera_model.hpp"

#include <cmath>

namespace rmpcatch {

void validateIntrinsics(const CameraIntrinsics& k) {
  if (k.width_px <= 0 || k.height_px <= 0) {
    throw CameraError("camera: image size must be positive, got " + std::to_string(k.width_px) + "x" +
                      std::to_string(k.height_px));
  }
  if (!(k.fx_px > 0) || !(k.fy_px > 0) || !std::isfinite(k.fx_px) || !std::isfinite(k.fy_px)) {
    throw CameraError("camera: focal lengths must be positive and finite");
  }
  if (std::fabs(k.fx_px - k.fy_px) > 1e-9 * k.fy_px) {
    throw CameraError("camera: fx (" + std::to_string(k.fx_px) + ") must equal fy (" + std::to_string(k.fy_px) +
                      "): MuJoCo 2.2.2 renders square pixels only");
  }
}

double fovyDeg(const CameraIntrinsics& k) {
  return 2.0 * std::atan(0.5 * k.height_px / k.fy_px) * 180.0 / M_PI;
}

Eigen::Vector2d projectPinhole(const CameraIntrinsics& k, const Vec3& p) {
  return Eigen::Vector2d(k.fx_px * p.x() / p.z(), k.fy_px * p.y() / p.z());
}

Vec3 backProjectPinhole(const CameraIntrinsics& k, const Eigen::Vector2d& uv, double d) {
  // stableNormalized: a ray far off the axis (|u| > fx) must not overflow; for
  // rays inside the image (|u/fx|, |v/fy| < 1) it equals normalized() bit for bit.
  const Vec3 ray(uv.x() / k.fx_px, uv.y() / k.fy_px, 1.0);
  return d * ray.stableNormalized();
}

Vec3 backProjectPolar(const CameraIntrinsics& k, double radius_px, double angle, double d) {
  const double r = radius_px / k.fx_px;          // tan of the angle off the optical axis
  const double z = d / std::sqrt(1.0 + r * r);  // depth
  const double rho = z * r;                     // distance off the axis
  return Vec3(rho * std::cos(angle), rho * std::sin(angle), z);
}

CameraModel::CameraModel(const CameraIntrinsics& k) : k_(k) { validateIntrinsics(k_); }

Eigen::Vector2d CameraModel::project(const Vec3& p) const { return projectPinhole(k_, p); }

Vec3 CameraModel::backProject(const Eigen::Vector2d& uv, double z) const {
  return Vec3(uv.x() * z / k_.fx_px, uv.y() * z / k_.fy_px, z);
}

Vec3 CameraModel::backProjectDistance(const Eigen::Vector2d& uv, double d) const {
  return backProjectPinhole(k_, uv, d);
}

Eigen::Vector2d CameraModel::uvFromPixel(double col, double row) const {
  return Eigen::Vector2d(col + 0.5 - 0.5 * k_.width_px, row + 0.5 - 0.5 * k_.height_px);
}

Eigen::Vector2d CameraModel::pixelFromUv(const Eigen::Vector2d& uv) const {
  return Eigen::Vector2d(uv.x() - 0.5 + 0.5 * k_.width_px, uv.y() - 0.5 + 0.5 * k_.height_px);
}

bool CameraModel::inImage(const Eigen::Vector2d& uv) const {
  return std::fabs(uv.x()) <= 0.5 * k_.width_px && std::fabs(uv.y()) <= 0.5 * k_.height_px;
}

CameraModel CameraModel::scaled(int w, int h) const {
  // Same aspect: W_new/W = H_new/H (exact integer comparison).
  if (static_cast<long long>(w) * k_.height_px != static_cast<long long>(h) * k_.width_px) {
    throw CameraError("camera: detection size " + std::to_string(w) + "x" + std::to_string(h) +
                      " must have the aspect ratio of " + std::to_string(k_.width_px) + "x" +
                      std::to_string(k_.height_px));
  }
  const double s = static_cast<double>(h) / k_.height_px;
  CameraIntrinsics k{w, h, k_.fx_px * s, k_.fy_px * s};
  return CameraModel(k);
}

Vec3 cameraFromWorld(const CarrierState& carrier, const Vec3& p_world) {
  return carrier.q_world_body.conjugate() * (p_world - carrier.p_world);
}

}  // namespace rmpcatch
