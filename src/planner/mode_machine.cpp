#include "rmpcatch/planner/mode_machine.hpp"

#include <algorithm>

#include <cmath>

namespace rmpcatch::planner {

bool insideRegion(const ModeInputs& in, double fraction, const CameraIntrinsics& cam) {
  if (!in.target_in_front) return false;
  return std::fabs(in.uv_zero_tilt_px.x()) < 0.5 * fraction * cam.width_px &&
         std::fabs(in.uv_zero_tilt_px.y()) < 0.5 * fraction * cam.height_px;
}

bool outsideRegion(const ModeInputs& in, double fraction, const CameraIntrinsics& cam) {
  if (!in.target_in_front) return true;  // level with or below the camera: not in the image
  return std::fabs(in.uv_zero_tilt_px.x()) > 0.5 * fraction * cam.width_px ||
         std::fabs(in.uv_zero_tilt_px.y()) > 0.5 * fraction * cam.height_px;
}

namespace {

// The image rule used on leaving prevent ground crash (§3.5.4: "back to
// follow, recover or catch mode, depending on the target position").
Mode imageRule(const ModeInputs& in, const PlannerParams& p, const CameraIntrinsics& cam) {
  if (outsideRegion(in, p.recover_region_fraction, cam)) return Mode::kRecover;
  if (p.catching_enabled && insideRegion(in, p.catch_region_fraction, cam)) return Mode::kCatch;
  return Mode::kFollow;
}

// Follow's rules; image switches come before the distance switch (a target
// about to be lost matters more, and §3.5.3 says far targets go to catch).
Mode followRules(const ModeInputs& in, const PlannerParams& p, const CameraIntrinsics& cam) {
  if (outsideRegion(in, p.recover_region_fraction, cam)) return Mode::kRecover;
  if (p.catching_enabled && insideRegion(in, p.catch_region_fraction, cam)) return Mode::kCatch;
  if (p.recover_distance_enabled && in.d_m > p.recover_distance_enter_m) {
    return Mode::kRecoverDistance;
  }
  return Mode::kFollow;
}

}  // namespace

double groundBrakingMargin(const ModeInputs& in, const PlannerParams& p) {
  if (!(p.ground_braking_decel_mps2 > 0.0)) return 0.0;
  const double v = std::max(0.0, in.descent_rate_mps);
  return v * v / (2.0 * p.ground_braking_decel_mps2);
}

Mode nextMode(Mode current, const ModeInputs& in, const PlannerParams& p,
              const CameraIntrinsics& cam) {
  const double margin = groundBrakingMargin(in, p);
  // Highest priority, needs no target (§3.5.4). A NaN altitude never enters.
  // Disabled, the rule never fires and the mode is never kept, with or
  // without a target (initial_mode may name it).
  if (p.prevent_ground_crash_enabled) {
    if (in.altitude_m < p.ground_enter_altitude_m + margin) return Mode::kPreventGroundCrash;
  } else if (current == Mode::kPreventGroundCrash) {
    current = Mode::kFollow;
  }
  if (!in.target_known) return current;

  // A mode whose enable flag is off behaves as follow.
  if ((current == Mode::kCatch && !p.catching_enabled) ||
      (current == Mode::kRecoverDistance && !p.recover_distance_enabled)) {
    current = Mode::kFollow;
  }

  switch (current) {
    case Mode::kPreventGroundCrash:
      return in.altitude_m > p.ground_exit_altitude_m + margin ? imageRule(in, p, cam)
                                                       : Mode::kPreventGroundCrash;
    case Mode::kFollow:
      return followRules(in, p, cam);
    case Mode::kRecoverDistance:
      if (outsideRegion(in, p.recover_region_fraction, cam)) return Mode::kRecover;
      if (p.catching_enabled && insideRegion(in, p.catch_region_fraction, cam)) return Mode::kCatch;
      return in.d_m < p.recover_distance_exit_m ? Mode::kFollow : Mode::kRecoverDistance;
    case Mode::kRecover:
      return insideRegion(in, p.follow_return_region_fraction, cam) ? Mode::kFollow
                                                                     : Mode::kRecover;
    case Mode::kCatch:
      if (in.d_m >= p.catch_no_recover_below_m &&
          outsideRegion(in, p.recover_region_fraction, cam)) {
        return Mode::kRecover;
      }
      return Mode::kCatch;
  }
  return current;
}

}  // namespace rmpcatch::planner
