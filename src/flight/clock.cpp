#include "rmpcatch/flight/clock.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rmpcatch::flight {

std::uint64_t ticksPerSecond(double timestep_s) {
  if (!(timestep_s > 0.0) || !std::isfinite(timestep_s)) {
    throw std::invalid_argument("timestep must be positive and finite");
  }
  const double n = 1.0 / timestep_s;
  const double r = std::round(n);
  if (r < 1.0 || std::fabs(n - r) > 1e-9 * n) {
    throw std::invalid_argument("1 / timestep (" + std::to_string(n) + " Hz) must be a whole number of ticks per second");
  }
  return static_cast<std::uint64_t>(r);
}

std::uint64_t periodTicksOrZero(double rate_hz, double timestep_s) {
  if (!(rate_hz > 0.0) || !(timestep_s > 0.0)) return 0;
  const double steps = 1.0 / (rate_hz * timestep_s);
  const double rounded = std::round(steps);
  if (!std::isfinite(steps) || rounded < 1.0 || std::fabs(steps - rounded) > 1e-6 * steps) return 0;
  return static_cast<std::uint64_t>(rounded);
}

std::uint64_t periodTicks(double rate_hz, double timestep_s, const char* what) {
  const std::uint64_t n = periodTicksOrZero(rate_hz, timestep_s);
  if (n == 0) {
    throw std::invalid_argument(std::string(what) + " must divide the physics rate " + std::to_string(1.0 / timestep_s) +
                                " Hz, got " + std::to_string(rate_hz));
  }
  return n;
}

EventClock::EventClock(double rate_hz, double timestep_s) : ticks_per_s_(ticksPerSecond(timestep_s)) {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) throw std::invalid_argument("event rate must be > 0");
  ticks_per_event_ = static_cast<double>(ticks_per_s_) / rate_hz;
  // rate = num/den with den = 1, 10, 100 or 1000 when it has that many decimals.
  den_ = 0;
  for (std::uint64_t den : {1ULL, 10ULL, 100ULL, 1000ULL}) {
    const double x = rate_hz * static_cast<double>(den);
    if (std::fabs(x - std::round(x)) <= 1e-9 * x) {
      num_ = static_cast<std::uint64_t>(std::round(x));
      den_ = den;
      break;
    }
  }
  next_tick_ = 0;
}

std::uint64_t EventClock::tickOf(std::uint64_t k) const {
  if (den_ == 0) return static_cast<std::uint64_t>(std::ceil(static_cast<double>(k) * ticks_per_event_ - 1e-6));
  const std::uint64_t a = k * ticks_per_s_ * den_;
  return (a + num_ - 1) / num_;  // ceil(k N den / num)
}

std::uint64_t EventClock::lastIndexAt(std::uint64_t tick) const {
  if (den_ == 0) return static_cast<std::uint64_t>(std::floor(static_cast<double>(tick) / ticks_per_event_ + 1e-6));
  return tick * num_ / (ticks_per_s_ * den_);  // floor(tick rate / N)
}

void EventClock::fired(std::uint64_t tick) { next_tick_ = tickOf(lastIndexAt(tick) + 1); }

std::uint64_t delayTicks(double delay_s, double timestep_s) {
  if (!(delay_s > 0.0)) return 0;
  return static_cast<std::uint64_t>(std::ceil(delay_s / timestep_s - 1e-6));
}

}  // namespace rmpcatch::flight
