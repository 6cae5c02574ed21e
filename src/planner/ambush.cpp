#include "rmpcatch/planner/ambush.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rmpcatch::planner {

const std::vector<AmbushField>& ambushFields() {
  using P = AmbushParams;
  static const std::vector<AmbushField> fields = {
      {"horizon_s", &P::horizon_s, Range::openClosed(0.0, 10.0)},
      {"horizon_free_s", &P::horizon_free_s, Range::openClosed(0.0, 10.0)},
      {"min_s", &P::min_s, Range::openClosed(0.0, 5.0)},
      {"step_s", &P::step_s, Range::closed(0.005, 1.0)},
      {"final_s", &P::final_s, Range::openClosed(0.0, 2.0)},
      {"short_s", &P::short_s, Range::closed(0.0, 10.0)},
      {"short_skilled_s", &P::short_skilled_s, Range::closed(0.0, 10.0)},
      {"skill_lead_s", &P::skill_lead_s, Range::openClosed(0.0, 10.0)},
      {"skill_tau_s", &P::skill_tau_s, Range::openClosed(0.0, 60.0)},
      {"skill_ratio", &P::skill_ratio, Range::openClosed(0.0, 1.0)},
      {"rise_mps", &P::rise_mps, Range::closed(0.0, 5.0)},
      {"accel_h_mps2", &P::accel_h_mps2, Range::openClosed(0.0, 50.0)},
      {"accel_up_mps2", &P::accel_up_mps2, Range::openClosed(0.0, 50.0)},
      {"accel_down_mps2", &P::accel_down_mps2, Range::openClosed(0.0, 50.0)},
      {"end_accel_scale", &P::end_accel_scale, Range::openClosed(0.0, 1.0)},
      {"target_accel_weight", &P::target_accel_weight, Range::closed(0.0, 1.0)},
      {"end_match_h_mps2", &P::end_match_h_mps2, Range::closed(0.0, 50.0)},
      {"strike_target_accel_max_mps2", &P::strike_target_accel_max_mps2, Range::closed(0.0, 50.0)},
      {"terminal_s", &P::terminal_s, Range::closed(0.0, 2.0)},
      {"terminal_kp", &P::terminal_kp, Range::openClosed(0.0, 400.0)},
      {"terminal_kd", &P::terminal_kd, Range::closed(0.0, 100.0)},
      {"terminal_align_m", &P::terminal_align_m, Range::closed(0.0, 5.0)},
      {"terminal_hold_m", &P::terminal_hold_m, Range::closed(0.0, 5.0)},
      {"terminal_exit_m", &P::terminal_exit_m, Range::openClosed(0.0, 20.0)},
      {"terminal_max_s", &P::terminal_max_s, Range::openClosed(0.0, 10.0)},
      {"watch_window_s", &P::watch_window_s, Range::openClosed(0.0, 120.0)},
      {"depth_m", &P::depth_m, Range::closed(0.0, 50.0)},
      {"loiter_speed_mps", &P::loiter_speed_mps, Range::openClosed(0.0, 30.0)},
      {"loiter_gain_per_s", &P::loiter_gain_per_s, Range::openClosed(0.0, 50.0)},
      {"memory_s", &P::memory_s, Range::closed(0.0, 600.0)},
      {"memory_min_age_s", &P::memory_min_age_s, Range::openClosed(0.0, 60.0)},
      {"memory_match_m", &P::memory_match_m, Range::openClosed(0.0, 50.0)},
      {"memory_match_mps", &P::memory_match_mps, Range::openClosed(0.0, 50.0)},
      {"truth_horizon_s", &P::truth_horizon_s, Range::openClosed(0.0, 100.0)},
  };
  return fields;
}

namespace {
void require(bool ok, const std::string& field, const std::string& range) {
  if (!ok) throw std::invalid_argument("pilot.ambush." + field + ": must be in " + range);
}
}  // namespace

void validate(const AmbushParams& p) {
  for (const AmbushField& f : ambushFields()) require(f.range.contains(p.*f.member), f.key, f.range.str());
  require(p.horizon_s >= p.min_s, "horizon_s", "[min_s, 10]");
  require(p.horizon_free_s >= p.min_s, "horizon_free_s", "[min_s, 10]");
}

void cubicEndAccelerations(const Vec3& p0, const Vec3& v0, const Vec3& p1, const Vec3& v1, double T, Vec3& a0,
                           Vec3& a1) {
  // x(τ) = x0 + v0 τ + c2 τ² + c3 τ³ through (x1, v1) at T: with A = x1 − x0 − v0 T
  // and B = v1 − v0, a(0) = (6A − 2BT)/T² and a(T) = a(0) + 6(BT − 2A)/T².
  const Vec3 A = p1 - p0 - T * v0;
  const Vec3 B = v1 - v0;
  a0 = (6.0 * A - 2.0 * T * B) / (T * T);
  a1 = a0 + 6.0 * (T * B - 2.0 * A) / (T * T);
}

