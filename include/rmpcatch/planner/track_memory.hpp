#pragma once
// The target's own past as a predictor (docs/PLANNER.md "Track memory"). A
// target that repeats its path (a racing lap, a patrol, an orbit) is predicted
// far better by what it did the last time it was here than by extrapolating
// its present velocity. The memory keeps the estimated target states of the
// last `length_s`; a query with the present (p, v) looks for the past state,
// at least `min_age_s` old, nearest in position and velocity (and, of equal
// ones, the more recent: a match's cost grows by 0.1 per min_age_s of age,
// as a racing line drifts from lap to lap); when one is
// within the match radii, the prediction replays what followed it, shifted by
// the present offset, for as long as the memory goes on (never into the last
// `min_age_s`' own future). Maths only, no allocation after the first fill.
#include <cstddef>
#include <vector>

#include "rmpcatch/common/types.hpp"

namespace rmpcatch::planner {

struct TrackMemoryParams {
  double length_s = 0.0;      ///< how far back it keeps the target's states, s (0: off)
  double min_age_s = 3.0;     ///< a matched state is at least this old, s
  double match_m = 1.5;       ///< position radius of a match, m
  double match_mps = 2.0;     ///< velocity radius of a match, m/s
  double sample_s = 0.1;      ///< states closer together than this are not kept twice, s
};

/// A match: the past state at index `index` (time t_s) stands for the present.
struct TrackMatch {
  bool found = false;
  double t_s = 0.0;        ///< time of the matched past state
  Vec3 offset = Vec3::Zero();  ///< present position minus the matched one
  double span_s = 0.0;     ///< how far ahead the memory can replay, s
};

class TrackMemory {
 public:
  explicit TrackMemory(const TrackMemoryParams& p = {}) : p_(p) {}
  bool enabled() const { return p_.length_s > 0.0; }
  void clear() { samples_.clear(); }
  /// Keeps the estimated state at t_s (times increase; closer than sample_s to
  /// the last kept one: ignored); drops states older than length_s.
  void add(double t_s, const Vec3& p, const Vec3& v);
  /// The past state matching the present (t_s, p, v), or found = false.
  TrackMatch match(double t_s, const Vec3& p, const Vec3& v) const;
  /// The remembered position and velocity at time t_s (between kept states:
  /// linear), plus nothing: callers add the match's offset.
  void at(double t_s, Vec3& p, Vec3& v) const;
  std::size_t size() const { return samples_.size(); }
  /// The mean position and mean speed of the kept states at most window_s
  /// older than t_s; returns how many there were (0: p and speed untouched).
  std::size_t recentMean(double t_s, double window_s, Vec3& p, double& speed_mps) const;

 private:
  struct Sample {
    double t_s;
    Vec3 p, v;
  };
  TrackMemoryParams p_;
  std::vector<Sample> samples_;  ///< increasing t_s
};

}  // namespace rmpcatch::planner
