// The extension module rmpcatch._core (docs/PYTHON.md). Thin: scenarios are
// loaded, flown and summarised by the experiments layer exactly as
// `rmpcatch run` does; this file only converts between C++ and Python. The
// package python/rmpcatch/ wraps it (overrides → --set text, pandas).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "busy.hpp"
#include "convert.hpp"
#include "python_pilot.hpp"
#include "rmpcatch/common/number_format.hpp"
#include "rmpcatch/runner/flight.hpp"
#include "rmpcatch/config/scenario.hpp"
#include "rmpcatch/flight/learned_pilot.hpp"
#include "rmpcatch/flight/metrics.hpp"
#include "rmpcatch/sim/world.hpp"

namespace rmpcatch::python {

namespace {

using config::ScenarioParams;

const char* statusName(estimation::TrackStatus s) {
  switch (s) {
    case estimation::TrackStatus::kTracking: return "tracking";
    case estimation::TrackStatus::kLost: return "lost";
    default: return "none";
  }
}

/// `rmpcatch run [scenario] --set ... [--out DIR]`: the summary.json document
/// and log.csv's columns. The flight runs with the GIL released.
/// With `pilot` (not None) a Python pilot flies (kind "python"), as in Flight(pilot=...).
py::tuple run(const std::optional<std::string>& scenario, const std::vector<std::string>& sets,
              const std::optional<std::string>& out, py::object pilot) {
  requireNonEmptyPath(out, "out", "None writes nothing");
  ScenarioParams s = config::loadScenario(scenarioArg(scenario), sets);
  std::unique_ptr<flight::Pilot> own;
  if (!pilot.is_none()) {
    own = std::make_unique<PythonPilot>(pilot);
    s.pilot.kind = own->kind();  // what summary.json reports
  }
  noteFlight(s);
  runner::FlightOptions o;
  o.out_dir = out.value_or("");
  std::string log;
  o.log_csv = &log;
  flight::FlightMetrics m;
  withoutGilPythonAdvice([&] { m = runner::runFlight(s, o, nullptr, std::move(own)); });
  return py::make_tuple(toPython(runner::summaryJson(s, m)), logColumns(log));
}

/// A flight to step from Python: the scenario's flight with the metrics
/// observer attached (summary()), and the registry's pilot or a Python one.
class StepFlight {
 public:
  StepFlight(const std::optional<std::string>& scenario, const std::vector<std::string>& sets, py::object pilot)
      : scenario_(config::loadScenario(scenarioArg(scenario), sets)) {
    std::unique_ptr<flight::Pilot> own;
    if (!pilot.is_none()) {
      own = std::make_unique<PythonPilot>(pilot);
      scenario_.pilot.kind = own->kind();  // what summary() reports
    }
    noteFlight(scenario_);
    flight_ = runner::makeFlight(scenario_, false, std::move(own));
    flight_->attach(metrics_);
  }

  flight::Flight& f() { return *flight_; }
  const ScenarioParams& scenario() const { return scenario_; }
  BusyFlag& busy() { return busy_; }

  // A flight steps from a reset; step() and run() reset it first if none came yet.
  void reset(std::uint64_t seed) {
    flight_->reset(seed);
    started_ = true;
  }
  bool step() {
    started_ = true;
    return flight_->step();
  }
  void run() {
    started_ = true;
    flight_->run();
  }
  std::uint64_t seed() const { return started_ ? flight_->seed() : scenario_.seed; }

  /// summary.json's document for the flight so far; wall_time_s is the
  /// stepping loop's (no model load).
  py::object summary() {
    flight::FlightMetrics m = metrics_.metrics();
    m.wall_time_s = m.loop_wall_time_s;
    m.real_time_factor = m.wall_time_s > 0 ? m.sim_time_s / m.wall_time_s : 0.0;
    return toPython(runner::summaryJson(scenario_, m));
  }

