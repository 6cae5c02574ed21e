#pragma once
// The interceptor profile's pilot (planner.profile: interceptor, pilot.kind: rmp,
// or pilot.kind: interceptor): the interceptor planner (planner/interceptor.hpp)
// fed with the flight's target estimate (estimation/, PilotInput::target).
#include <memory>

#include "rmpcatch/flight/pilot.hpp"
#include "rmpcatch/planner/interceptor.hpp"

namespace rmpcatch::flight {

/// The planner's view of the flight's target estimate (PilotInput::target):
/// invalid when there is none or it is lost; its acceleration scaled by
/// `accel_weight` (planner.interceptor.target_accel_feedforward).
planner::TargetPrediction predictionOf(const estimation::TargetTrack* track, double accel_weight);

class InterceptorPilot : public Pilot {
 public:
  /// kind() is params.pilot.kind: "interceptor", or "rmp" under the interceptor profile.
  explicit InterceptorPilot(const FlightParams& params);
  std::string kind() const override { return kind_; }
  bool usesCamera() const override { return true; }
  /// Brakes a climb at low thrust whatever the attitude demand (docs/CONTROLLER.md "Collective raise").
  bool forbidsCollectiveRaise() const override { return true; }
  void reset(const PilotSetup& setup) override;
  bool plan(const PilotInput& input, Trajectory& out) override;
  void onEnvelopeChange(const AccelerationEnvelope& envelope) override;
  /// The planner's phases (planner::phaseName): no_target, approach, final.
  std::vector<std::string> modeNames() const override;
  int mode() const override;
  std::vector<std::string> logColumns() const override;
  void logValues(std::vector<double>& out) const override;

  const planner::InterceptorPlanner& planner() const { return *planner_; }
  const planner::TargetPrediction& lastPrediction() const { return prediction_; }

 private:
  std::string kind_;
  planner::InterceptorParams params_;
  bool catching_;
  std::unique_ptr<planner::InterceptorPlanner> planner_;
  planner::TargetPrediction prediction_;
};

}  // namespace rmpcatch::flight
