#pragma once
// The parts of rmpcatch._core bound outside module.cpp.
#include <pybind11/pybind11.h>

namespace rmpcatch::python {

namespace py = pybind11;

void bindEnv(py::module_& m);       ///< Env, VecEnv, observation_layout (env_bind.cpp)
void bindCampaign(py::module_& m);  ///< campaign, report (campaign_bind.cpp)
void bindPursuitEvasion(py::module_& m);  ///< PursuitEvasion (pe_bind.cpp)

}  // namespace rmpcatch::python

namespace rmpcatch::flight {
struct FlightParams;
}

namespace rmpcatch::python {

/// A flight of `params` is about to fly in this process: remembers whether it
/// may render (OSMesa), after which campaign() refuses to fork rendering workers.
void noteFlight(const flight::FlightParams& params);
/// This process has rendered (an env's render() or image observation): as noteFlight for a rendering flight.
void noteRendered();

}  // namespace rmpcatch::python
