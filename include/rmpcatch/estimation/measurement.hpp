#pragma once
// From a detection to a world-frame position measurement and its noise model
// (docs/ESTIMATION.md "Measurement model"). The detection (u, v, d) is turned
// back into the camera-frame point with the project's camera model (exactly:
// the SPEC noise is applied to that point, then projected), then into the world
// with the carrier pose at the frame time (camera = body frame):
//   z = p_carrier + R_wb backProjectPinhole(u, v, d).
// To first order the SPEC noise on that point is N(p_cam) η with η the unit
// Gauss–Markov state of the camera axes:
//   N = [ s_xy e_x | s_xy e_y | s_z p_cam / z_cam ],
// s_xy = z std_px / f (lateral, at the target's depth) and s_z the size-based
// depth std (the depth error scales the point along its ray).
#include <Eigen/Core>

#include "rmpcatch/common/types.hpp"
#include "rmpcatch/estimation/params.hpp"

namespace rmpcatch::estimation {

/// SPEC lateral noise std at depth z_cam: z std_px / f, m.
double lateralNoiseStdM(const SensorNoiseModel& m, double f_px, double z_cam);
/// SPEC depth noise std at depth z_cam: |D f / (e + f D / z) − z|, m.
double depthNoiseStdM(const SensorNoiseModel& m, double f_px, double z_cam);

/// The camera-frame noise gain N(p_cam): SPEC noise ≈ N η, η ~ unit per axis.
Mat3 noiseGainCamera(const SensorNoiseModel& m, double f_px, const Vec3& p_cam);
/// Covariance of the extra white noise at p_cam, camera frame.
Mat3 whiteNoiseCovCamera(const SensorNoiseModel& m, double f_px, const Vec3& p_cam);

/// The detection's target position in the world and in the camera frame.
struct PositionMeasurement {
  double t_s = 0.0;
  Vec3 z_world = Vec3::Zero();
  Vec3 p_cam = Vec3::Zero();
  Vec3 camera_p_world = Vec3::Zero();
  Mat3 R_world_cam = Mat3::Identity();
};

/// `camera_pose`: the carrier (= camera) pose at the frame time det.t_s.
PositionMeasurement positionMeasurement(const Detection& det, const CarrierState& camera_pose,
                                        const CameraIntrinsics& k);

/// Data association (issue 10, decoys): the squared Mahalanobis distance of a
/// candidate detection from a predicted target position with covariance P_pp,
/// with the sensor noise (coloured + white) of `m` at the candidate's point.
double associationDistance2(const Vec3& predicted_p_world, const Mat3& P_pp, const Detection& det,
                            const CarrierState& camera_pose, const CameraIntrinsics& k, const SensorNoiseModel& m);

}  // namespace rmpcatch::estimation
