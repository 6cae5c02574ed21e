#pragma once
// The upward camera as a pinhole in the thesis convention (SPEC "Frames and the
// camera"): camera frame = body frame, looking along +z; u along +x, v along +y,
// both measured from the image centre. Pure math, no MuJoCo.
//
// This is the one place where a point is projected into the image or an image
// point is turned back into a ray: perception (detectors, noise), the planner
// (Algorithm 1 `transform`), sim (the target's relative start) and the flight
// metrics all call it. The image task map of rmp/ (A.12) keeps its own closed
// form because it also needs the Jacobian.
#include <Eigen/Core>
#include <stdexcept>
#include <string>

#include "rmpcatch/common/types.hpp"

namespace rmpcatch {

/// Intrinsics that the renderer cannot reproduce (non-square pixels, bad sizes).
class CameraError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Throws CameraError unless the intrinsics are renderable by MuJoCo 2.2.2:
/// positive sizes and focal lengths, and fx == fy (2.2.2 has square pixels only,
/// the camera is set up by fovy alone).
void validateIntrinsics(const CameraIntrinsics& k);

/// Vertical field of view that gives fy at this image height: 2 atan(H/2 / fy), degrees.
/// This is the value the MJCF "up_camera" must get (sim::WorldParams::camera_fovy_deg).
double fovyDeg(const CameraIntrinsics& k);

/// u = fx x/z, v = fy y/z of a camera-frame point (z must be > 0).
Eigen::Vector2d projectPinhole(const CameraIntrinsics& k, const Vec3& p_cam);
/// The camera-frame point at Euclidean distance d_m on the ray of (u, v).
Vec3 backProjectPinhole(const CameraIntrinsics& k, const Eigen::Vector2d& uv_px, double d_m);
/// The camera-frame point at distance d_m seen at image radius radius_px in image
/// direction angle_rad (u = radius cos angle, v = radius sin angle); needs fx == fy.
Vec3 backProjectPolar(const CameraIntrinsics& k, double radius_px, double angle_rad, double d_m);

class CameraModel {
 public:
  explicit CameraModel(const CameraIntrinsics& k);

  const CameraIntrinsics& intrinsics() const { return k_; }
  int width() const { return k_.width_px; }
  int height() const { return k_.height_px; }
  double f() const { return k_.fx_px; }  ///< fx == fy (validated)

  /// u = fx x/z, v = fy y/z of a camera-frame point (z must be > 0).
  Eigen::Vector2d project(const Vec3& p_cam) const;
  /// The camera-frame point at depth z_cam on the ray of (u, v).
  Vec3 backProject(const Eigen::Vector2d& uv_px, double z_cam) const;
  /// The camera-frame point at Euclidean distance d_m on the ray of (u, v).
  Vec3 backProjectDistance(const Eigen::Vector2d& uv_px, double d_m) const;

  /// Pixel (col, row), counted from the top-left, fractional → (u, v):
  /// u = col + 0.5 - W/2, v = row + 0.5 - H/2 (integer col/row = pixel centre).
  Eigen::Vector2d uvFromPixel(double col, double row) const;
  Eigen::Vector2d pixelFromUv(const Eigen::Vector2d& uv_px) const;

  /// |u| <= W/2 and |v| <= H/2 (the image rectangle, edges included).
  bool inImage(const Eigen::Vector2d& uv_px) const;

  /// The same camera at another resolution of the same aspect (f scales with
  /// the height). Throws CameraError when the aspect ratio differs.
  CameraModel scaled(int width_px, int height_px) const;
  /// Detection pixels per nominal pixel of a scaled camera (width ratio).
  double scaleTo(const CameraModel& other) const { return static_cast<double>(other.width()) / width(); }

 private:
  CameraIntrinsics k_;
};

/// Camera frame of a world point: p_cam = R_wbᵀ (p_world - p_carrier). The camera
/// is the body frame at the body origin (models/hexacopter.xml "up_camera").
Vec3 cameraFromWorld(const CarrierState& carrier, const Vec3& p_world);

}  // namespace rmpcatch
