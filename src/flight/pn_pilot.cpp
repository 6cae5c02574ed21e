// Proportional navigation baseline (registry name "pn"), one file: its
// settings, their loader, its modes, the pilot and its registry entry. On the
// same target estimate as the interceptor (PilotInput::target,
// constant-velocity prediction), aimed at a point standoff_m below the target
// (at the target itself once horizontally within catch_radius_m when
// catching), a = N V_c (Ω × r̂) + k (V_wanted − V_c) r̂ with the line of sight r
// from the carrier to the aim point, Ω = (r × ṙ)/|r|², V_c = −ṙ·r̂; clamped into
// the airframe envelope, integrated into a 2 s trajectory with the aim point
// moving on at the estimated velocity.
#include <any>
#include <cmath>

#include "rmpcatch/flight/interceptor_pilot.hpp"
#include "rmpcatch/flight/point_mass.hpp"
#include "rmpcatch/planner/planner.hpp"

namespace rmpcatch::flight {

namespace {

/// Its settings: the section pilot.pn.
struct PnSettings {
  double navigation_constant = 3.0;  ///< N of a = N V_c (Ω × r̂)
  double standoff_m = 4.0;           ///< aim this far below the target ...
  double catch_radius_m = 0.5;       ///< ... until horizontally this close (catching): then at the target
  double closing_speed_mps = 3.0;    ///< wanted closing speed along the line of sight
  double closing_gain_per_s = 2.0;   ///< acceleration per m/s of closing-speed error
};

std::any loadPnSettings(const PilotSection& s) {
  PnSettings p;
  p.navigation_constant = s.number("navigation_constant", p.navigation_constant, Range::closed(0.0, 10.0));
  p.standoff_m = s.number("standoff_m", p.standoff_m, Range::closed(0.0, 100.0));
  p.catch_radius_m = s.number("catch_radius_m", p.catch_radius_m, Range::closed(0.0, 10.0));
  p.closing_speed_mps = s.number("closing_speed_mps", p.closing_speed_mps, Range::openClosed(0.0, 30.0));
  p.closing_gain_per_s = s.number("closing_gain_per_s", p.closing_gain_per_s, Range::openClosed(0.0, 50.0));
  return p;
}

/// Its modes (Pilot::modeNames), by index, as at the first point of the last
/// plan: no valid track (braking), aiming below the target, aiming at it.
enum Mode { kNoTarget, kStandoff, kTerminal };

class PnPilot : public Pilot {
 public:
  explicit PnPilot(const FlightParams& params)
      : p_(pilotSettings<PnSettings>(params, "pn")), catching_(params.catch_enabled) {}
  std::string kind() const override { return "pn"; }
  bool usesCamera() const override { return true; }
  std::vector<std::string> modeNames() const override { return {"no_target", "standoff", "terminal"}; }
  int mode() const override { return mode_; }

  void reset(const PilotSetup& setup) override {
    envelope_ = setup.envelope;
    track_ = planner::TargetPrediction{};
    mode_ = kNoTarget;
  }

  void onEnvelopeChange(const AccelerationEnvelope& envelope) override { envelope_ = envelope; }

  bool plan(const PilotInput& in, Trajectory& out) override {
    const CarrierState& s = *in.carrier;
    track_ = predictionOf(in.target, 0.0);
    mode_ = !track_.valid ? kNoTarget : close(s.p_world, track_.positionAt(in.t_s)) ? kTerminal : kStandoff;
    rolloutPointMass(in.t_s, s.p_world, s.v_world, planner::yawOf(s.q_world_body), kPoints, kDt,
                     [this](double t, const Vec3& p, const Vec3& v) {
                       Vec3 a = -2.0 * v;  // no track: brake to rest
                       if (track_.valid) a = acceleration(p, v, track_.positionAt(t), track_.velocityAt(t));
                       return envelope_.clamp(a);
                     },
                     out);
    return true;
  }

 private:
  bool close(const Vec3& p, const Vec3& target) const {
    return catching_ && (target - p).head<2>().norm() < p_.catch_radius_m;
  }

  Vec3 acceleration(const Vec3& p, const Vec3& v, const Vec3& target, const Vec3& target_v) const {
    const Vec3 aim = target - Vec3(0, 0, close(p, target) ? 0.0 : p_.standoff_m);
    const Vec3 r = aim - p, r_dot = target_v - v;
    const double range = r.norm();
    if (range < 1e-6) return Vec3::Zero();
    const Vec3 los = r / range;
    const Vec3 omega = r.cross(r_dot) / (range * range);
    const double v_c = -r_dot.dot(los);
    // Wanted closing speed falls to zero at the aim point (a stop below the target).
    const double v_want = std::min(p_.closing_speed_mps, range * p_.closing_gain_per_s * 0.5);
    return p_.navigation_constant * v_c * omega.cross(los) + p_.closing_gain_per_s * (v_want - v_c) * los;
  }

  PnSettings p_;
  bool catching_;
  AccelerationEnvelope envelope_;
  planner::TargetPrediction track_;
  Mode mode_ = kNoTarget;
  static constexpr int kPoints = 200;
  static constexpr double kDt = 0.01;
};

}  // namespace

PilotEntry pnPilot() {
  return {"pn", [](const FlightParams& params) { return std::make_unique<PnPilot>(params); }, loadPnSettings};
}

}  // namespace rmpcatch::flight
