#pragma once
// The analytic detector: the pinhole projection of the true target through the
// real carrier pose, with the validity rules of SPEC "Sensing noise" (out of the
// image, farther than the range limit, under the minimum area, behind the camera).
#include "rmpcatch/common/types.hpp"
#include "rmpcatch/common/camera_model.hpp"
#include "rmpcatch/perception/exposure.hpp"

namespace rmpcatch::perception {

/// What is known of the target's shape (models/target.xml).
struct TargetGeometry {
  double size_m = 0.4;        ///< rotor tip to rotor tip (D of the SPEC noise model)
  /// Silhouette seen from straight below: hull box + two arms + four rotor discs
  /// of models/target.xml, integrated numerically (0.0303 m²). Used to estimate the
  /// apparent area in pixels for the minimum-area rule.
  double area_m2 = 0.0303;
};

/// When a frame counts as "no detection" (SPEC), shared by both detectors.
struct ValidityParams {
  double max_range_m = 30.0;   ///< farther → invalid
  double min_area_px = 4.0;    ///< apparent area in nominal pixels; smaller → invalid
  double min_depth_m = 0.05;   ///< camera-frame z at or below this (behind / level) → invalid
};

/// Apparent area in pixels of a level planar target of area `area_m2` at camera-frame
/// position p_cam, the world's up axis being `n_cam` (unit, camera frame):
/// f² A |n·p̂| |p| / z³ (solid angle of the tilted patch over the pixel solid angle).
double apparentAreaPx(double f_px, double area_m2, const Vec3& p_cam, const Vec3& n_cam);

class AnalyticDetector {
 public:
  AnalyticDetector(const CameraModel& camera, const ValidityParams& validity, const TargetGeometry& target);

  /// Detection of the target at p_target_world seen from the carrier pose, frame time t_s.
  Detection detect(const CarrierState& carrier, const Vec3& p_target_world, double t_s) const;
  /// The same frame exposed over [t_s - T, t_s] (exposure.enabled()), the
  /// target moving at v_target_world: (u, v) the mean of the K sub-frame
  /// projections; the smear L the image distance between the exposure's ends;
  /// the apparent area that of the swept disc (sweptDiscAreaPx with
  /// lit_fraction) and the range d x sqrt(A / A_swept), as a size-based range
  /// would read it; invalid as detect() is at the middle of the exposure, or
  /// when the swept area is under the minimum. Without blur: detect().
  Detection detectBlurred(const CarrierState& carrier, const Vec3& p_target_world, const Vec3& v_target_world,
                          const ExposureParams& exposure, double lit_fraction, double t_s) const;

  const CameraModel& camera() const { return camera_; }
  const ValidityParams& validity() const { return validity_; }
  const TargetGeometry& target() const { return target_; }

 private:
  CameraModel camera_;
  ValidityParams validity_;
  TargetGeometry target_;
};

}  // namespace rmpcatch::perception
