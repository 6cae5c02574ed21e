#pragma once
// replay.csv as an observer: what the 3D replay draws beyond log.csv, at a lower
// rate (replay_rate_hz, 10 Hz): the active plan (the trajectory the controller
// flies, sampled ahead of now), the target estimate with the principal axes of
// its position covariance (1 sigma), every decoy's position and the target
// body's attitude (a recorded flight's quaternions; upright otherwise). Also the
// terrain the flight flies over (terrainJson: the height field's samples, as
// MuJoCo's collision has them). Reading only: the flight is the same with or
// without it.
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
  /// terrain.json's text: {"half_size_m", "n", "heights_m": n*n row-major, row i
  /// at y = -h + 2h i/(n-1), column j at x likewise}; "" for a flat scene.
  const std::string& terrainJson() const { return terrain_; }

 private:
  std::string text_;
  std::string terrain_;
  std::uint64_t period_ticks_ = 1;
  int decoys_ = 0;
};

}  // namespace rmpcatch::flight
