#pragma once
// Observers watch a flight without changing it: metrics, the CSV log, the
// videos and any user callback are observers attached to the Flight. The
// flight calls them at fixed points of each physics tick (flight.hpp, "One
// tick"); they read the flight through its const accessors.
#include <functional>

#include "rmpcatch/common/types.hpp"
#include "rmpcatch/control/tracking_controller.hpp"

namespace rmpcatch::flight {

class Flight;

/// One pilot call, as the observers see it.
struct PilotCall {
  double t_s = 0.0;
  bool new_trajectory = false;   ///< the controller now flies `trajectory`
  const Trajectory* trajectory = nullptr;  ///< the trajectory the controller flies after the call
  double wall_us = 0.0;          ///< wall time of the call
};

class FlightObserver {
 public:
  virtual ~FlightObserver() = default;
  /// After reset, before the first tick.
  virtual void onStart(const Flight& flight) { (void)flight; }
  /// A camera frame was taken: the detector's raw output and the measurement
  /// after the sensor noise (the one that will be delivered after the latency).
  virtual void onCameraFrame(const Flight& flight, const Detection& raw, const Detection& measured) {
    (void)flight, (void)raw, (void)measured;
  }
  virtual void onPilotCall(const Flight& flight, const PilotCall& call) { (void)flight, (void)call; }
  virtual void onControl(const Flight& flight, const control::ControlOutput& out) { (void)flight, (void)out; }
  /// Every tick after camera, pilot and controller, before the physics step:
  /// the flight's state is the state at the start of the tick.
  virtual void onTick(const Flight& flight) { (void)flight; }
  /// The flight has ended (outcome set), or was stopped.
  virtual void onEnd(const Flight& flight) { (void)flight; }
};

/// A user callback on every tick (or every `period_ticks`-th), e.g. from Python.
class CallbackObserver : public FlightObserver {
 public:
  using Callback = std::function<void(const Flight&)>;
  explicit CallbackObserver(Callback on_tick, std::uint64_t period_ticks = 1)
      : on_tick_(std::move(on_tick)), period_(period_ticks ? period_ticks : 1) {}
  void onTick(const Flight& flight) override;

 private:
  Callback on_tick_;
  std::uint64_t period_;
};

}  // namespace rmpcatch::flight
