// Registry name "hover": hold the start position and yaw; no camera.
#include "rmpcatch/flight/pilot.hpp"

namespace rmpcatch::flight {

namespace {

class HoverPilot : public Pilot {
 public:
  explicit HoverPilot(const FlightParams& p) : hold_(holdTrajectory(p.carrier_start, p.carrier_yaw_rad)) {}
  std::string kind() const override { return "hover"; }
  bool usesCamera() const override { return false; }
  void reset(const PilotSetup&) override { issued_ = false; }
  bool plan(const PilotInput&, Trajectory& out) override {
    if (issued_) return false;
    out = hold_;
    issued_ = true;
    return true;
  }

 private:
  Trajectory hold_;
  bool issued_ = false;
};

}  // namespace

PilotEntry hoverPilot() {
  return {"hover", [](const FlightParams& params) { return std::make_unique<HoverPilot>(params); }, nullptr};
}

}  // namespace rmpcatch::flight
