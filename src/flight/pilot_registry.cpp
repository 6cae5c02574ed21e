// The pilot registry: name → factory and settings loader. A new pilot is one
// file with its class, settings, loader, mode names and entry (see
// pursuit_pilot.cpp) and one line in kPilots below (docs/PILOTS.md).
#include <mutex>
#include <stdexcept>

#include "rmpcatch/flight/pilot.hpp"

namespace rmpcatch::flight {

// Entries, each defined in the pilot's own file.
PilotEntry rmpPilot();
PilotEntry interceptorPilot();
PilotEntry waypointsPilot();
PilotEntry hoverPilot();
PilotEntry pursuitPilot();
PilotEntry pnPilot();
PilotEntry learnedPilot();
PilotEntry ambushPilot();

namespace {

std::mutex& hostedMutex() {
  static std::mutex m;
  return m;
}

PilotFactory& hostedFactory() {
  static PilotFactory f;
  return f;
}

// Kind "python": made by the host's factory (the Python module's), refused
// without one. No section of its own: its one key is pilot.python.
PilotEntry hostedPilot() {
  PilotEntry e;
  e.kind = kHostedPilotKind;
  e.make = [](const FlightParams& params) -> std::unique_ptr<Pilot> {
    PilotFactory f;
    {
      const std::lock_guard<std::mutex> lock(hostedMutex());
      f = hostedFactory();
    }
    if (!f) {
      throw std::invalid_argument(
          "pilot.kind: python (pilot.python: " + (params.pilot.python.empty() ? std::string("unset") : params.pilot.python) +
          ") flies only inside a Python interpreter, which the rmpcatch executable does not host: fly it with "
          "/usr/bin/python3 -m rmpcatch run|campaign ARGS, or rmpcatch.run()/rmpcatch.campaign() (docs/PYTHON.md)");
    }
    return f(params);
  };
  return e;
}

}  // namespace

void setHostedPilotFactory(PilotFactory factory) {
  const std::lock_guard<std::mutex> lock(hostedMutex());
  hostedFactory() = std::move(factory);
}

const std::vector<PilotEntry>& pilotRegistry() {
  static const std::vector<PilotEntry> kPilots = {
      rmpPilot(),          // the RMP planner of planner.profile (rmp_pilot.cpp)
      interceptorPilot(),  // the interceptor whatever planner.profile says
      waypointsPilot(),    // the built-in waypoint mission
      hoverPilot(),        // hold the start
      pursuitPilot(),      // docs/PILOTS.md's worked example
      pnPilot(),           // proportional navigation baseline (pn_pilot.cpp)
      learnedPilot(),      // a policy trained on rmpcatch.env (learned_pilot.cpp)
      ambushPilot(),       // loiter under a repeated path, strike with the cubic (ambush_pilot.cpp)
      hostedPilot(),       // a Python pilot, pilot.python: module:Class (docs/PYTHON.md)
  };
  return kPilots;
}

std::vector<std::string> pilotKinds() {
  std::vector<std::string> out;
  for (const PilotEntry& e : pilotRegistry()) out.push_back(e.kind);
  return out;
}

bool isPilotKind(const std::string& kind) {
  for (const PilotEntry& e : pilotRegistry()) {
    if (kind == e.kind) return true;
  }
  return false;
}

std::unique_ptr<Pilot> makePilot(const FlightParams& params) {
  for (const PilotEntry& e : pilotRegistry()) {
    if (params.pilot.kind == e.kind) return e.make(params);
  }
  std::string list;
  for (const auto& k : pilotKinds()) list += (list.empty() ? "" : ", ") + k;
  throw std::invalid_argument("pilot.kind: no pilot named '" + params.pilot.kind + "' (registered: " + list + ")");
}

std::string Pilot::modeName() const {
  const int m = mode();
  const std::vector<std::string> names = modeNames();
  return m >= 0 && m < static_cast<int>(names.size()) ? names[static_cast<std::size_t>(m)] : kind();
}

}  // namespace rmpcatch::flight
