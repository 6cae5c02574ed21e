#pragma once
// Helpers shared by the flight tests: fly a flight to its end with the standard
// metrics, and a pilot that records what it is given and holds its start.
#include <cstdint>
#include <string>
#include <vector>

#include "rmpcatch/flight/flight.hpp"
#include "rmpcatch/flight/metrics.hpp"

namespace rmpcatch::flight_test {

/// Resets `f` with `seed`, flies it to its end and returns its metrics.
inline flight::FlightMetrics fly(flight::Flight& f, std::uint64_t seed, bool series = false) {
  flight::MetricsObserver m(series);
  f.attach(m);
  f.reset(seed);
  f.run();
  f.detach(m);
  return m.metrics();
}

/// Records what a pilot is given (each call, each envelope change), and hovers.
class RecordingPilot : public flight::Pilot {
 public:
  std::string kind() const override { return "recording"; }
  bool usesCamera() const override { return true; }
  void reset(const flight::PilotSetup& setup) override {
    calls.clear();
    envelope_changes.clear();
    setup_ = setup;
  }
  bool plan(const flight::PilotInput& in, Trajectory& out) override {
    calls.push_back({in.t_s, in.detection != nullptr, in.detection ? in.detection->t_s : -1.0,
                     in.detection && in.detection->valid});
    out = holdTrajectory(setup_.start.p_world, 0.0, in.t_s);
    return true;
  }
  void onEnvelopeChange(const AccelerationEnvelope& envelope) override {
    envelope_changes.push_back({calls.size(), envelope});
  }
  struct Call {
    double t_s;
    bool has_detection;
    double frame_t_s;
    bool valid;
  };
  struct EnvelopeChange {
    std::size_t calls_before;  ///< plan calls made before the change
    AccelerationEnvelope envelope;
  };
  std::vector<Call> calls;
  std::vector<EnvelopeChange> envelope_changes;
  flight::PilotSetup setup_;
};

}  // namespace rmpcatch::flight_test
