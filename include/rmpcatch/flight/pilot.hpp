#pragma once
// A pilot makes the carrier's reference trajectory. The flight calls it at the
// pilot rate (sim.planner_rate_hz) with what the carrier knows at that moment;
// the tracking controller flies whatever trajectory the pilot last returned.
// A rate pilot (fliesRates()) instead returns a body-rate + collective-thrust
// set point, which the controller's rate loop flies directly (no trajectory,
// no position or attitude loop: docs/CONTROLLER.md "Direct rate path").
// Pilots are chosen by name from one registry (pilot_registry.cpp); adding one
// is a file with the class, its settings, their loader, its mode names and its
// registry entry, and one line there (docs/PILOTS.md).
#include <any>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "rmpcatch/common/range.hpp"
#include "rmpcatch/common/types.hpp"
#include "rmpcatch/control/envelope.hpp"
#include "rmpcatch/control/tracking_controller.hpp"
#include "rmpcatch/estimation/target_estimator.hpp"
#include "rmpcatch/flight/params.hpp"
#include "rmpcatch/flight/policy_io.hpp"
#include "rmpcatch/planner/feasibility.hpp"

namespace rmpcatch::flight {

/// Terrain height below a world point, as the carrier's map has it.
using TerrainMap = std::function<double(double x_m, double y_m)>;

/// What a pilot is told once, at the start of each flight.
struct PilotSetup {
  double t_s = 0.0;
  CarrierState start;                   ///< the carrier at rest before the first tick
  CameraIntrinsics camera;              ///< the upward camera detections are reported in
  /// The camera is on a gimbal (camera.gimbal) that keeps pointing it at the
  /// target estimate: a pilot need not keep the target in a body-fixed view.
  bool camera_pointed = false;
  AccelerationEnvelope envelope;  ///< what the airframe and controller can deliver
  TerrainMap terrain;                   ///< never null; flat ground gives 0
  /// Height above the carrier's origin at which a target coming down counts as
  /// caught: the SPEC box's top (outcome.catch_vertical_m) under the box rule,
  /// the net ring's plane under the net rule. The pilot's own net, not the target.
  double capture_height_m = 0.25;
  /// The target's true future from the flight's start, every
  /// kFeasibilityPeriod_s (a diagnostic: given only to pilots whose
  /// readsTargetFuture() says so, and only for targets that do not react to the
  /// carrier); else null.
  const std::vector<planner::TargetSample>* target_future = nullptr;
};

/// What a pilot sees at one call.
struct PilotInput {
  double t_s = 0.0;
  const CarrierState* carrier = nullptr;  ///< the carrier's state estimate (today: the true state)
  /// The freshest camera detection delivered since the previous call (frame time
  /// in detection->t_s; may be `valid == false`: a frame without the target), or
  /// null when no frame arrived since then.
  const Detection* detection = nullptr;
  /// body <- camera of `detection`'s frame: identity for the fixed upward camera,
  /// the gimbal's known turn for a pointed one (camera.gimbal; docs/PERCEPTION.md).
  Quat camera_mount = Quat::Identity();
  double clearance_below_m = 0.0;  ///< downward range to the terrain
  /// The target estimate predicted to t_s (docs/ESTIMATION.md), or null when
  /// there is no track (before the first detection; pilots without camera).
  /// A lost track is passed with status kLost: check target->valid().
  const estimation::TargetTrack* target = nullptr;
  /// Pilots that read it (Pilot::readsPolicyObservation): the observation of
  /// rmpcatch.env (policy_io.hpp) taken at the start of this tick, before its
  /// sensing, as the env hands it to a policy before the tick its action is
  /// flown at; else null.
  const PolicyObservation* observation = nullptr;
};

class Pilot {
 public:
  virtual ~Pilot() = default;
  /// The registry name ("rmp", "waypoints", ...).
  virtual std::string kind() const = 0;
  /// Does this pilot fly on camera detections? Then the flight runs the camera,
  /// and the `lost` and catch rules apply.
  virtual bool usesCamera() const = 0;
  /// Does this pilot read PilotInput::target (the flight's target estimate)?
  /// Under estimator.run: auto the flight runs the estimator only when it does
  /// (or decoys need it for association); the thesis's rmp pilot does not.
  virtual bool readsTargetEstimate() const { return usesCamera(); }
  /// Does this pilot read PilotInput::observation (a policy trained on
  /// rmpcatch.env: the learned pilot)? Then the flight takes it at each pilot tick.
  virtual bool readsPolicyObservation() const { return false; }
  /// Does this pilot read PilotSetup::target_future (the truth: a diagnostic)?
  virtual bool readsTargetFuture() const { return false; }
  /// A new flight begins (also after Flight::reset).
  virtual void reset(const PilotSetup& setup) = 0;
  /// One call at input.t_s. Returns true when `out` holds a new trajectory for
  /// the controller (its storage may be reused); false keeps the current one.
  virtual bool plan(const PilotInput& input, Trajectory& out) = 0;
  /// Does this pilot fly body rates and collective thrust (command()) instead
  /// of trajectories (plan())? Fixed for a pilot; the flight asks once.
  virtual bool fliesRates() const { return false; }
  /// Under controller.allocation.collective_raise: auto, should the allocator
  /// never raise the collective above the demand to make room for roll/pitch
  /// torque (docs/CONTROLLER.md "Collective raise")? Fixed for a pilot; the
  /// flight asks once. The default keeps the raise (every pilot but the interceptor).
  virtual bool forbidsCollectiveRaise() const { return false; }
  /// Rate pilots: called instead of plan(), at the same times with the same
  /// input. Returns true when `out` holds a new set point; false keeps the
  /// current one (at the start of a flight: zero rates, thrust m g). The
  /// controller flies it at its own rate until the next call.
  virtual bool command(const PilotInput& input, control::RateThrustCommand& out) {
    (void)input, (void)out;
    return false;
  }
  /// The airframe's envelope changed mid-flight (a detected rotor failure:
  /// docs/PILOTS.md); called before the next plan(). Pilots that keep their
  /// plans inside PilotSetup::envelope take the new one; the default ignores it.
  virtual void onEnvelopeChange(const AccelerationEnvelope& envelope) { (void)envelope; }