 private:
  ScenarioParams scenario_;
  flight::MetricsObserver metrics_;  // declared before flight_: outlives it
  std::unique_ptr<flight::Flight> flight_;
  BusyFlag busy_{"Flight"};
  bool started_ = false;
};

/// A Flight read-out: refused while a call on another thread is inside the flight.
template <class F>
auto readout(const char* name, F get) {
  return [name, get](StepFlight& s) {
    s.busy().checkRead(name);
    return get(s);
  };
}

}  // namespace

namespace {

/// Carrier, Detection and Estimate: the values a flight reports.
void bindValues(py::module_& m) {
  py::class_<CarrierState>(m, "Carrier", "The carrier's state (world frame ENU, body x forward, z up).")
      .def_property_readonly("position", [](const CarrierState& s) { return Vec3(s.p_world); }, "m, world")
      .def_property_readonly("velocity", [](const CarrierState& s) { return Vec3(s.v_world); }, "m/s, world")
      .def_property_readonly(
          "attitude",
          [](const CarrierState& s) {
            const Quat& q = s.q_world_body;
            return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
          },
          "quaternion (w, x, y, z), body → world")
      .def_property_readonly("angular_velocity", [](const CarrierState& s) { return Vec3(s.omega_body); },
                             "rad/s, body frame")
      .def("__repr__", [](const CarrierState& s) {
        return "Carrier(position=[" + formatNumber(s.p_world.x()) + ", " + formatNumber(s.p_world.y()) + ", " +
               formatNumber(s.p_world.z()) + "])";
      });

  py::class_<Detection>(m, "Detection", "One camera frame's detection, in the real (tilted) camera.")
      .def_readonly("valid", &Detection::valid)
      .def_readonly("u", &Detection::u_px, "px from the image centre, along body x")
      .def_readonly("v", &Detection::v_px, "px from the image centre, along body y")
      .def_readonly("distance", &Detection::d_m, "m")
      .def_readonly("t_s", &Detection::t_s, "time of the frame")
      .def("__repr__", [](const Detection& d) {
        return "Detection(valid=" + std::string(d.valid ? "True" : "False") + ", u=" + formatNumber(d.u_px) +
               ", v=" + formatNumber(d.v_px) + ", distance=" + formatNumber(d.d_m) + ", t_s=" + formatNumber(d.t_s) + ")";
      });

  py::class_<estimation::TargetTrack>(m, "Estimate", "The target estimator's track predicted to t_s (docs/ESTIMATION.md).")
      .def_property_readonly("status", [](const estimation::TargetTrack& t) { return statusName(t.status); },
                             "'tracking' or 'lost' ('none' before a track exists)")
      .def_property_readonly("valid", &estimation::TargetTrack::valid, "status == 'tracking'")
      .def_readonly("t_s", &estimation::TargetTrack::t_s)
      .def_property_readonly("position", [](const estimation::TargetTrack& t) { return Vec3(t.p_world); })
      .def_property_readonly("velocity", [](const estimation::TargetTrack& t) { return Vec3(t.v_world); })
      .def_property_readonly("acceleration", [](const estimation::TargetTrack& t) { return Vec3(t.a_world); })
      .def_property_readonly("covariance", [](const estimation::TargetTrack& t) { return estimation::Mat9(t.covariance); },
                             "9x9 covariance of (position, velocity, acceleration)")
      .def_readonly("position_std_m", &estimation::TargetTrack::position_std_m)
      .def_readonly("time_since_update_s", &estimation::TargetTrack::time_since_update_s)
      .def("__repr__", [](const estimation::TargetTrack& t) {
        return std::string("Estimate(status='") + statusName(t.status) + "', position=[" + formatNumber(t.p_world.x()) +
               ", " + formatNumber(t.p_world.y()) + ", " + formatNumber(t.p_world.z()) + "])";
      });
}

/// Flight: a scenario flown tick by tick from Python.
void bindStepFlight(py::module_& m) {
  py::class_<StepFlight>(m, "Flight", py::dynamic_attr())
      .def(py::init<const std::optional<std::string>&, const std::vector<std::string>&, py::object>(),
           py::arg("scenario"), py::arg("sets"), py::arg("pilot"))
      .def("reset", [](StepFlight& s, const py::object& seed) {
             BusyGuard busy(s.busy(), "reset");
             s.reset(seed.is_none() ? s.scenario().seed : seedArg(seed, "Flight.reset"));
           }, py::arg("seed") = py::none(), "Start again from t = 0 (default: the scenario's seed).")
      .def("step", [](StepFlight& s) {
             BusyGuard busy(s.busy(), "step");
             return s.step();
           }, "One physics tick; False once the flight has ended.")
      .def("run", [](StepFlight& s) {
             BusyGuard busy(s.busy(), "run");
             py::gil_scoped_release nogil;
             s.run();
           }, "Step until the flight ends (the GIL is released; a Python pilot takes it for its calls).")
      .def("summary", readout("summary", [](StepFlight& s) { return s.summary(); }),
           "summary.json's document for the flight so far.")
      .def_property_readonly("time_s", readout("time_s", [](StepFlight& s) { return s.f().time_s(); }))
      .def_property_readonly("sim_time_s", readout("sim_time_s", [](StepFlight& s) { return s.f().simTime_s(); }))
      .def_property_readonly("timestep_s", readout("timestep_s", [](StepFlight& s) { return s.f().timestep_s(); }))
      .def_property_readonly("seed", readout("seed", [](StepFlight& s) { return s.seed(); }),
                             "The flight's seed (before the first reset or step: the one it will fly, scenario.seed).")
      .def_property_readonly("ended", readout("ended", [](StepFlight& s) { return s.f().ended(); }))
      .def_property_readonly("outcome", readout("outcome", [](StepFlight& s) {
             return std::string(flight::outcomeName(s.f().outcome()));
           }))
      .def_property_readonly("carrier", readout("carrier", [](StepFlight& s) { return s.f().carrier(); }),
                             "The carrier at the start of the current tick.")
      .def_property_readonly("target_position",
                             readout("target_position", [](StepFlight& s) { return s.f().targetPosition(); }))
      .def_property_readonly("detection", readout("detection", [](StepFlight& s) { return s.f().lastFrame(); }),
                             "The camera's last frame as measured (valid False before the first one).")
      .def_property_readonly("estimate", readout("estimate", [](StepFlight& s) -> py::object {
             const estimation::TargetTrack t = s.f().targetTrack(s.f().time_s());
             return t.status == estimation::TrackStatus::kNone ? py::none() : py::cast(t);
           }), "The target estimate predicted to time_s, None without a track.")
      .def_property_readonly("mode", readout("mode", [](StepFlight& s) { return s.f().pilot().modeName(); }),
                             "The pilot's mode name.")
      .def_property_readonly("pilot_kind", readout("pilot_kind", [](StepFlight& s) { return s.f().pilot().kind(); }))
      .def_property_readonly("scenario_name", [](StepFlight& s) { return s.scenario().name; });
}

}  // namespace

void bind(py::module_& m) {
  m.doc() = "rmpcatch C++ core (use the package rmpcatch, docs/PYTHON.md)";

  py::register_exception<config::ConfigError>(m, "ConfigError", PyExc_ValueError);
  py::register_exception<sim::ModelError>(m, "ModelError", PyExc_ValueError);
  py::register_exception<sim::SimulationError>(m, "SimulationError", PyExc_RuntimeError);
  py::register_exception<BusyError>(m, "BusyError", PyExc_RuntimeError);

  installHostedPilots();  // pilot.kind python (pilot.python: module:Class) from here on
  bindValues(m);
  m.def("seed", [](const py::handle& value, const std::string& where, const std::string& key) {
          return seedArg(value, where, key);
        }, py::arg("value"), py::arg("where"), py::arg("key") = "seed",
        "A seed by the YAML's scenario.seed rule: the exact uint64, ConfigError (range) or TypeError.");
  m.def("read_table", [](const std::string& path) { return tableColumns(campaign::readCsv(path)); },
        py::arg("path"), "A campaign CSV table (campaign::readCsv) as columns of numpy arrays.");
  m.def("run", &run, py::arg("scenario"), py::arg("sets"), py::arg("out"), py::arg("pilot") = py::none(),
        "Fly a scenario as `rmpcatch run` does: (summary dict, log columns).");

  py::class_<flight::LearnedPolicy>(m, "LearnedPolicy",
                                    "The learned pilot's policy file (pilot.kind: learned), evaluated by the pilot's C++ code.")
      .def(py::init([](const std::string& file) { return flight::readLearnedPolicy(file); }), py::arg("file"))
      .def("act", [](const flight::LearnedPolicy& p, const std::vector<double>& obs) {
             if (obs.size() != static_cast<std::size_t>(flight::kPolicyObservationSize)) {
               throw py::value_error("LearnedPolicy.act: expected " + std::to_string(flight::kPolicyObservationSize) +
                                     " observation elements, got " + std::to_string(obs.size()));
             }
             flight::PolicyObservation o{};
             std::copy(obs.begin(), obs.end(), o.begin());
             return Vec3(p.act(o));
           }, py::arg("observation"), "The network's output (the normalised action) for one observation.")
      .def_readonly("action_rate_hz", &flight::LearnedPolicy::action_rate_hz)
      .def_readonly("file", &flight::LearnedPolicy::file)
      .def_property_readonly("checks", [](const flight::LearnedPolicy& p) {
        py::list out;
        for (const auto& c : p.checks) out.append(py::make_tuple(std::vector<double>(c.first.begin(), c.first.end()), Vec3(c.second)));
        return out;
      }, "The file's recorded (observation, action) pairs.");

  bindStepFlight(m);
  bindEnv(m);
  bindCampaign(m);
  bindPursuitEvasion(m);
}

}  // namespace rmpcatch::python

PYBIND11_MODULE(_core, m) { rmpcatch::python::bind(m); }