AmbushLaw::AmbushLaw(const AmbushParams& p)
    : p_(p), memory_(TrackMemoryParams{p.memory_s, p.memory_min_age_s, p.memory_match_m, p.memory_match_mps, 0.1}) {
  validate(p_);
  if (p_.short_skilled_s > 0.0) forecasts_.resize(1024);
}

void AmbushLaw::reset() {
  memory_.clear();
  match_ = TrackMatch{};
  strike_T_ = 0.0;
  terminal_ = false;
  have_last_ = false;
  recent_speed_ = 0.0;
  strikes_ = 0;
  mode_ = AmbushMode::kNoTarget;
  fc_head_ = fc_size_ = 0;
  err_replay_ = err_estimate_ = -1.0;
  skilled_ = false;
  goal_.setZero();
}

void AmbushLaw::predict(double tau, Vec3& p, Vec3& v) const {
  if (truth_ && !truth_->empty()) {
    if (tau > p_.truth_horizon_s) {  // the truth that far, then constant velocity
      predict(p_.truth_horizon_s, p, v);
      p += (tau - p_.truth_horizon_s) * v;
      return;
    }
    const std::vector<TargetSample>& f = *truth_;
    const double t = last_t_s_ + tau;
    const auto it = std::lower_bound(f.begin(), f.end(), t,
                                     [](const TargetSample& s, double x) { return s.t_s < x; });
    if (it == f.end() || it == f.begin()) {
      const TargetSample& s = it == f.end() ? f.back() : f.front();
      p = s.p_world, v = s.v_world;
      return;
    }
    const TargetSample& a = *(it - 1);
    const double w = (t - a.t_s) / (it->t_s - a.t_s);
    p = a.p_world + w * (it->p_world - a.p_world);
    v = a.v_world + w * (it->v_world - a.v_world);
    return;
  }
  replay(tau, p, v);
  const double short_s = shortHorizon();
  if (tau < short_s) {  // blend into constant acceleration: all of it below short_s/2
    const double w = std::clamp(2.0 - 2.0 * tau / short_s, 0.0, 1.0);
    Vec3 pe, ve;
    extrapolate(tau, pe, ve);
    p = w * pe + (1.0 - w) * p;
    v = w * ve + (1.0 - w) * v;
  }
}

void AmbushLaw::extrapolate(double tau, Vec3& p, Vec3& v) const {
  p = po_ + tau * vo_ + 0.5 * tau * tau * ao_;
  v = vo_ + tau * ao_;
}

void AmbushLaw::replay(double tau, Vec3& p, Vec3& v) const {
  if (match_.found) {
    memory_.at(match_.t_s + std::min(tau, match_.span_s), p, v);
    p += match_.offset + v * std::max(0.0, tau - match_.span_s);
  } else {
    p = po_ + tau * vo_;
    v = vo_;
  }
}

void AmbushLaw::scoreSkill(double t_s, double dt) {
  const std::size_t cap = forecasts_.size();
  const double k = std::min(1.0, dt / p_.skill_tau_s);
  const auto mean = [k](double& m, double e) { m = m < 0.0 ? e : m + k * (e - m); };
  while (fc_size_ > 0 && forecasts_[fc_head_].t_s <= t_s + 1e-9) {  // due: score it against the estimate now
    const Forecast& f = forecasts_[fc_head_];
    if (f.replayed) {
      mean(err_replay_, (f.replay - po_).norm());
      mean(err_estimate_, (f.estimate - po_).norm());
    }
    fc_head_ = (fc_head_ + 1) % cap;
    --fc_size_;
  }
  if (fc_size_ == cap) {  // full (a planner far faster than lead/cap): the oldest goes unscored
    fc_head_ = (fc_head_ + 1) % cap;
    --fc_size_;
  }
  const double L = p_.skill_lead_s;
  Forecast& f = forecasts_[(fc_head_ + fc_size_) % cap];
  ++fc_size_;
  f.t_s = t_s + L;
  f.replayed = match_.found;  // scored only then
  Vec3 v;
  if (f.replayed) replay(L, f.replay, v);
  extrapolate(L, f.estimate, v);
  if (err_replay_ >= 0.0 && err_estimate_ >= 0.0) {  // hysteresis between the ratio and 1
    if (skilled_ && err_replay_ > err_estimate_) skilled_ = false;
    if (!skilled_ && err_replay_ < p_.skill_ratio * err_estimate_) skilled_ = true;
  }
}

bool AmbushLaw::terminal(double t_s, const Vec3& pc, const Vec3& vc, const Vec3& capture, const Vec3& vo, Vec3& a) {
  const Vec3 e = capture - pc;
  const double miss = e.head<2>().norm();
  if (miss > p_.terminal_exit_m || t_s - terminal_t0_s_ > p_.terminal_max_s) {
    terminal_ = false;  // the search looks for a new strike
    strike_T_ = 0.0;
    return false;
  }
  // Rise only once aligned under the target; hold below it until then.
  const bool aligned = miss <= p_.terminal_align_m;
  const Vec3 e_p = e - Vec3(0.0, 0.0, aligned ? 0.0 : p_.terminal_hold_m);
  const Vec3 e_v = vo + Vec3(0.0, 0.0, aligned ? p_.rise_mps : 0.0) - vc;
  mode_ = AmbushMode::kTerminal;
  goal_ = pc + e_p;
  a = ao_ + p_.terminal_kp * e_p + p_.terminal_kd * e_v;
  return true;
}

