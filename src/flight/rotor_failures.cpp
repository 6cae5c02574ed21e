#include "rmpcatch/flight/rotor_failures.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "rmpcatch/flight/clock.hpp"
#include "rmpcatch/flight/params.hpp"

namespace rmpcatch::flight {

namespace {
void inRange(const char* key, const char* field, double value, const Range& range) {
  if (!range.contains(value)) {
    throw ParamError(key, std::string(field) + "must be in " + range.str() + ", got " + std::to_string(value));
  }
}
}  // namespace

RotorFailureSchedule::RotorFailureSchedule(const std::vector<sim::RotorFailure>& failures, double detect_delay_s,
                                           double dt, const VehicleParams& vehicle) {
  inRange("vehicle.rotor_failure_detect_delay_s", "", detect_delay_s, FlightParams::kRotorFailureDetectDelay);
  const std::uint64_t delay = delayTicks(detect_delay_s, dt);
  for (const sim::RotorFailure& f : failures) {
    inRange("vehicle.rotor_failures", "rotor ", f.rotor, sim::limits::kRotorIndex);
    inRange("vehicle.rotor_failures", "at_s ", f.at_s, sim::limits::kRotorFailureAt);
    inRange("vehicle.rotor_failures", "efficiency ", f.efficiency, sim::limits::kRotorEfficiency);
    ScheduledRotorFailure s;
    s.failure = f;
    s.tick = delayTicks(f.at_s, dt);
    s.detected_tick = s.tick + delay;
    s.at_s = static_cast<double>(s.tick) * dt;
    s.detected_s = static_cast<double>(s.detected_tick) * dt;
    failures_.push_back(s);
  }
  // Same tick: the later entry wins (stable sort keeps the configured order).
  std::stable_sort(failures_.begin(), failures_.end(),
                   [](const ScheduledRotorFailure& a, const ScheduledRotorFailure& b) { return a.tick < b.tick; });
  control::RotorAllocator check(vehicle);
  control::RotorVector e = control::RotorVector::Ones();
  for (const ScheduledRotorFailure& s : failures_) {
    e(s.failure.rotor) = s.failure.efficiency;
    try {
      check.setRotorEfficiency(e);
    } catch (const std::invalid_argument& err) {
      throw ParamError("vehicle.rotor_failures", std::string("must leave a rotor set the controller can fly (one rotor, "
                                                             "or two opposite ones): ") + err.what());
    }
  }
}

void RotorFailureSchedule::reset() {
  next_applied_ = next_detected_ = 0;
  known_efficiency_.setOnes();
}

bool RotorFailureSchedule::tick(std::uint64_t k, sim::World& world) {
  while (next_applied_ < failures_.size() && failures_[next_applied_].tick <= k) {
    const sim::RotorFailure& f = failures_[next_applied_++].failure;
    world.setRotorEfficiency(f.rotor, f.efficiency);
  }
  // Detection ticks are in the same order as the failure ticks (one delay for all).
  bool told = false;
  while (next_detected_ < failures_.size() && failures_[next_detected_].detected_tick <= k) {
    const sim::RotorFailure& f = failures_[next_detected_++].failure;
    known_efficiency_(f.rotor) = f.efficiency;
    told = true;
  }
  return told;
}

}  // namespace rmpcatch::flight
