// The ambush pilot (registry name "ambush"; docs/PILOTS.md, docs/PLANNER.md
// "The ambush pilot"), one file: its settings, their loader, its modes, the
// pilot and its registry entry. The ambush law (planner/ambush.hpp) on the
// flight's target estimate: loiter under the recent track, strike with the
// minimum-energy cubic's initial acceleration. Its acceleration set point is
// clamped into the airframe's envelope and held for kSetpointHorizon_s from
// the carrier's state (as a Python pilot's set point is). With chase_below_mps
// > 0 a target whose recent track is slower than that and that has no
// remembered lap is chased by the interceptor (its own planner, reset when
// the chase begins), which catches slow targets by following them.
#include <any>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "rmpcatch/flight/interceptor_pilot.hpp"
#include "rmpcatch/flight/point_mass.hpp"
#include "rmpcatch/planner/ambush.hpp"
#include "rmpcatch/planner/planner.hpp"

namespace rmpcatch::flight {

namespace {

/// Its settings: the section pilot.ambush.
struct AmbushSettings {
  planner::AmbushParams law;
  double chase_below_mps = 0.0;  ///< chase (interceptor) a target slower than this without a lap (0: never)
  bool truth = false;  ///< prediction: truth (a diagnostic: the target's true future, not the estimate's)
};

std::any loadAmbushSettings(const PilotSection& s) {
  AmbushSettings p;
  for (const planner::AmbushField& f : planner::ambushFields()) p.law.*f.member = s.number(f.key, p.law.*f.member, f.range);
  p.chase_below_mps = s.number("chase_below_mps", p.chase_below_mps, Range::closed(0.0, 30.0));
  const std::string prediction = s.text("prediction", "estimate");
  if (prediction != "estimate" && prediction != "truth") s.fail("prediction", "must be estimate or truth");
  p.truth = prediction == "truth";
  if (p.law.horizon_s < p.law.min_s) s.fail("horizon_s", "must be in [min_s, 10]");
  if (p.law.horizon_free_s < p.law.min_s) s.fail("horizon_free_s", "must be in [min_s, 10]");
  return p;
}

/// Its modes (Pilot::modeNames), by index.
enum Mode { kNoTarget, kLoiter, kStrike, kChase, kTerminal };

class AmbushPilot : public Pilot {
 public:
  explicit AmbushPilot(const FlightParams& params)
      : s_(pilotSettings<AmbushSettings>(params, "ambush")), law_(s_.law) {
    if (s_.chase_below_mps > 0.0) chase_ = std::make_unique<InterceptorPilot>(params);
  }
  std::string kind() const override { return "ambush"; }
  bool usesCamera() const override { return true; }
  std::vector<std::string> modeNames() const override { return {"no_target", "loiter", "strike", "chase", "terminal"}; }
  int mode() const override { return mode_; }
  bool readsTargetFuture() const override { return s_.truth; }

  void reset(const PilotSetup& setup) override {
    setup_ = setup;
    envelope_ = setup.envelope;
    law_.reset();
    law_.setTruth(s_.truth ? setup.target_future : nullptr);
    mode_ = kNoTarget;
    a_cmd_.setZero();
    est_valid_ = false;
  }

  void onEnvelopeChange(const AccelerationEnvelope& envelope) override {
    envelope_ = envelope;
    setup_.envelope = envelope;
    if (chase_ && mode_ == kChase) chase_->onEnvelopeChange(envelope);
  }

  bool plan(const PilotInput& in, Trajectory& out) override {
    const CarrierState& s = *in.carrier;
    const estimation::TargetTrack* tr = in.target;
    const bool valid = tr && tr->valid();
    est_valid_ = valid;
    if (valid) est_p_ = tr->p_world, est_v_ = tr->v_world;
    const Vec3 zero = Vec3::Zero();
    const Vec3 a = law_.command(in.t_s, s.p_world, s.v_world, valid, valid ? tr->p_world : zero,
                                valid ? tr->v_world : zero, valid ? tr->a_world : zero, setup_.capture_height_m);
    const bool chase = chase_ && valid && !law_.replaying() && law_.recentSpeed() < s_.chase_below_mps;
    if (chase) {
      if (mode_ != kChase) chase_->reset(setup_);  // a fresh chase: its own state from now
      mode_ = kChase;
      return chase_->plan(in, out);
    }
    switch (law_.mode()) {
      case planner::AmbushMode::kStrike: mode_ = kStrike; break;
      case planner::AmbushMode::kLoiter: mode_ = kLoiter; break;
      case planner::AmbushMode::kTerminal: mode_ = kTerminal; break;
      case planner::AmbushMode::kNoTarget: mode_ = kNoTarget; break;
    }
    a_cmd_ = envelope_.clamp(a);
    const int n = static_cast<int>(std::lround(kSetpointHorizon_s / kDt)) + 1;
    const Vec3 a_cmd = a_cmd_;
    rolloutPointMass(in.t_s, s.p_world, s.v_world, planner::yawOf(s.q_world_body), n, kDt,
                     [&a_cmd](double, const Vec3&, const Vec3&) { return a_cmd; }, out);
    return true;
  }

  std::vector<std::string> logColumns() const override {
    return {"ambush_goal_x_m", "ambush_goal_y_m", "ambush_goal_z_m", "ambush_strike_T_s", "ambush_replaying",
            "ambush_recent_speed_mps", "ambush_ax_mps2", "ambush_ay_mps2", "ambush_az_mps2",
            "ambush_est_x_m", "ambush_est_y_m", "ambush_est_z_m", "ambush_est_vx_mps", "ambush_est_vy_mps",
            "ambush_est_vz_mps"};
  }
  void logValues(std::vector<double>& out) const override {
    const Vec3& g = law_.goal();
    out.insert(out.end(), {g.x(), g.y(), g.z(), law_.strikeTime(), law_.replaying() ? 1.0 : 0.0,
                           law_.recentSpeed(), a_cmd_.x(), a_cmd_.y(), a_cmd_.z()});
    // The estimate the last call flew on (NaN without a valid one).
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (int i = 0; i < 3; ++i) out.push_back(est_valid_ ? est_p_(i) : nan);
    for (int i = 0; i < 3; ++i) out.push_back(est_valid_ ? est_v_(i) : nan);
  }

 private:
  AmbushSettings s_;
  planner::AmbushLaw law_;
  std::unique_ptr<InterceptorPilot> chase_;
  PilotSetup setup_;
  AccelerationEnvelope envelope_;
  Mode mode_ = kNoTarget;
  Vec3 a_cmd_ = Vec3::Zero();
  bool est_valid_ = false;
  Vec3 est_p_ = Vec3::Zero(), est_v_ = Vec3::Zero();
  static constexpr double kDt = 0.01;
};

}  // namespace

PilotEntry ambushPilot() {
  return {"ambush", [](const FlightParams& params) { return std::make_unique<AmbushPilot>(params); },
          loadAmbushSettings};
}

}  // namespace rmpcatch::flight
