// Flight's part of step 1 (flight.hpp, "One tick"): the sensors made at each
// reset, and each tick's readings handed to the target feed. The sensors
// themselves are sensors.hpp's, the feed estimation/target_feed.hpp's.
#include "rmpcatch/flight/flight.hpp"

namespace rmpcatch::flight {

// Each sensor from its own seed stream; the estimator runs when the pilot reads
// it, decoys need it (association, the designation's gate) or estimator.run says so.
void Flight::resetSensors(std::uint64_t seed, const Vec3& target0) {
  const bool decoys = params_.decoys.count > 0;
  const bool designation = camera_on_ && decoys && params_.decoys.designation_std_m > 0.0;
  const bool estimator = camera_on_ && (params_.estimator_always || pilot_->readsTargetEstimate() || decoys ||
                                        params_.perception.gimbal.enabled);  // a gimbal aims at the estimate
  estimation::TargetFeedParams fp = targetFeedParams(params_, estimator, designation);
  cue_ = camera_on_ && params_.cue.enabled ? std::make_unique<CueSensor>(params_.cue, dt_, seed, target0) : nullptr;
  if (cue_) {
    fp.cue = true;
    fp.cue_tracker = cueTrackerParams(params_.cue, cue_->handover());
    fp.cue_acquire_s = params_.cue.acquire_timeout_s;
  }
  feed_ = std::make_unique<estimation::TargetFeed>(fp);
  odometry_ = std::make_unique<OdometrySensor>(params_.odometry, dt_, seed);
  designation_ = designation ? std::make_unique<DesignationSensor>(params_.decoys, dt_, seed) : nullptr;
  camera_ = camera_on_ ? std::make_unique<CameraSensor>(params_.perception, dt_, seed, *detector_,
                                                        decoys ? feed_.get() : nullptr, draw_.cameraMount())
                       : nullptr;
}

// Step 1: designation or cue, camera frame, deliveries; false when the target is lost.
bool Flight::sense(const SensorInput& in) {
  DesignationReport report;
  if (designation_ && designation_->measure(in, report)) feed_->onDesignation(report.t_s, report.p_world);
  if (cue_ && cue_->measure(in, cue_scan_)) feed_->onCueScan(cue_scan_);
  CameraFrame frame;
  if (camera_->measure(in, frame)) {
    last_frame_ = frame.measured;
    for (FlightObserver* o : observers_) o->onCameraFrame(*this, frame.raw, frame.measured);
  }
  // Of everything delivered by now, the pilot sees the newest; the feed gets
  // every one at its frame time (the latency is in t - t_s).
  CameraSensor::Delivery d;
  while (camera_->deliver(in.tick, d)) {
    fresh_ = last_delivered_ = d.det;
    fresh_mount_ = d.mount;
    have_fresh_ = true;
    if (d.det.valid) last_valid_t_s_ = in.t_s;
    feed_->onDetection(d.det, d.pose);
  }
  if (in.t_s - last_valid_t_s_ >= params_.outcome.lost_after_s && !feed_->designationFresh(in.t_s) && !after_capture_ &&
      !mission_.onPad()) {
    endWith(Outcome::kLost, in.t_s);
    return false;
  }
  return true;
}

}  // namespace rmpcatch::flight
