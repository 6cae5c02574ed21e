#include "rmpcatch/sim/evader.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rmpcatch::sim {

namespace {

void require(bool ok, const char* key, const char* range) {
  if (!ok) throw std::invalid_argument(std::string("target.evader.") + key + ": must be in " + range);
}

Vec3 clampedNorm(const Vec3& v, double limit) {
  const double n = v.norm();
  return n > limit ? Vec3(v * (limit / n)) : v;
}

// A unit vector, or `fallback` when v is (nearly) zero.
Vec3 unitOr(const Vec3& v, const Vec3& fallback) {
  const double n = v.norm();
  return n > 1e-9 ? Vec3(v / n) : fallback;
}

}  // namespace

const char* strategyName(EvadeStrategy s) {
  switch (s) {
    case EvadeStrategy::kFlee: return "flee";
    case EvadeStrategy::kJink: return "jink";
    case EvadeStrategy::kBreak: return "break";
  }
  return "?";
}

void validate(const EvaderParams& p) {
  require(p.speed_max_mps > 0.0 && p.speed_max_mps <= 50.0, "speed_max_mps", "(0, 50]");
  require(p.accel_max_mps2 > 0.0 && p.accel_max_mps2 <= 100.0, "accel_max_mps2", "(0, 100]");
  require(p.velocity_gain_per_s > 0.0 && p.velocity_gain_per_s <= 100.0, "velocity_gain_per_s", "(0, 100]");
  require(p.cruise_speed_mps >= 0.0 && p.cruise_speed_mps <= p.speed_max_mps, "cruise_speed_mps",
          "[0, speed_max_mps]");
  require(p.reaction_s >= 0.0 && p.reaction_s <= 5.0, "reaction_s", "[0, 5]");
  require(p.sense_range_m > 0.0 && p.sense_range_m <= 1e4, "sense_range_m", "(0, 10000]");
  require(p.sense_half_angle_rad > 0.0 && p.sense_half_angle_rad <= M_PI, "sense_half_angle_deg", "(0, 180]");
  require(p.flee_up_weight >= 0.0 && p.flee_up_weight <= 10.0, "flee_up_weight", "[0, 10]");
  require(p.jink_cone_rad >= 0.0 && p.jink_cone_rad <= M_PI, "jink_cone_deg", "[0, 180]");
  require(p.jink_rate_far_hz >= 0.0 && p.jink_rate_far_hz <= 50.0, "jink_rate_far_hz", "[0, 50]");
  require(p.jink_rate_near_hz >= 0.0 && p.jink_rate_near_hz <= 50.0, "jink_rate_near_hz", "[0, 50]");
  require(p.jink_near_m >= 0.0 && p.jink_far_m > p.jink_near_m, "jink_far_m", "(jink_near_m, ...)");
  require(p.break_time_to_go_s > 0.0 && p.break_time_to_go_s <= 30.0, "break_time_to_go_s", "(0, 30]");
  require(p.break_duration_s > 0.0 && p.break_duration_s <= 30.0, "break_duration_s", "(0, 30]");
}

Evader::Evader(const EvaderParams& params, const Vec3& p0, const Vec3& heading, std::uint64_t seed)
    : prm_(params), rng_(seed), p_(p0), v_(Vec3::Zero()) {
  validate(prm_);
  cruise_ = unitOr(heading, Vec3::UnitX()) * prm_.cruise_speed_mps;
  v_ = cruise_;
}

bool Evader::seenCarrier(double t_s, Seen& out) const {
  // The newest kept state at least reaction_s old.
  bool found = false;
  for (const Seen& s : history_) {
    if (s.t_s > t_s - prm_.reaction_s + 1e-12) break;
    out = s;
    found = true;
  }
  return found;
}

Vec3 Evader::jinkDirection(const Vec3& away) {
  // A direction within the cone about `away`, drawn uniformly on the cap.
  const double cos_min = std::cos(prm_.jink_cone_rad);
  const double c = 1.0 - rng_.uniform01() * (1.0 - cos_min);
  const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
  const double phi = rng_.uniform(0.0, 2.0 * M_PI);
  const Vec3 e1 = unitOr(away.cross(Vec3::UnitZ()), Vec3::UnitY());
  const Vec3 e2 = away.cross(e1);
  return c * away + s * (std::cos(phi) * e1 + std::sin(phi) * e2);
}