  /// The pilot's own modes, by name, in index order (fixed for a pilot; empty:
  /// no modes). Metrics (time_in_mode_s), the results columns
  /// (time_in_mode_s.<name>), the log, the series and the video overlay read
  /// mode() as an index into these, never as another pilot's mode.
  virtual std::vector<std::string> modeNames() const { return {}; }
  /// The current mode: an index into modeNames(), or -1 (no modes).
  virtual int mode() const { return -1; }
  /// modeNames()[mode()], or kind() when there is no mode.
  std::string modeName() const;
  /// Extra per-sample columns for log.csv (names fixed for a pilot, values at
  /// the last call).
  virtual std::vector<std::string> logColumns() const { return {}; }
  virtual void logValues(std::vector<double>& out) const { (void)out; }
};

using PilotFactory = std::function<std::unique_ptr<Pilot>(const FlightParams& params)>;

/// A pilot's own YAML section, pilot.<kind>, as its loader reads it. Each read
/// gives the key, the pilot's own default and the allowed range; an error is
/// the configuration's one line naming the file, the key and the range. The
/// experiments layer implements it twice: to build the section's defaults (the
/// schema: the default is returned and recorded) and to read a configuration.
/// A loader reads every key of its section, unconditionally, in the order the
/// section lists them.
class PilotSection {
 public:
  virtual ~PilotSection() = default;
  virtual double number(const std::string& key, double fallback, Range allowed) const = 0;
  virtual int integer(const std::string& key, int fallback, Range allowed) const = 0;
  virtual bool flag(const std::string& key, bool fallback) const = 0;
  /// A text value (a file name, say), recorded as given.
  virtual std::string text(const std::string& key, const std::string& fallback) const = 0;
  /// Is this section's pilot the one pilot.kind names? A loader reads the
  /// files its keys name only then (every pilot's section is read in every scenario).
  virtual bool chosen() const = 0;
  /// The file the text key `key` names: absolute, else relative to the working
  /// directory, else to the repository (the first that exists), or the
  /// configuration's one-line error on `key` listing what was tried.
  virtual std::string file(const std::string& key) const = 0;
  /// A rule across keys: "FILE: pilot.<kind>.KEY: MESSAGE".
  [[noreturn]] virtual void fail(const std::string& key, const std::string& message) const = 0;
};

/// What a pilot's loader returns: its own settings struct (std::any of it),
/// stored in PilotParams::settings under its kind.
using PilotLoader = std::function<std::any(const PilotSection& section)>;

/// One registry entry (pilot_registry.cpp): a pilot's name, factory and the
/// loader of its own section (null: the pilot has no section). Its mode names
/// are the pilot's own (Pilot::modeNames: the rmp pilot's depend on
/// planner.profile).
struct PilotEntry {
  std::string kind;
  PilotFactory make;
  PilotLoader load;
};

/// The registered pilots, in registry order.
const std::vector<PilotEntry>& pilotRegistry();
/// The pilot named params.pilot.kind; throws std::invalid_argument listing the
/// registered names when there is none.
std::unique_ptr<Pilot> makePilot(const FlightParams& params);
/// Registered names, in registry order.
std::vector<std::string> pilotKinds();
bool isPilotKind(const std::string& kind);

/// The registry's kind "python" (pilot.python: module:Class): a pilot the
/// registry cannot make itself, only a host interpreter can (the Python module
/// installs the factory when imported; docs/PYTHON.md "Python pilots in
/// campaigns"). Without one, makePilot refuses the kind with a one-line
/// std::invalid_argument saying where it flies (from Python).
inline constexpr const char* kHostedPilotKind = "python";
/// Installs (or, with an empty function, removes) the host's factory for kind "python".
void setHostedPilotFactory(PilotFactory factory);

/// The settings of pilot `kind` in `params` (what its loader read from
/// pilot.<kind>), or T's defaults when there are none (FlightParams built in
/// code). Throws std::invalid_argument when they are of another type.
template <class T>
T pilotSettings(const FlightParams& params, const std::string& kind) {
  const auto it = params.pilot.settings.find(kind);
  if (it == params.pilot.settings.end()) return T{};
  if (const T* settings = std::any_cast<T>(&it->second)) return *settings;
  throw std::invalid_argument("pilot." + kind + ": settings of another type than the pilot reads");
}

}  // namespace rmpcatch::flight
