#include "rmpcatch/flight/resources.hpp"

namespace rmpcatch::flight {

FlightResources::FlightResources() = default;
FlightResources::~FlightResources() = default;

render::Renderer& FlightResources::rendererFor(const mjModel* m, render::Backend backend) {
  if (renderer && backend != render::Backend::kAuto && backend != renderer->backend()) {
    renderer.reset();  // makeGlContext below refuses it unless no other renderer made this process's backend
  }
  if (!renderer) renderer = std::make_unique<render::Renderer>(m, backend);
  else if (renderer->model() != m) renderer->bind(m);
  return *renderer;
}

}  // namespace rmpcatch::flight
