#pragma once
// replay.csv as an observer: what the 3D replay draws beyond log.csv, at a lower
// rate (replay_rate_hz, 10 Hz): the active plan (the trajectory the controller
// flies, sampled ahead of now), the target estimate with the principal axes of
// its position covariance (1 sigma), and every decoy's position. Reading only:
// the flight is the same with or without it.
#include <string>

#include "rmpcatch/flight/observer.hpp"

namespace rmpcatch::flight {

class ReplayLogObserver : public FlightObserver {
 public:
  static constexpr double kRateHz = 10.0;
  static constexpr int kPlanSamples = 11;       ///< plan points at now + k * kPlanStep_s
  static constexpr double kPlanStep_s = 0.2;
  void onStart(const Flight& f) override;
  void onTick(const Flight& f) override;
  const std::string& text() const { return text_; }

 private:
  std::string text_;
  std::uint64_t period_ticks_ = 1;
  int decoys_ = 0;
};

}  // namespace rmpcatch::flight