Vec3 Evader::desiredVelocity(double dt, const Seen* carrier) {
  if (!carrier) return cruise_;
  const Vec3 r = p_ - carrier->p;  // from the carrier to the evader
  const double range = r.norm();
  const Vec3 away = unitOr(r, Vec3::UnitZ());
  switch (prm_.strategy) {
    case EvadeStrategy::kFlee: {
      Vec3 dir = away + prm_.flee_up_weight * Vec3::UnitZ();
      if (prm_.ceiling_z_m - p_.z() < 1.0) dir.z() = std::min(dir.z(), 0.0);
      return unitOr(dir, away) * prm_.speed_max_mps;
    }
    case EvadeStrategy::kJink: {
      const double w = std::clamp((prm_.jink_far_m - range) / (prm_.jink_far_m - prm_.jink_near_m), 0.0, 1.0);
      const double rate = prm_.jink_rate_far_hz + w * (prm_.jink_rate_near_hz - prm_.jink_rate_far_hz);
      // One uniform draw a step: a redraw with probability 1 − exp(−rate dt).
      if (jink_dir_.isZero() || rng_.uniform01() < 1.0 - std::exp(-rate * dt)) {
        jink_dir_ = jinkDirection(away);
        ++jinks_;
      }
      return jink_dir_ * prm_.speed_max_mps;
    }
    case EvadeStrategy::kBreak: {
      const double closing = -(v_ - carrier->v).dot(away);  // > 0: the carrier closes
      if (!broke_ && closing > 1e-6 && range / closing < prm_.break_time_to_go_s) {
        broke_ = true;
        break_left_s_ = prm_.break_duration_s;
        // Level, perpendicular to the line of sight, away from the carrier's sideways motion.
        Vec3 side = unitOr(Vec3(-away.y(), away.x(), 0.0), Vec3::UnitY());
        if ((carrier->v - v_).dot(side) > 0.0) side = -side;
        break_dir_ = side;
      }
      if (break_left_s_ > 0.0) return break_dir_ * prm_.speed_max_mps;
      return cruise_;
    }
  }
  return cruise_;
}

void Evader::step(double t_s, double dt, const Vec3& carrier_p, const Vec3& carrier_v) {
  history_.push_back({t_s, carrier_p, carrier_v});
  while (history_.size() > 1 && history_[1].t_s <= t_s - prm_.reaction_s + 1e-12) history_.pop_front();
  Seen seen{};
  const bool have = seenCarrier(t_s, seen);
  if (have) aware_ = senses(seen.p);
  Vec3 v_des = commanded_ ? command_ : desiredVelocity(dt, aware_ ? &seen : nullptr);
  if (break_left_s_ > 0.0) break_left_s_ = std::max(0.0, break_left_s_ - dt);
  // Above the floor: descend no faster than it can stop in (half its
  // acceleration), and than the velocity's first-order lag allows without
  // overshoot: v_des = -(gain / 4) room makes z'' + gain z' + gain²/4 z = 0,
  // critically damped.
  const double room = std::max(0.0, p_.z() - prm_.floor_z_m);
  const double floor_vz = -std::min(std::sqrt(prm_.accel_max_mps2 * room), 0.25 * prm_.velocity_gain_per_s * room);
  const bool floor_bound = v_des.z() < floor_vz || v_.z() < floor_vz;
  v_des.z() = std::max(v_des.z(), floor_vz);
  Vec3 a = clampedNorm(prm_.velocity_gain_per_s * (v_des - v_), prm_.accel_max_mps2);
  if (commanded_ && floor_bound) {
    // An agent's command against the floor: the vertical braking takes the
    // acceleration it needs first and the horizontal part what is left, so
    // that a saturated horizontal command cannot starve the braking and the
    // evader never stops on the floor faster than accel_max_mps2 allows.
    // (The scripted strategies keep the shared clip above: their flights do
    // not change.)
    const double amax = prm_.accel_max_mps2;
    const double az = std::clamp(prm_.velocity_gain_per_s * (v_des.z() - v_.z()), -amax, amax);
    Vec3 h = prm_.velocity_gain_per_s * (v_des - v_);
    h.z() = 0.0;
    h = clampedNorm(h, std::sqrt(std::max(0.0, amax * amax - az * az)));
    a = Vec3(h.x(), h.y(), az);
  }
  v_ = clampedNorm(v_ + a * dt, prm_.speed_max_mps);
  p_ += v_ * dt;
  // A dive faster than the braking can absorb stops on the floor.
  if (p_.z() < prm_.floor_z_m) {
    p_.z() = prm_.floor_z_m;
    v_.z() = std::max(0.0, v_.z());
  }
}

void Evader::setCommand(const Vec3& v_des) {
  const double n = v_des.norm();
  // Shortened only when longer than the top speed by more than rounding, so a
  // strategy's velocity (unit vector x speed_max_mps) is flown bit for bit.
  command_ = n > prm_.speed_max_mps * (1.0 + 1e-12) ? Vec3(v_des * (prm_.speed_max_mps / n)) : v_des;
  commanded_ = true;
}

bool Evader::sense(double t_s, const Vec3& carrier_p, const Vec3& carrier_v, Vec3& seen_p, Vec3& seen_v) const {
  // As step(): the newest state at least reaction_s old, the one step() would push included.
  const Seen* seen = nullptr;
  for (const Seen& s : history_) {
    if (s.t_s > t_s - prm_.reaction_s + 1e-12) break;
    seen = &s;
  }
  Seen now{t_s, carrier_p, carrier_v};
  if (now.t_s <= t_s - prm_.reaction_s + 1e-12) seen = &now;
  if (!seen) return false;  // nothing old enough yet (the start): step() stays unaware
  const bool aware = senses(seen->p);
  if (aware) seen_p = seen->p, seen_v = seen->v;
  return aware;
}

bool Evader::senses(const Vec3& carrier_p) const {
  const Vec3 d = carrier_p - p_;  // from the evader to the carrier
  const double range = d.norm();
  const double below = range > 1e-9 ? std::acos(std::clamp(-d.z() / range, -1.0, 1.0)) : 0.0;
  return range <= prm_.sense_range_m && below <= prm_.sense_half_angle_rad;
}

}  // namespace rmpcatch::sim
