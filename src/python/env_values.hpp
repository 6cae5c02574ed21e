#pragma once
// Values the environments' bindings (CatchEnv, VecCatchEnv, PursuitEvasionEnv)
// hand to Python in the same form: 3-vectors as numpy arrays, the airframe's
// envelope as a dict, and the array type actions are read through.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "rmpcatch/common/types.hpp"

namespace rmpcatch::python {

namespace py = pybind11;

/// An action or vector argument from Python: C-ordered doubles (converted when needed).
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

inline py::array_t<double> vec3(const Vec3& v) {
  py::array_t<double> a(3);
  for (int i = 0; i < 3; ++i) a.mutable_data()[i] = v[i];
  return a;
}

inline py::dict envelopeDict(const AccelerationEnvelope& e) {
  py::dict d;
  d["up_max_mps2"] = e.up_max_mps2();
  d["down_max_mps2"] = e.down_max_mps2();
  d["horizontal_max_mps2"] = e.horizontal_max_mps2();
  d["max_tilt_rad"] = e.max_tilt_rad;
  d["mass_kg"] = e.mass_kg;
  d["gravity_mps2"] = e.gravity_mps2;
  d["thrust_min_n"] = e.thrust_min_n;  // collective limits of the controller, N
  d["thrust_max_n"] = e.thrust_max_n;
  return d;
}

}  // namespace rmpcatch::python
