#pragma once
// From a segmented blob to the target's position. The blob's pixels are back-
// projected (with the camera's real attitude) onto a level plane one metre above
// the camera; on that plane the target's silhouette is an undistorted, scaled copy
// of its view from straight below, so
//   - the weighted centroid is the target centre's ray (no perspective bias), and
//   - the polar second moment ∫(x²+y²) dA scales as 1/Δz⁴ (Δz = height of the
//     target above the camera) and does not depend on the target's yaw.
// The moment is dominated by the rotors and arms at the silhouette's rim, so the
// hull's side faces seen obliquely change it little (unlike the plain area).
#include <Eigen/Core>

#include "rmpcatch/common/types.hpp"
#include "rmpcatch/perception/blob_detector.hpp"
#include "rmpcatch/common/camera_model.hpp"

namespace rmpcatch::perception {

/// Shape constants of the target's silhouette as the estimator uses them.
/// Defaults: models/target.xml integrated numerically; render::RenderedDetector
/// recalibrates them from renders of the loaded model.
struct TargetShape {
  double polar_moment_m4 = 4.14e-4;  ///< ∫(x²+y²) dA of the silhouette from below, about its centroid
  double area_m2 = 0.0303;           ///< silhouette area from below
  /// Height above the body origin of the point whose image is the silhouette's
  /// centroid (the rotors sit 15 mm above the arms, so it is not the origin).
  double centroid_height_m = 0.0;
  /// Seen at an angle θ from the vertical, the target's thickness (hull, arms,
  /// rotors) smears its silhouette on the plane by ~thickness·tanθ: to first order
  /// the polar moment grows as (1 + k tanθ). k is calibrated from oblique views.
  double oblique_moment_gain = 0.0;
};

/// Moments of a blob on the level plane at unit height above the camera, in the
/// world-aligned, camera-centred frame (x, y per metre of height).
struct PlaneMoments {
  int pixels = 0;
  double area = 0.0;                 ///< Σ pixel area on the plane
  Eigen::Vector2d centroid{0.0, 0.0};
  double polar = 0.0;                ///< ∫ |q - centroid|² dA on the plane
  bool above_horizon = false;        ///< every pixel's ray points upwards (required)
};

/// `camera` is the camera the blob was found in (the detection resolution);
/// R_world_cam rotates camera vectors into world axes.
PlaneMoments planeMoments(const Blob& blob, const CameraModel& camera, const Mat3& R_world_cam);

struct TargetEstimate {
  bool ok = false;
  Vec3 p_level = Vec3::Zero();  ///< target centre, world axes, relative to the camera
  Vec3 p_cam = Vec3::Zero();    ///< the same in the camera frame
  double height_m = 0.0;        ///< Δz estimated from the polar moment
};

TargetEstimate estimateTarget(const PlaneMoments& m, const TargetShape& shape, const Mat3& R_world_cam);

/// Calibration from a blob whose true target position is known (world axes,
/// relative to the camera): polar moment and area from a view from below,
/// centroid height from an oblique view (least squares along the centroid ray).
void calibrateMoments(const PlaneMoments& m, const Vec3& p_level_true, TargetShape& shape);
void calibrateCentroidHeight(const PlaneMoments& m, const Vec3& p_level_true, TargetShape& shape);
/// k of (1 + k tanθ) from an oblique view (needs polar_moment_m4 calibrated first).
void calibrateObliqueGain(const PlaneMoments& m, const Vec3& p_level_true, TargetShape& shape);

}  // namespace rmpcatch::perception
