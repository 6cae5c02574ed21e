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

Detection AnalyticDetector::detectBlurred(const CarrierState& carrier, const Vec3& p_target_world,
                                          const Vec3& v_target_world, const ExposureParams& e, double lit_fraction,
                                          double t_s) const {
  if (!e.enabled()) return detect(carrier, p_target_world, t_s);
  Detection det;
  det.t_s = t_s;
  const double mid = 0.5 * e.exposure_s;
  auto camPoint = [&](double tau) {
    return cameraFromWorld(backExtrapolate(carrier, tau), p_target_world - tau * v_target_world);
  };
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double range = 0.0;
  for (int j = 0; j < e.samples; ++j) {
    const Vec3 p = camPoint(e.offset_s(j));
    if (!(p.z() > validity_.min_depth_m)) return det;
    sum += camera_.project(p);
    range += p.norm();
  }
  const Eigen::Vector2d uv = sum / e.samples;
  const Vec3 p0 = camPoint(0.0), p1 = camPoint(e.exposure_s);
  if (!(p0.z() > validity_.min_depth_m) || !(p1.z() > validity_.min_depth_m)) return det;
  const double smear = (camera_.project(p0) - camera_.project(p1)).norm();
  const Vec3 p_mid = camPoint(mid);
  const Vec3 up_cam = backExtrapolate(carrier, mid).q_world_body.conjugate() * Vec3::UnitZ();
  const double area = apparentAreaPx(camera_.f(), target_.area_m2, p_mid, up_cam);
  const double swept = sweptDiscAreaPx(area, smear, lit_fraction);
  det.u_px = uv.x();
  det.v_px = uv.y();
  range /= e.samples;
  if (!camera_.inImage(uv) || range > validity_.max_range_m || swept < validity_.min_area_px || !(swept > 0.0)) {
    det.d_m = range;
    return det;
  }
  det.d_m = range * std::sqrt(area / swept);
  det.valid = true;
  return det;
}

}  // namespace rmpcatch::perception
