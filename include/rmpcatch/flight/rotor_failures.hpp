#pragma once
// The rotor failures of a flight on its clock (FlightParams::rotor_failures;
// docs/DYNAMICS.md "Rotor failure"): each applied to the world on the first
// tick at or after at_s, and detected rotor_failure_detect_delay_s later
// (delayTicks rounds both up), when the controller and the pilot learn of it.
#include <cstdint>
#include <vector>

#include "rmpcatch/common/vehicle.hpp"
#include "rmpcatch/control/allocation.hpp"
#include "rmpcatch/sim/world.hpp"

namespace rmpcatch::flight {

/// A configured rotor failure on the flight's clock.
struct ScheduledRotorFailure {
  sim::RotorFailure failure;
  std::uint64_t tick = 0;           ///< the world applies it at the start of this tick
  std::uint64_t detected_tick = 0;  ///< controller and pilot envelope learn of it here
  double at_s = 0.0;                ///< tick x timestep
  double detected_s = 0.0;          ///< detected_tick x timestep
};

class RotorFailureSchedule {
 public:
  RotorFailureSchedule() = default;
  /// Checks every failure and every rotor set the controller will be told of:
  /// a failure the allocation cannot fly is a ParamError (params.hpp) here,
  /// not an exception mid-flight.
  RotorFailureSchedule(const std::vector<sim::RotorFailure>& failures, double detect_delay_s, double timestep_s,
                       const VehicleParams& vehicle);

  /// Every rotor whole again, nothing applied or detected.
  void reset();
  /// Failures still to be detected.
  bool pending() const { return next_detected_ < failures_.size(); }
  /// Applies the failures due by `tick` to `world`; true when some were
  /// detected at `tick` (knownEfficiency() changed).
  bool tick(std::uint64_t tick, sim::World& world);
  /// Each rotor's efficiency as the controller knows it (detected failures).
  const control::RotorVector& knownEfficiency() const { return known_efficiency_; }
  /// In the order of their ticks (same tick: the configured order).
  const std::vector<ScheduledRotorFailure>& failures() const { return failures_; }

 private:
  std::vector<ScheduledRotorFailure> failures_;
  std::size_t next_applied_ = 0, next_detected_ = 0;
  control::RotorVector known_efficiency_ = control::RotorVector::Ones();
};

}  // namespace rmpcatch::flight