Vec3 AmbushLaw::command(double t_s, const Vec3& pc, const Vec3& vc, bool valid, const Vec3& po, const Vec3& vo,
                        const Vec3& ao, double capture_height_m) {
  const double dt = have_last_ ? t_s - last_t_s_ : 0.0;
  last_t_s_ = t_s;
  have_last_ = true;
  if (!valid) {
    mode_ = AmbushMode::kNoTarget;
    return -2.0 * vc;  // no track: brake to rest
  }
  po_ = po, vo_ = vo, ao_ = p_.target_accel_weight * ao;
  memory_.add(t_s, po, vo);
  match_ = memory_.enabled() ? memory_.match(t_s, po, vo) : TrackMatch{};
  if (p_.short_skilled_s > 0.0) scoreSkill(t_s, dt);
  Vec3 centre = po;
  recent_speed_ = vo.norm();
  memory_.recentMean(t_s, p_.watch_window_s, centre, recent_speed_);

  const Vec3 below(0.0, 0.0, capture_height_m);
  const Vec3 rise(0.0, 0.0, p_.rise_mps);
  const auto fits = [this](const Vec3& a0, const Vec3& a1) {
    const double k = p_.end_accel_scale;  // the end's limits, of the start's
    return a0.head<2>().norm() <= p_.accel_h_mps2 && a1.head<2>().norm() <= k * p_.accel_h_mps2 &&
           a0.z() <= p_.accel_up_mps2 && a1.z() <= k * p_.accel_up_mps2 && a0.z() >= -p_.accel_down_mps2 &&
           a1.z() >= -k * p_.accel_down_mps2;
  };
  const auto targetAccelAt = [this](double T) {  // the predicted target's, by central differences
    Vec3 p_a, v_a, p_b, v_b;
    predict(T + 0.05, p_a, v_a);
    predict(std::max(0.0, T - 0.05), p_b, v_b);
    return Vec3((v_a - v_b) / (T + 0.05 - std::max(0.0, T - 0.05)));
  };
  // begin: a new strike (the gate on the target's acceleration), not a countdown.
  const auto tryT = [&](double T, bool begin, Vec3& a_out) {
    Vec3 pt, vt, a0, a1;
    predict(T, pt, vt);
    cubicEndAccelerations(pc, vc, pt - below, vt + rise, T, a0, a1);
    if (!fits(a0, a1)) return false;
    const bool gate = begin && p_.strike_target_accel_max_mps2 > 0.0;
    if (p_.end_match_h_mps2 > 0.0 || gate) {
      const Vec3 at = targetAccelAt(T);  // once for both bounds
      if (p_.end_match_h_mps2 > 0.0 && (a1 - at).head<2>().norm() > p_.end_match_h_mps2) return false;
      if (gate && at.head<2>().norm() > p_.strike_target_accel_max_mps2) return false;
    }
    a_out = a0;
    goal_ = pt - below;
    return true;
  };
  Vec3 a;
  if (terminal_ && terminal(t_s, pc, vc, po - below, vo, a)) return a;
  // A strike counts its own T down first, then the search runs from min_s.
  if (strike_T_ > 0.0 && tryT(std::max(strike_T_ - dt, 0.5 * p_.final_s), false, a)) {
    strike_T_ = std::max(strike_T_ - dt, 0.5 * p_.final_s);
    mode_ = AmbushMode::kStrike;
    if (p_.terminal_s > 0.0 && strike_T_ <= p_.terminal_s) {
      terminal_ = true;
      terminal_t0_s_ = t_s;
    }
    return a;
  }
  const double horizon = match_.found ? p_.horizon_s : p_.horizon_free_s;
  const int n = static_cast<int>(std::floor((horizon - p_.min_s) / p_.step_s + 1e-9));
  for (int k = 0; k <= n; ++k) {
    const double T = p_.min_s + k * p_.step_s;
    if (tryT(T, true, a)) {
      if (strike_T_ == 0.0) ++strikes_;
      strike_T_ = T;
      mode_ = AmbushMode::kStrike;
      return a;
    }
  }
  // No strike fits: loiter under the recent track's centre.
  strike_T_ = 0.0;
  mode_ = AmbushMode::kLoiter;
  goal_ = centre - Vec3(0.0, 0.0, p_.depth_m);
  const Vec3 e = goal_ - pc;
  const double ne = e.norm();
  const Vec3 v_des = e / std::max(ne, 1e-9) * std::min(ne, p_.loiter_speed_mps) * std::min(1.0, ne);
  return p_.loiter_gain_per_s * (v_des - vc);
}

}  // namespace rmpcatch::planner
