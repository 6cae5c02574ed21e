#include "rmpcatch/flight/video_observer.hpp"

#include "rmpcatch/flight/flight.hpp"
#include "rmpcatch/flight/rmp_pilot.hpp"
#include "rmpcatch/planner/mode_machine.hpp"

namespace rmpcatch::flight {

namespace {

std::vector<render::Rgb> modeColours() {
  // Indexed by the pilot's mode; for the thesis's pilot (planner::Mode):
  // follow white, catch green, recover red (Fig. 3.2), prevent ground crash
  // orange, recover distance blue.
  return {render::ModeColours::follow(), render::ModeColours::catching(), render::ModeColours::recover(),
          {255, 150, 0}, {60, 120, 255}};
}

}  // namespace

VideoObserver::VideoObserver(Flight& flight, const render::VideoParams& params, const std::string& dir)
    : p_(params), clock_(params.fps, flight.timestep_s()) {
  try {
    video_ = std::make_unique<render::FlightVideo>(flight.renderer(), p_, dir);
  } catch (const render::VideoError& e) {
    error_ = e.what();
  }
}

VideoObserver::~VideoObserver() = default;

void VideoObserver::onStart(const Flight& f) { clock_ = EventClock(p_.fps, f.timestep_s()); }

render::OverlayInfo videoOverlay(const Flight& f) {
  using planner::Mode;
  render::OverlayInfo ov;
  ov.nominal = f.params().perception.intrinsics;
  const int mode = f.pilot().mode();
  // The Fig. 3.2 grid is the thesis mode machine's switching rule: drawn for
  // its pilot only; other pilots' modes are their own (name and colour only).
  if (mode >= 0 && dynamic_cast<const RmpPilot*>(&f.pilot())) {
    ov.grid_modes = render::fig32Grid(mode, static_cast<int>(Mode::kFollow), static_cast<int>(Mode::kRecover),
                                      static_cast<int>(Mode::kCatch), f.params().catch_enabled);
  } else {
    ov.grid_modes.fill(-1);  // no grid
  }
  ov.mode_colours = modeColours();
  ov.mode_id = mode;
  ov.mode_name = f.pilot().modeName();
  const Detection& det = f.lastFrame();
  ov.detection_valid = det.valid;
  ov.u_px = det.u_px, ov.v_px = det.v_px, ov.d_m = det.d_m;
  ov.t_s = f.time_s();
  ov.relative_speed_mps = (f.scene().targetVelocity() - f.trueCarrier().v_world).norm();
  return ov;
}

void VideoObserver::onTick(const Flight& f) {
  if (!video_ || !clock_.due(f.tick())) return;
  clock_.fired(f.tick());
  const render::OverlayInfo ov = videoOverlay(f);
  try {
    video_->addFrame(f.world(), ov);
    frames_ = video_->frames();
  } catch (const render::VideoError& e) {
    error_ = e.what();
    frames_ = video_->frames();
    video_.reset();  // the encoder is gone; fly on without video
  }
}

void VideoObserver::close() {
  if (!video_) return;
  try {
    video_->close();
  } catch (const std::exception& e) {
    error_ = e.what();
  }
  frames_ = video_->frames();
  video_.reset();
}

}  // namespace rmpcatch::flight
