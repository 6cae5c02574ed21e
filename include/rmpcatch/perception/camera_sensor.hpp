#pragma once
// The camera as a sensor in the loop: frames at a fixed rate, the noise model
// applied to whatever the detector saw, and a delivery latency. The detector
// itself (analytic or rendered) is called by the runner when a frame is due.
#include <cstdint>
#include <deque>
#include <optional>

#include "rmpcatch/common/types.hpp"
#include "rmpcatch/perception/noise.hpp"

namespace rmpcatch::perception {

struct SensorParams {
  double rate_hz = 30.0;    ///< frames at t = k / rate_hz
  double latency_s = 0.0;   ///< a frame's detection reaches the planner at t_frame + latency
};

class CameraSensor {
 public:
  CameraSensor(const SensorParams& params, const NoiseParams& noise, const CameraModel& camera, std::uint64_t seed);

  /// Is a camera frame due at time t_s (the first call at or after k / rate_hz)?
  bool frameDue(double t_s) const { return t_s >= next_frame_t_s_ - 1e-9; }
  double nextFrameTime() const { return next_frame_t_s_; }

  /// The detector's output for the frame at raw.t_s: noise is applied, the result
  /// is queued for delivery and returned (e.g. for logging and the video overlay).
  Detection submit(const Detection& raw);

  /// The newest detection delivered by time t_s (t_frame + latency <= t_s) that
  /// has not been returned before; nullopt when nothing new arrived.
  std::optional<Detection> poll(double t_s);

  long framesTaken() const { return frames_; }
  const SensorParams& params() const { return p_; }

 private:
  SensorParams p_;
  GaussMarkovNoise noise_;
  std::deque<Detection> queue_;
  double next_frame_t_s_ = 0.0;
  long frames_ = 0;
};

}  // namespace rmpcatch::perception
