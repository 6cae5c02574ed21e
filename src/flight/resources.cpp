#include "rmpcatch/flight/resources.hpp"

namespace rmpcatch::flight {

FlightResources::FlightResources() = default;
FlightResources::~FlightResources() = default;

render::Renderer& FlightResources::rendererFor(const mjModel* m) {
  if (!renderer) renderer = std::make_unique<render::Renderer>(m);
  else if (renderer->model() != m) renderer->bind(m);
  return *renderer;
}

}  // namespace rmpcatch::flight
