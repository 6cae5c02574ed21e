#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstring>

#include "rmpcatch/render/video.hpp"

namespace rmpcatch::render {

ChaseFraming chaseFraming(const VideoParams& p, const mjModel* m) {
  ChaseFramingParams f;
  f.min_distance_m = p.chase_distance_m;
  f.azimuth_deg = p.chase_azimuth_deg;
  f.elevation_deg = p.chase_elevation_deg;
  return ChaseFraming(f, FreeCameraProjection(p.chase_width_px, p.chase_height_px, m->vis.global.fovy));
}

FlightVideo::FlightVideo(Renderer& renderer, const VideoParams& params, const std::string& dir)
    : renderer_(renderer), p_(params) {
  if (::mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST) {
    throw VideoError(dir + ": cannot create directory: " + std::strerror(errno));
  }
  if (p_.camera_enabled) {
    camera_writer_ = std::make_unique<VideoWriter>(dir + "/camera.mp4", p_.camera_width_px, p_.camera_height_px,
                                                   p_.fps, p_.encoder);
  }
  if (p_.chase_enabled) {
    chase_writer_ = std::make_unique<VideoWriter>(dir + "/chase.mp4", p_.chase_width_px, p_.chase_height_px,
                                                  p_.fps, p_.encoder);
  }
}

void FlightVideo::addFrame(const sim::World& world, const OverlayInfo& overlay) {
  if (renderer_.model() != world.renderModel()) renderer_.bind(world.renderModel());
  const mjData* d = mirror_.update(world);
  if (camera_writer_) {
    renderer_.render(d, fixedCamera(world.upCameraId()), p_.camera_width_px, p_.camera_height_px,
                     RenderOptions::full(), &camera_);
    camera_.toTopDown();
    drawCameraOverlay(camera_, overlay);
    camera_writer_->write(camera_);
  }
  if (chase_writer_) {
    const int chase_id = mj_name2id(world.renderModel(), mjOBJ_CAMERA, "chase");
    mjvCamera cam;
    if (chase_id >= 0) {
      cam = fixedCamera(chase_id);
    } else {
      const double dt_s = chase_camera_ ? world.time() - chase_t_s_ : 0.0;
      chase_camera_ = chaseFraming(p_, world.model())
                          .at(world.carrierState().p_world, world.targetPosition(), chase_camera_, dt_s);
      chase_t_s_ = world.time();
      cam = chase_camera_->toMjv();
    }
    renderer_.render(d, cam, p_.chase_width_px, p_.chase_height_px, RenderOptions::full(), &chase_);
    chase_writer_->write(chase_);  // the writer flips bottom-up rows itself
  }
  ++frames_;
  // Next frame index after this time (frames skipped by a coarse clock stay skipped).
  next_t_s_ = (std::floor(world.time() * p_.fps + 1e-6) + 1.0) / p_.fps;
}

void FlightVideo::close() {
  std::string errors;
  for (auto* w : {camera_writer_.get(), chase_writer_.get()}) {
    if (!w) continue;
    try {
      w->close();
    } catch (const VideoError& e) {
      errors += (errors.empty() ? "" : "; ") + std::string(e.what());
    }
  }
  if (!errors.empty()) throw VideoError(errors);
}

}  // namespace rmpcatch::render
