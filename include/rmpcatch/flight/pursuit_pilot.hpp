#pragma once
// The worked example of docs/PILOTS.md (registry name "pursuit"): plain pursuit
// of the point `standoff_m` below the last detected target, as a damped spring
// with a bounded acceleration, integrated into a 2 s trajectory. No modes, no
// prediction, no terrain: a baseline and a template for new pilots.
#include "rmpcatch/flight/pilot.hpp"

namespace rmpcatch::flight {

class PursuitPilot : public Pilot {
 public:
  explicit PursuitPilot(const FlightParams& params);
  std::string kind() const override { return "pursuit"; }
  bool usesCamera() const override { return true; }
  void reset(const PilotSetup& setup) override;
  bool plan(const PilotInput& input, Trajectory& out) override;
  std::vector<std::string> logColumns() const override { return {"goal_x_m", "goal_y_m", "goal_z_m"}; }
  void logValues(std::vector<double>& out) const override;

  /// The acceleration the pilot asks for at (p, v) towards `goal`.
  Vec3 acceleration(const Vec3& p_world, const Vec3& v_world, const Vec3& goal_world) const;

 private:
  PursuitParams p_;
  CameraIntrinsics camera_;
  Vec3 goal_world_ = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  static constexpr int kPoints = 200;     // 2 s at 0.01 s, like the RMP planner
  static constexpr double kDt = 0.01;
};

}  // namespace rmpcatch::flight
