#include "rmpcatch/planner/track_memory.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>

namespace rmpcatch::planner {

void TrackMemory::add(double t_s, const Vec3& p, const Vec3& v) {
  if (!enabled()) return;
  if (!samples_.empty() && t_s < samples_.back().t_s + p_.sample_s - 1e-9) return;
  samples_.push_back({t_s, p, v});
  // Drop what is older than the memory's length (the vector keeps its capacity).
  std::size_t old = 0;
  while (old < samples_.size() && samples_[old].t_s < t_s - p_.length_s) ++old;
  if (old > 0) samples_.erase(samples_.begin(), samples_.begin() + static_cast<std::ptrdiff_t>(old));
}

TrackMatch TrackMemory::match(double t_s, const Vec3& p, const Vec3& v) const {
  TrackMatch best;
  if (samples_.size() < 2) return best;
  const double r2 = p_.match_m * p_.match_m, w2 = p_.match_mps * p_.match_mps;
  double best_cost = std::numeric_limits<double>::infinity();  // a match has both terms below 1
  for (const Sample& s : samples_) {
    if (s.t_s > t_s - p_.min_age_s) break;
    const double dp = (s.p - p).squaredNorm() / r2, dv = (s.v - v).squaredNorm() / w2;
    if (dp > 1.0 || dv > 1.0) continue;
    // The more recent lap is the better guess (a racing line drifts from lap to lap).
    const double cost = dp + dv + 0.1 * (t_s - s.t_s) / p_.min_age_s;
    if (cost < best_cost) {
      best_cost = cost;
      best.found = true;
      best.t_s = s.t_s;
      best.offset = p - s.p;
    }
  }
  // It replays up to the newest kept state.
  if (best.found) best.span_s = samples_.back().t_s - best.t_s;
  return best;
}

std::size_t TrackMemory::recentMean(double t_s, double window_s, Vec3& p, double& speed_mps) const {
  Vec3 sum = Vec3::Zero();
  double speed = 0.0;
  std::size_t n = 0;
  for (auto it = samples_.rbegin(); it != samples_.rend() && t_s - it->t_s <= window_s; ++it, ++n) {
    sum += it->p;
    speed += it->v.norm();
  }
  if (n > 0) {
    p = sum / static_cast<double>(n);
    speed_mps = speed / static_cast<double>(n);
  }
  return n;
}

void TrackMemory::at(double t_s, Vec3& p, Vec3& v) const {
  if (samples_.empty()) {
    p.setZero(), v.setZero();
    return;
  }
  if (t_s <= samples_.front().t_s) {
    p = samples_.front().p, v = samples_.front().v;
    return;
  }
  if (t_s >= samples_.back().t_s) {
    p = samples_.back().p, v = samples_.back().v;
    return;
  }
  const auto it = std::upper_bound(samples_.begin(), samples_.end(), t_s,
                                   [](double t, const Sample& s) { return t < s.t_s; });
  const Sample& b = *it;
  const Sample& a = *(it - 1);
  const double w = (t_s - a.t_s) / (b.t_s - a.t_s);
  p = a.p + w * (b.p - a.p);
  v = a.v + w * (b.v - a.v);
}

}  // namespace rmpcatch::planner
