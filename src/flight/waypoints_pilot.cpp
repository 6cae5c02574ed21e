// Registry name "waypoints": the built-in waypoint mission (mission.hpp), issued
// once at the first call; no camera.
#include "rmpcatch/flight/mission.hpp"
#include "rmpcatch/flight/pilot.hpp"

namespace rmpcatch::flight {

namespace {

class WaypointsPilot : public Pilot {
 public:
  explicit WaypointsPilot(const FlightParams& p) : p_(p) {}
  std::string kind() const override { return "waypoints"; }
  bool usesCamera() const override { return false; }
  void reset(const PilotSetup&) override { issued_ = false; }
  bool plan(const PilotInput&, Trajectory& out) override {
    if (issued_) return false;
    out = waypointMission(p_.carrier_start, p_.carrier_waypoints, p_.cruise_speed_mps, p_.hold_s, p_.carrier_yaw_rad);
    issued_ = true;
    return true;
  }

 private:
  FlightParams p_;
  bool issued_ = false;
};

}  // namespace

PilotEntry waypointsPilot() {
  return {"waypoints", [](const FlightParams& params) { return std::make_unique<WaypointsPilot>(params); }, nullptr};
}

}  // namespace rmpcatch::flight
