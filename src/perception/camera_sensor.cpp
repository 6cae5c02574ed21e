#include "rmpcatch/perception/camera_sensor.hpp"

#include <cmath>
#include <stdexcept>

namespace rmpcatch::perception {

CameraSensor::CameraSensor(const SensorParams& params, const NoiseParams& noise, const CameraModel& camera,
                           std::uint64_t seed)
    : p_(params), noise_(noise, camera, seed) {
  if (!(p_.rate_hz > 0.0)) throw std::invalid_argument("camera: rate_hz must be > 0");
  if (!(p_.latency_s >= 0.0)) throw std::invalid_argument("camera: latency_s must be >= 0");
}

Detection CameraSensor::submit(const Detection& raw) {
  const Detection out = noise_.apply(raw);
  queue_.push_back(out);
  ++frames_;
  // Next frame index after raw.t_s; frames that were skipped stay skipped.
  const double k = std::floor(raw.t_s * p_.rate_hz + 1e-6) + 1.0;
  next_frame_t_s_ = k / p_.rate_hz;
  return out;
}

std::optional<Detection> CameraSensor::poll(double t_s) {
  std::optional<Detection> out;
  while (!queue_.empty() && queue_.front().t_s + p_.latency_s <= t_s + 1e-9) {
    out = queue_.front();
    queue_.pop_front();
  }
  return out;
}

}  // namespace rmpcatch::perception
