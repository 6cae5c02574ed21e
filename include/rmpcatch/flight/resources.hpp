#pragma once
// What a worker keeps across flights: compiling a scene costs ~25 ms and making
// a render context 0.2–0.5 s, so each worker compiles each scene once (the
// cache hands out read-only models) and re-binds one renderer to each flight's model.
#include <memory>

#include "rmpcatch/render/renderer.hpp"
#include "rmpcatch/sim/compiled_scene.hpp"

namespace rmpcatch::flight {

struct FlightResources {
  FlightResources();
  ~FlightResources();
  FlightResources(const FlightResources&) = delete;
  FlightResources& operator=(const FlightResources&) = delete;
  /// The renderer (made on first use, in a context of `backend`) bound to `model`.
  /// A worker keeps one renderer: a later request for another backend is the
  /// RenderError of render::makeGlContext (one backend per process).
  render::Renderer& rendererFor(const mjModel* model, render::Backend backend = render::Backend::kOsmesa);
  sim::SceneCache scenes;
  std::unique_ptr<render::Renderer> renderer;
};

}  // namespace rmpcatch::flight
