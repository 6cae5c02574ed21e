// The pilot registry: name → factory. A new pilot is one file with its class and
// factory (see pursuit_pilot.cpp) and one line in kPilots below (docs/PILOTS.md).
#include <stdexcept>

#include "rmpcatch/flight/pilot.hpp"

namespace rmpcatch::flight {

// Factories, each defined in the pilot's own file.
std::unique_ptr<Pilot> makeRmpPilot(const FlightParams&);
std::unique_ptr<Pilot> makeWaypointsPilot(const FlightParams&);
std::unique_ptr<Pilot> makeHoverPilot(const FlightParams&);
std::unique_ptr<Pilot> makePursuitPilot(const FlightParams&);
std::unique_ptr<Pilot> makePnPilot(const FlightParams&);
std::unique_ptr<Pilot> makeInterceptorPilot(const FlightParams&);

namespace {

struct Entry {
  const char* kind;
  PilotFactory make;
};

const std::vector<Entry>& registry() {
  static const std::vector<Entry> kPilots = {
      {"rmp", makeRmpPilot},              // the RMP planner of planner.profile (rmp_pilot.cpp)
      {"interceptor", makeInterceptorPilot},  // the interceptor whatever planner.profile says
      {"waypoints", makeWaypointsPilot},  // the built-in waypoint mission
      {"hover", makeHoverPilot},          // hold the start
      {"pursuit", makePursuitPilot},      // docs/PILOTS.md's worked example
      {"pn", makePnPilot},                // proportional navigation baseline (pn_pilot.cpp)
  };
  return kPilots;
}

}  // namespace

std::vector<std::string> pilotKinds() {
  std::vector<std::string> out;
  for (const Entry& e : registry()) out.emplace_back(e.kind);
  return out;
}

bool isPilotKind(const std::string& kind) {
  for (const Entry& e : registry()) {
    if (kind == e.kind) return true;
  }
  return false;
}

std::unique_ptr<Pilot> makePilot(const FlightParams& params) {
  for (const Entry& e : registry()) {
    if (params.pilot.kind == e.kind) return e.make(params);
  }
  std::string list;
  for (const auto& k : pilotKinds()) list += (list.empty() ? "" : ", ") + k;
  throw std::invalid_argument("pilot.kind: no pilot named '" + params.pilot.kind + "' (registered: " + list + ")");
}

}  // namespace rmpcatch::flight
