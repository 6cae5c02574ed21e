#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "rmpcatch/render/video.hpp"

namespace rmpcatch::render {

namespace {
constexpr int kInsetMargin = 8;  // pixels from the chase frame's top and right edges
}  // namespace

ChaseFraming chaseFraming(const VideoParams& p, const mjModel* m) {
  ChaseFramingParams f = p.chase_framing;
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

int FlightVideo::insetWidthPx() const {
  return std::max(1, static_cast<int>(p_.chase_inset_fraction * p_.chase_width_px));
}

Roi FlightVideo::insetRect() const {
  if (!(p_.chase_inset_fraction > 0.0)) return {};
  const int want = insetWidthPx();
  const int k = std::max(1, (p_.camera_width_px + want - 1) / want);  // as pasteInset
  const int w = p_.camera_width_px / k, h = p_.camera_height_px / k;
  return Roi{p_.chase_width_px - kInsetMargin - w, kInsetMargin, w, h};
}

FlightVideo::FlightVideo(Renderer& renderer, const VideoParams& params) : renderer_(renderer), p_(params) {}

void FlightVideo::addFrame(const sim::World& world, const OverlayInfo& overlay) {
  draw(world, overlay, camera_writer_ != nullptr, chase_writer_ != nullptr);
  if (camera_writer_) camera_writer_->write(camera_);
  if (chase_writer_) chase_writer_->write(chase_);  // the writer flips bottom-up rows itself
  ++frames_;
  // Next frame index after this time (frames skipped by a coarse clock stay skipped).
  next_t_s_ = (std::floor(world.time() * p_.fps + 1e-6) + 1.0) / p_.fps;
}

void FlightVideo::draw(const sim::World& world, const OverlayInfo& overlay, bool camera, bool chase,
                       bool camera_overlay) {
  if (renderer_.model() != world.renderModel()) renderer_.bind(world.renderModel());
  const mjData* d = mirror_.update(world);
  const bool inset = chase && p_.chase_inset_fraction > 0.0;
  if (camera || inset) {
    renderer_.render(d, fixedCamera(world.upCameraId()), p_.camera_width_px, p_.camera_height_px,
                     RenderOptions::full(), &camera_);
    camera_.toTopDown();
    if (camera_overlay || inset) drawCameraOverlay(camera_, overlay);
  }
  if (chase) {
    const Vec3 carrier = world.carrierState().p_world, target = world.targetPosition();
    const int chase_id = mj_name2id(world.renderModel(), mjOBJ_CAMERA, "chase");
    mjvCamera cam;
    if (chase_id >= 0) {
      cam = fixedCamera(chase_id);
    } else {
      const double dt_s = chase_camera_ ? world.time() - chase_t_s_ : 0.0;
      const mjModel* rm = world.renderModel();
      DrawnPair drawn;
      drawn.carrier_world = drawnPoints(rm, d, world.carrierBodyId(), 1);
      drawn.target_world = drawnPoints(rm, d, world.targetBodyId(), 2);
      chase_camera_ = chaseFraming(p_, world.model()).at(carrier, target, drawn, chase_camera_, dt_s);
      chase_t_s_ = world.time();
      cam = chase_camera_->toMjv();
    }
    RenderOptions opt = RenderOptions::full();
    if (p_.chase_trail_s > 0.0) {
      trail_.push_back({world.time(), carrier, target});
      while (!trail_.empty() && trail_.front().t_s < world.time() - p_.chase_trail_s - 1e-9) trail_.pop_front();
      trails_.resize(2);
      trails_[0].points_world.clear();
      trails_[1].points_world.clear();
      for (const TrailSample& s : trail_) {
        trails_[0].points_world.push_back(s.carrier_world);
        trails_[1].points_world.push_back(s.target_world);
      }
      const float carrier_rgba[4] = {0.1f, 0.75f, 1.0f, 1.0f}, target_rgba[4] = {1.0f, 0.6f, 0.05f, 1.0f};
      std::copy(carrier_rgba, carrier_rgba + 4, trails_[0].rgba);
      std::copy(target_rgba, target_rgba + 4, trails_[1].rgba);
      opt.decorate = [this](mjvScene* scn) { addTrails(scn, trails_); };
    }
    renderer_.render(d, cam, p_.chase_width_px, p_.chase_height_px, opt, &chase_);
    if (inset) {
      pasteInset(chase_, camera_, insetWidthPx(), kInsetMargin, Rgb{230, 230, 230});
    }
    if (p_.chase_telemetry) {
      drawTelemetry(chase_, world.time(), (target - carrier).norm(), overlay.relative_speed_mps, overlay.mode_name);
    }
  }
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
