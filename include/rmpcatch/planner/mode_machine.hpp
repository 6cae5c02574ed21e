#pragma once
// The flight-mode state machine (thesis §3.5.4, SPEC "Flight modes"). A pure
// function of the current mode and what the planner knows at a replanning; one
// transition per replanning.
//
//   priority 1  any mode, altitude < ground_enter          → prevent ground crash
//   prevent ground crash, altitude > ground_exit           → image rule (below)
//   follow:           outer fifth → recover; inner fifth (catching on) → catch;
//                     d > rd_enter (rd on) → recover distance
//   recover distance: outer fifth → recover; inner fifth (catching on) → catch;
//                     d < rd_exit → follow
//   recover:          inner three fifths → follow
//   catch:            outer fifth and d ≥ catch_no_recover_below → recover
//   image rule:       outer fifth → recover; inner fifth (catching on) → catch; else follow
// A target that is not in front of the camera (level with or below it) counts
// as being in the outer fifth. Without a target position nothing but the
// ground rule can fire: the mode is kept.
#include <Eigen/Core>

#include "rmpcatch/common/types.hpp"
#include "rmpcatch/planner/params.hpp"

namespace rmpcatch::planner {

/// What the mode machine looks at, all from one replanning.
struct ModeInputs {
  bool target_known = false;        ///< a valid detection was back-projected
  bool target_in_front = false;     ///< target above the camera plane (else "outside")
  Eigen::Vector2d uv_zero_tilt_px = Eigen::Vector2d::Zero();  ///< projection, zero roll/pitch
  double d_m = 0.0;                 ///< distance to the target
  double altitude_m = 1e9;          ///< height above the terrain straight below
  double descent_rate_mps = 0.0;    ///< max(0, -ż): how fast the carrier sinks (braking look-ahead)
};

/// Extra altitude the braking look-ahead adds to the ground thresholds:
/// v_down² / (2 ground_braking_decel), 0 when the look-ahead is off.
double groundBrakingMargin(const ModeInputs& in, const PlannerParams& p);

/// True when the target lies inside the centred region of `fraction` of the
/// image (|u| < q W/2 and |v| < q H/2).
bool insideRegion(const ModeInputs& in, double fraction, const CameraIntrinsics& cam);
/// True when the target lies outside the centred region of `fraction`
/// (|u| > q W/2 or |v| > q H/2), or is not in front of the camera.
bool outsideRegion(const ModeInputs& in, double fraction, const CameraIntrinsics& cam);

/// The mode for this replanning, given the mode of the previous one.
Mode nextMode(Mode current, const ModeInputs& in, const PlannerParams& params,
              const CameraIntrinsics& cam);

}  // namespace rmpcatch::planner
