#pragma once
// A pilot written in Python (docs/PYTHON.md): any object with
// plan(t, carrier, detection, estimate), flown by the C++ loop at the pilot
// rate. The GIL is taken only inside reset() and plan(); kind, mode and log
// columns answer without Python, so the loop between pilot calls runs with the
// GIL released and never waits on Python.
#include <pybind11/pybind11.h>

#include <functional>
#include <string>

#include "rmpcatch/flight/pilot.hpp"
#include "rmpcatch/flight/policy_io.hpp"

namespace rmpcatch::python {

namespace py = pybind11;

class PythonPilot : public flight::Pilot {
 public:
  /// `pilot.plan` must exist; `pilot.uses_camera` (default True) and
  /// `pilot.reset(setup)` are optional. Call with the GIL held.
  explicit PythonPilot(py::object pilot);
  /// A pilot made from its import path (pilot.kind python): an exception its
  /// reset() or plan() raises becomes a one-line std::runtime_error naming
  /// `import_path` (a campaign records it as the flight's error).
  PythonPilot(py::object pilot, std::string import_path);
  ~PythonPilot() override;

  std::string kind() const override { return "python"; }
  bool usesCamera() const override { return uses_camera_; }
  void reset(const flight::PilotSetup& setup) override;
  bool plan(const flight::PilotInput& input, Trajectory& out) override;

 private:
  py::object pilot_;
  py::object plan_;  // the bound method, looked up once
  std::string import_path_;  // "" for an object passed in (Python exceptions reach the caller as they are)
  bool uses_camera_ = true;
  AccelerationEnvelope envelope_;
};

/// Installs flight::setHostedPilotFactory's factory for pilot.kind python:
/// pilot.python's class imported (module found on sys.path) and made afresh
/// for each flight, with the GIL taken. A bad import path is a one-line
/// ConfigError naming pilot.python and the path. Called at module import.
void installHostedPilots();

/// The fork hooks of a campaign whose workers run Python pilots: the GIL and
/// PyOS_BeforeFork / PyOS_AfterFork_Parent / PyOS_AfterFork_Child, as os.fork.
void setPythonForkHooks(std::function<void()>& before, std::function<void()>& parent, std::function<void()>& child);

/// plan()'s result as the controller's trajectory: None → false (keep the
/// current one); an acceleration [ax, ay, az] (world, m/s²) → clamped into
/// `envelope` and held for kSetpointHorizon_s from the carrier's state `now`;
/// a trajectory (a dict or an object with t, pos, vel and optionally acc,
/// yaw; t evenly spaced) → copied. Throws TypeError / ValueError otherwise.
bool trajectoryFromPython(const py::handle& result, double t_s, const CarrierState& now,
                          const AccelerationEnvelope& envelope, Trajectory& out);

/// How long an acceleration set point is held (the next call replaces it at the pilot rate).
constexpr double kSetpointHorizon_s = flight::kSetpointHorizon_s;

}  // namespace rmpcatch::python
