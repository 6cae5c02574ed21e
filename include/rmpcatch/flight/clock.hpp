#pragma once
// The one time base of a flight: physics ticks. Everything else (controller,
// pilot, camera, camera latency, log, video) happens on ticks, decided with
// integer arithmetic, so that no event depends on a floating-point tolerance.
// Time in seconds is derived from the tick: t = tick * timestep.
#include <cstdint>

namespace rmpcatch::flight {

/// Physics ticks per second of a timestep: throws std::invalid_argument unless
/// 1 / timestep_s is an integer (within 1e-9 relative).
std::uint64_t ticksPerSecond(double timestep_s);

/// Ticks per period of a rate that divides the physics rate, 0 when it does not.
std::uint64_t periodTicksOrZero(double rate_hz, double timestep_s);
/// The same; throws std::invalid_argument naming `what` when it does not divide.
std::uint64_t periodTicks(double rate_hz, double timestep_s, const char* what);

/// Events at a rate that need not divide the physics rate (a 30 Hz camera on a
/// 500 Hz clock): event k happens on the first tick at or after k / rate_hz,
/// i.e. tick ceil(k N / rate) for N ticks per second, computed exactly for
/// rates with up to three decimals (29.97 Hz), to 1e-6 of a tick otherwise.
class EventClock {
 public:
  EventClock() = default;
  EventClock(double rate_hz, double timestep_s);

  bool due(std::uint64_t tick) const { return tick >= next_tick_; }
  /// An event happened at `tick`: the next one is the first event index after it.
  void fired(std::uint64_t tick);
  std::uint64_t nextTick() const { return next_tick_; }
  /// Tick of event k.
  std::uint64_t tickOf(std::uint64_t k) const;
  /// Index of the last event at or before `tick`.
  std::uint64_t lastIndexAt(std::uint64_t tick) const;

 private:
  // rate = num / den events per second, N ticks per second (den = 0: not exact).
  std::uint64_t num_ = 1, den_ = 1, ticks_per_s_ = 1;
  double ticks_per_event_ = 1.0;
  std::uint64_t next_tick_ = 0;
};

/// A delay of `delay_s` as whole ticks, rounded up (a detection is never
/// delivered before its latency has passed).
std::uint64_t delayTicks(double delay_s, double timestep_s);

}  // namespace rmpcatch::flight
