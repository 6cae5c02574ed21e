#pragma once
// log.csv as an observer: one row per log period (sim.log_rate_hz) with the
// carrier's state, the reference, the rotors, the target, the camera and the
// pilot's own columns (Pilot::logColumns). Numbers are formatted with
// std::to_chars (%.10g, "nan"), appended to one buffer that the caller writes out.
#include <string>
#include <vector>

#include "rmpcatch/flight/observer.hpp"

namespace rmpcatch::flight {

class CsvLogObserver : public FlightObserver {
 public:
  void onStart(const Flight& f) override;
  void onTick(const Flight& f) override;
  /// The whole log so far (header + rows).
  const std::string& text() const { return text_; }

 private:
  void add(double x);
  void add(const Vec3& v) { add(v.x()), add(v.y()), add(v.z()); }
  std::string text_;
  std::vector<double> pilot_values_;
  bool first_ = true;
  bool air_ = false;  // wind / drag columns
  bool net_ = false;  // net physics: the target in the pocket
};

/// `x` as "%.10g" (round-trip enough for logs), "nan" for NaN, appended to `out`.
void appendDouble(std::string& out, double x);

}  // namespace rmpcatch::flight
