#include "python_pilot.hpp"

#include <pybind11/numpy.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "rmpcatch/config/config.hpp"

#include "rmpcatch/flight/point_mass.hpp"
#include "rmpcatch/planner/planner.hpp"

namespace rmpcatch::python {

namespace {

constexpr double kSetpointDt_s = 0.01;
const char* const kReturnRule =
    "python pilot: plan() must return None, an acceleration [ax, ay, az] (m/s², world frame) or a trajectory "
    "(dict or object) with t, pos, vel and optionally acc, yaw";

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// A field of a trajectory given as a dict or as an object with attributes; None when absent.
py::object field(const py::handle& result, const char* name) {
  if (py::isinstance<py::dict>(result)) {
    const py::dict d = py::reinterpret_borrow<py::dict>(result);
    return d.contains(name) ? py::reinterpret_borrow<py::object>(d[name]) : py::none();
  }
  return py::hasattr(result, name) ? result.attr(name) : py::none();
}

// An (n, 3) array (or a list of n three-vectors) of finite numbers.
Array rows3(const py::object& obj, py::ssize_t n, const char* name) {
  Array a = Array::ensure(obj);
  if (!a || a.ndim() != 2 || a.shape(0) != n || a.shape(1) != 3) {
    throw py::value_error(std::string("python pilot: trajectory ") + name + " must have shape (" + std::to_string(n) +
                          ", 3), like t");
  }
  return a;
}

void requireFinite(double x, const char* what) {
  if (!std::isfinite(x)) throw py::value_error(std::string("python pilot: ") + what + " is not finite");
}

// A Python exception as one line: "TypeName: message".
std::string oneLine(const py::error_already_set& e) {
  std::string text = py::str(e.type().attr("__name__")).cast<std::string>();
  const std::string message = py::str(e.value()).cast<std::string>();
  if (!message.empty()) text += ": " + message;
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return text;
}

// pilot.python's class (or any callable making the pilot), imported.
py::object importPilotClass(const std::string& path) {
  const std::size_t colon = path.find(':');
  const std::string module = path.substr(0, colon), name = path.substr(colon + 1);
  py::object obj;
  try {
    obj = py::module_::import("importlib").attr("import_module")(module);
  } catch (py::error_already_set& e) {
    throw config::ConfigError("pilot.python: cannot import module '" + module + "' of '" + path + "' (" + oneLine(e) +
                              "; the module is looked for on sys.path / PYTHONPATH)");
  }
  std::string at = module;
  std::size_t start = 0;
  while (start <= name.size()) {
    const std::size_t dot = name.find('.', start);
    const std::string part = name.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!py::hasattr(obj, part.c_str())) {
      throw config::ConfigError("pilot.python: module '" + module + "' has no '" + name + "' ('" + path + "': " + at +
                                " has no attribute '" + part + "')");
    }
    obj = obj.attr(part.c_str());
    at += "." + part;
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (!PyCallable_Check(obj.ptr())) throw config::ConfigError("pilot.python: '" + path + "' is not a class (not callable)");
  return obj;
}

std::unique_ptr<flight::Pilot> makeHostedPilot(const flight::FlightParams& params) {
  const std::string& path = params.pilot.python;
  py::gil_scoped_acquire gil;
  const py::object cls = importPilotClass(path);
  py::object pilot;
  try {
    pilot = cls();
  } catch (py::error_already_set& e) {
    throw std::runtime_error("pilot.python: " + path + "() raised " + oneLine(e));
  }
  if (!py::hasattr(pilot, "plan")) {
    throw config::ConfigError("pilot.python: '" + path + "' makes an object without a plan(t, carrier, detection, estimate) method");
  }
  try {
    return std::make_unique<PythonPilot>(std::move(pilot), path);
  } catch (py::error_already_set& e) {
    throw std::runtime_error("pilot.python: " + path + ": " + oneLine(e));
  }
}

}  // namespace

void installHostedPilots() { flight::setHostedPilotFactory(&makeHostedPilot); }

void setPythonForkHooks(std::function<void()>& before, std::function<void()>& parent, std::function<void()>& child) {
  auto state = std::make_shared<PyGILState_STATE>();
  before = [state] {
    *state = PyGILState_Ensure();
    PyOS_BeforeFork();
  };
  parent = [state] {
    PyOS_AfterFork_Parent();
    PyGILState_Release(*state);
  };
  child = [state] {
    PyOS_AfterFork_Child();
    PyGILState_Release(*state);
  };
}

PythonPilot::PythonPilot(py::object pilot, std::string import_path) : PythonPilot(std::move(pilot)) {
  import_path_ = std::move(import_path);
}

PythonPilot::PythonPilot(py::object pilot) : pilot_(std::move(pilot)) {
  if (!py::hasattr(pilot_, "plan")) throw py::type_error("python pilot: the object has no plan(t, carrier, detection, estimate) method");
  plan_ = pilot_.attr("plan");
  if (py::hasattr(pilot_, "uses_camera")) uses_camera_ = pilot_.attr("uses_camera").cast<bool>();
}

PythonPilot::~PythonPilot() {
  if (!Py_IsInitialized()) {
    // The interpreter is gone: the references cannot be released any more.
    plan_.release();
    pilot_.release();
    return;
  }
  py::gil_scoped_acquire gil;
  plan_ = py::object();
  pilot_ = py::object();
}

void PythonPilot::reset(const flight::PilotSetup& setup) {
  envelope_ = setup.envelope;
  py::gil_scoped_acquire gil;
  if (!py::hasattr(pilot_, "reset")) return;
  py::dict camera;
  camera["width_px"] = setup.camera.width_px, camera["height_px"] = setup.camera.height_px;
  camera["fx_px"] = setup.camera.fx_px, camera["fy_px"] = setup.camera.fy_px;
  py::dict envelope;
  envelope["up_max_mps2"] = setup.envelope.up_max_mps2();
  envelope["down_max_mps2"] = setup.envelope.down_max_mps2();
  envelope["horizontal_max_mps2"] = setup.envelope.horizontal_max_mps2();
  envelope["max_tilt_rad"] = setup.envelope.max_tilt_rad;
  envelope["mass_kg"] = setup.envelope.mass_kg;
  py::dict s;
  s["t_s"] = setup.t_s;
  s["start"] = py::cast(setup.start);
  s["camera"] = camera;
  s["envelope"] = envelope;
  if (import_path_.empty()) {
    pilot_.attr("reset")(s);
    return;
  }
  try {
    pilot_.attr("reset")(s);
  } catch (py::error_already_set& e) {
    throw std::runtime_error("python pilot " + import_path_ + ": reset() raised " + oneLine(e));
  }
}

bool PythonPilot::plan(const flight::PilotInput& in, Trajectory& out) {
  py::gil_scoped_acquire gil;
  const py::object detection = in.detection ? py::cast(*in.detection) : py::none();
  const py::object estimate = in.target ? py::cast(*in.target) : py::none();
  if (import_path_.empty()) {
    const py::object result = plan_(in.t_s, py::cast(*in.carrier), detection, estimate);
    return trajectoryFromPython(result, in.t_s, *in.carrier, envelope_, out);
  }
  try {
    const py::object result = plan_(in.t_s, py::cast(*in.carrier), detection, estimate);
    return trajectoryFromPython(result, in.t_s, *in.carrier, envelope_, out);
  } catch (py::error_already_set& e) {
    throw std::runtime_error("python pilot " + import_path_ + ": plan() raised " + oneLine(e));
  } catch (const py::builtin_exception& e) {  // the return rule's TypeError / ValueError
    throw std::runtime_error("python pilot " + import_path_ + ": " + e.what());
  }
}

bool trajectoryFromPython(const py::handle& result, double t_s, const CarrierState& now,
                          const AccelerationEnvelope& envelope, Trajectory& out) {
  if (result.is_none()) return false;
  const double yaw = planner::yawOf(now.q_world_body);
  if (!py::isinstance<py::dict>(result) && !py::hasattr(result, "t")) {
    const Array a = Array::ensure(result);
    if (!a || a.size() != 3) throw py::type_error(kReturnRule);
    const Vec3 a_cmd(a.data()[0], a.data()[1], a.data()[2]);
    for (int i = 0; i < 3; ++i) requireFinite(a_cmd[i], "the acceleration set point");
    const Vec3 a_world = envelope.clamp(a_cmd);
    const int n = static_cast<int>(std::lround(kSetpointHorizon_s / kSetpointDt_s)) + 1;
    flight::rolloutPointMass(t_s, now.p_world, now.v_world, yaw, n, kSetpointDt_s,
                             [&a_world](double, const Vec3&, const Vec3&) { return a_world; }, out);
    return true;
  }

  const py::object t_obj = field(result, "t"), pos_obj = field(result, "pos"), vel_obj = field(result, "vel");
  if (t_obj.is_none() || pos_obj.is_none() || vel_obj.is_none()) throw py::type_error(kReturnRule);
  const Array t = Array::ensure(t_obj);
  if (!t || t.ndim() != 1 || t.shape(0) < 1) throw py::value_error("python pilot: trajectory t must be a 1-D array of at least one time");
  const py::ssize_t n = t.shape(0);
  const Array pos = rows3(pos_obj, n, "pos"), vel = rows3(vel_obj, n, "vel");
  const py::object acc_obj = field(result, "acc"), yaw_obj = field(result, "yaw");
  const bool has_acc = !acc_obj.is_none(), has_yaw = !yaw_obj.is_none();
  Array acc, yaws;
  if (has_acc) acc = rows3(acc_obj, n, "acc");
  if (has_yaw) {
    yaws = Array::ensure(yaw_obj);
    if (!yaws || yaws.ndim() != 1 || yaws.shape(0) != n) throw py::value_error("python pilot: trajectory yaw must have the length of t");
  }
  // The controller's trajectory has one spacing: t must be evenly spaced.
  const double t0 = t.data()[0];
  const double dt = n > 1 ? t.data()[1] - t0 : kSetpointDt_s;
  requireFinite(t0, "trajectory t");
  if (!(dt > 0.0) || !std::isfinite(dt)) throw py::value_error("python pilot: trajectory t must increase");
  for (py::ssize_t i = 1; i < n; ++i) {
    const double expected = t0 + static_cast<double>(i) * dt;
    if (!(std::fabs(t.data()[i] - expected) <= 1e-6 * dt + 1e-9 * std::fabs(expected))) {
      throw py::value_error("python pilot: trajectory t must be evenly spaced (t[" + std::to_string(i) + "] = " +
                            std::to_string(t.data()[i]) + ", expected " + std::to_string(expected) + ")");
    }
  }
  out.t_start_s = t0;
  out.dt_s = dt;
  out.points.resize(static_cast<std::size_t>(n));
  for (py::ssize_t i = 0; i < n; ++i) {
    TrajectoryPoint& tp = out.points[static_cast<std::size_t>(i)];
    for (int j = 0; j < 3; ++j) {
      tp.p_world[j] = pos.data()[3 * i + j];
      tp.v_world[j] = vel.data()[3 * i + j];
      tp.a_world[j] = has_acc ? acc.data()[3 * i + j] : 0.0;
    }
    tp.yaw_rad = has_yaw ? yaws.data()[i] : yaw;
    if (!tp.p_world.allFinite() || !tp.v_world.allFinite() || !tp.a_world.allFinite() || !std::isfinite(tp.yaw_rad)) {
      throw py::value_error("python pilot: trajectory point " + std::to_string(i) + " is not finite");
    }
  }
  return true;
}

}  // namespace rmpcatch::python
