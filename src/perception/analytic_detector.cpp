#include "rmpcatch/perception/analytic_detector.hpp"

#include <cmath>

namespace rmpcatch::perception {

double apparentAreaPx(double f_px, double area_m2, const Vec3& p_cam, const Vec3& n_cam) {
  const double d = p_cam.norm();
  const double z = p_cam.z();
  if (!(z > 0.0) || !(d > 0.0)) return 0.0;
  return f_px * f_px * area_m2 * std::fabs(n_cam.dot(p_cam)) / (z * z * z);
}

AnalyticDetector::AnalyticDetector(const CameraModel& camera, const ValidityParams& validity,
                                   const TargetGeometry& target)
    : camera_(camera), validity_(validity), target_(target) {}

Detection AnalyticDetector::detect(const CarrierState& carrier, const Vec3& p_target_world, double t_s) const {
  Detection det;
  det.t_s = t_s;
  const Vec3 p_cam = cameraFromWorld(carrier, p_target_world);
  det.d_m = p_cam.norm();
  if (!(p_cam.z() > validity_.min_depth_m)) return det;  // behind the camera or level with it
  const Eigen::Vector2d uv = camera_.project(p_cam);
  det.u_px = uv.x();
  det.v_px = uv.y();
  if (!camera_.inImage(uv)) return det;
  if (det.d_m > validity_.max_range_m) return det;
  const Vec3 up_cam = carrier.q_world_body.conjugate() * Vec3::UnitZ();
  if (apparentAreaPx(camera_.f(), target_.area_m2, p_cam, up_cam) < validity_.min_area_px) return det;
  det.valid = true;
  return det;
}

}  // namespace rmpcatch::perception
