#pragma once
// The thesis's pilot: the RMP planner (planner/planner.hpp) replanning a 2 s
// trajectory from each camera detection (registry name "rmp").
#include <memory>

#include "rmpcatch/flight/pilot.hpp"
#include "rmpcatch/planner/planner.hpp"

namespace rmpcatch::flight {

class RmpPilot : public Pilot {
 public:
  explicit RmpPilot(const FlightParams& params);
  std::string kind() const override { return "rmp"; }
  bool usesCamera() const override { return true; }
  bool readsTargetEstimate() const override { return false; }  // it flies on detections
  void reset(const PilotSetup& setup) override;
  bool plan(const PilotInput& input, Trajectory& out) override;
  std::vector<std::string> modeNames() const override;
  int mode() const override;
  std::vector<std::string> logColumns() const override;
  void logValues(std::vector<double>& out) const override;

  const planner::Planner& planner() const { return *planner_; }
  /// What the last call did (mode, back-projected target, accelerations).
  const planner::PlanReport& lastReport() const { return report_; }

 private:
  planner::PlannerParams params_;
  std::unique_ptr<planner::Planner> planner_;
  planner::PlanReport report_;
};

}  // namespace rmpcatch::flight
