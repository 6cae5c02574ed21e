#pragma once
// Shared pieces of the render tests: one Renderer for the whole test binary
// (making a GL context costs 0.2-0.5 s), worlds with a large enough off-screen
// buffer, and carrier poses with roll/pitch.
#include <memory>

#include "rmpcatch/common/camera_model.hpp"
#include "rmpcatch/render/renderer.hpp"
#include "rmpcatch/sim/world.hpp"

namespace rmpcatch::test {

inline sim::WorldParams worldParams(const std::string& scene = "flat") {
  sim::WorldParams p;
  p.scene = scene;
  p.camera_fovy_deg = fovyDeg(CameraIntrinsics{});
  p.offscreen_width_px = 2048;
  p.offscreen_height_px = 1536;
  if (scene == "mountain") p.terrain.type = "hill";
  return p;
}

/// The renderer of this test binary, bound to `m`. Bound every time, not only
/// when the pointer differs: a new World's model can land at the address of a
/// freed one, and binding is what uploads its height fields (else the picture
/// shows the previous world's terrain).
inline render::Renderer& sharedRenderer(const mjModel* m) {
  static std::unique_ptr<render::Renderer> r;
  if (!r) r = std::make_unique<render::Renderer>(m);
  else r->bind(m);
  return *r;
}

/// Places the carrier at p with attitude q and the target at t; kinematics updated.
inline void setPose(sim::World& w, const Vec3& p, const Quat& q, const Vec3& t) {
  w.reset(p, 0.0, t);
  mjData* d = w.mutableData();
  const mjModel* m = w.model();
  const int adr = m->jnt_qposadr[m->body_jntadr[w.carrierBodyId()]];
  d->qpos[adr + 3] = q.w();
  d->qpos[adr + 4] = q.x();
  d->qpos[adr + 5] = q.y();
  d->qpos[adr + 6] = q.z();
  mj_forward(m, d);
}

}  // namespace rmpcatch::test
