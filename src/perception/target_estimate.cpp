#include "rmpcatch/perception/target_estimate.hpp"

#include <cmath>

namespace rmpcatch::perception {

PlaneMoments planeMoments(const Blob& blob, const CameraModel& camera, const Mat3& R) {
  PlaneMoments out;
  if (!blob.found) return out;
  const double f = camera.f();
  const double half_w = 0.5 * camera.width();
  const double half_h = 0.5 * camera.height();
  const Vec3 step = R.col(0);  // one pixel along u
  double sw = 0.0, swx = 0.0, swy = 0.0, swqq = 0.0, sww = 0.0;
  out.above_horizon = true;
  for (const PixelRun& run : blob.runs) {
    const double v = run.row + 0.5 - half_h;
    const double u0 = run.col0 + 0.5 - half_w;
    Vec3 r = R.col(0) * u0 + R.col(1) * v + R.col(2) * f;
    for (int c = run.col0; c < run.col1; ++c, r += step) {
      const double rz = r.z();
      if (!(rz > 0.0)) {
        out.above_horizon = false;
        continue;
      }
      // Pixel → plane z = 1: q = r_xy / r_z; its area there is f / r_z³ (the pixel's
      // solid angle cos³α/f² times the plane area per solid angle |r|³/r_z³).
      const double inv = 1.0 / rz;
      const double w = f * inv * inv * inv;
      const double qx = r.x() * inv, qy = r.y() * inv;
      sw += w;
      swx += w * qx;
      swy += w * qy;
      swqq += w * (qx * qx + qy * qy);
      sww += w * w;
    }
  }
  out.pixels = blob.pixel_count;
  if (!(sw > 0.0)) return out;
  out.area = sw;
  out.centroid = Eigen::Vector2d(swx / sw, swy / sw);
  // Parallel-axis theorem, plus each pixel's own extent (a square of area w has
  // polar moment w²/6), so that small blobs are not biased low.
  out.polar = swqq - sw * out.centroid.squaredNorm() + sww / 6.0;
  return out;
}

TargetEstimate estimateTarget(const PlaneMoments& m, const TargetShape& shape, const Mat3& R) {
  TargetEstimate e;
  if (!m.above_horizon || !(m.polar > 0.0) || !(m.area > 0.0)) return e;
  // tanθ of the line of sight is |centroid| on the unit-height plane.
  const double j = shape.polar_moment_m4 * (1.0 + shape.oblique_moment_gain * m.centroid.norm());
  e.height_m = std::pow(j / m.polar, 0.25);
  // The centroid ray passes through the point centroid_height_m above the centre.
  const double lambda = e.height_m + shape.centroid_height_m;
  e.p_level = Vec3(lambda * m.centroid.x(), lambda * m.centroid.y(), e.height_m);
  e.p_cam = R.transpose() * e.p_level;
  e.ok = e.p_cam.z() > 0.0;
  return e;
}

void calibrateMoments(const PlaneMoments& m, const Vec3& p_true, TargetShape& shape) {
  const double h = p_true.z();
  shape.polar_moment_m4 = m.polar * h * h * h * h;
  shape.area_m2 = m.area * h * h;
}

void calibrateCentroidHeight(const PlaneMoments& m, const Vec3& p_true, TargetShape& shape) {
  // (T_z + h*) c = T_xy in the least-squares sense.
  const double cc = m.centroid.squaredNorm();
  if (!(cc > 1e-6)) return;  // a view from straight below says nothing about h*
  shape.centroid_height_m = m.centroid.dot(p_true.head<2>()) / cc - p_true.z();
}

void calibrateObliqueGain(const PlaneMoments& m, const Vec3& p_true, TargetShape& shape) {
  const double tan_theta = p_true.head<2>().norm() / p_true.z();
  if (!(tan_theta > 0.05)) return;
  const double h = p_true.z();
  const double ratio = m.polar * h * h * h * h / shape.polar_moment_m4;
  shape.oblique_moment_gain = (ratio - 1.0) / tan_theta;
}

}  // namespace rmpcatch::perception
