#pragma once
// The worked example of docs/PILOTS.md (registry name "pursuit"): plain pursuit
// of the point `standoff_m` below the detected target, as a damped spring on
// the position and the velocity relative to the target (its velocity from
// successive detections, low-passed), with a bounded acceleration, integrated
// into a 2 s trajectory with the target moving on at that velocity. When
// catching, it climbs into the target once horizontally within catch_radius_m.
// No modes, no terrain, no field-of-view logic: a baseline and a template.
#include <limits>

#include "rmpcatch/flight/pilot.hpp"

namespace rmpcatch::flight {

class PursuitPilot : public Pilot {
 public:
  explicit PursuitPilot(const FlightParams& params);
  std::string kind() const override { return "pursuit"; }
  bool usesCamera() const override { return true; }
  void reset(const PilotSetup& setup) override;
  bool plan(const PilotInput& input, Trajectory& out) override;
  std::vector<std::string> logColumns() const override;
  void logValues(std::vector<double>& out) const override;

  /// The acceleration asked for at (p, v) towards `goal` moving at `goal_v`.
  Vec3 acceleration(const Vec3& p_world, const Vec3& v_world, const Vec3& goal_world, const Vec3& goal_v_world) const;
  const Vec3& targetVelocity() const { return target_v_; }

 private:
  PursuitParams p_;
  bool catching_;
  CameraIntrinsics camera_;
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  bool have_target_ = false;
  double target_t_s_ = 0.0;
  Vec3 target_p_ = Vec3::Zero();
  Vec3 target_v_ = Vec3::Zero();
  Vec3 goal_world_ = Vec3::Constant(kNaN);
  static constexpr int kPoints = 200;     // 2 s at 0.01 s, like the RMP planner
  static constexpr double kDt = 0.01;
};

}  // namespace rmpcatch::flight
