#pragma once
// The camera and chase videos (render/video.hpp) as an observer: a frame on
// every tick of the video clock (video.fps). A video that fails never costs
// the flight: the error is kept, the flight flies on without video.
#include <memory>
#include <string>

#include "rmpcatch/flight/clock.hpp"
#include "rmpcatch/flight/observer.hpp"
#include "rmpcatch/render/video.hpp"

namespace rmpcatch::flight {

/// The camera video's overlay for the flight now: the pilot's mode (and the
/// Fig. 3.2 grid for the thesis's pilot), the last detection, the relative speed.
render::OverlayInfo videoOverlay(const Flight& f);

class VideoObserver : public FlightObserver {
 public:
  /// Opens DIR/camera.mp4 and DIR/chase.mp4 (as params enable) with the
  /// flight's renderer; a failure to start the encoder is kept in error().
  VideoObserver(Flight& flight, const render::VideoParams& params, const std::string& dir);
  ~VideoObserver() override;
  void onStart(const Flight& f) override;
  void onTick(const Flight& f) override;
  /// Finishes both files (idempotent); a failure is kept in error().
  void close();
  int frames() const { return frames_; }
  const std::string& error() const { return error_; }
  /// The videos being written (null once closed or failed): tests read its last chase camera.
  const render::FlightVideo* video() const { return video_.get(); }

 private:
  render::VideoParams p_;
  std::unique_ptr<render::FlightVideo> video_;
  EventClock clock_;
  std::string error_;
  int frames_ = 0;
};

}  // namespace rmpcatch::flight
