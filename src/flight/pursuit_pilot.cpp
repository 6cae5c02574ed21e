// The worked example of docs/PILOTS.md (registry name "pursuit"), one file:
// its settings, their loader, its modes, the pilot and its registry entry.
// Plain pursuit of the point `standoff_m` below the detected target, as a
// damped spring on the position and the velocity relative to the target (its
// velocity from successive detections, low-passed), with a bounded
// acceleration, integrated into a 2 s trajectory with the target moving on at
// that velocity. When catching, it climbs into the target once horizontally
// within catch_radius_m. No terrain, no field-of-view logic: a baseline.
#include <any>
#include <limits>

#include "rmpcatch/common/camera_model.hpp"
#include "rmpcatch/flight/pilot.hpp"
#include "rmpcatch/flight/point_mass.hpp"
#include "rmpcatch/planner/planner.hpp"

namespace rmpcatch::flight {

namespace {

/// Its settings: the section pilot.pursuit.
struct PursuitSettings {
  double standoff_m = 5.0;       ///< follow this far below the target
  double catch_radius_m = 0.5;   ///< catching: horizontally this close, climb into the target
  double gain_per_s2 = 1.5;      ///< acceleration per metre of position error
  double damping_per_s = 2.5;    ///< acceleration per m/s of velocity relative to the target
  double max_accel_mps2 = 6.0;   ///< bound on the commanded acceleration
  double velocity_filter = 0.2;  ///< weight of a new target velocity sample (first-order filter)
};

std::any loadPursuitSettings(const PilotSection& s) {
  PursuitSettings p;
  p.standoff_m = s.number("standoff_m", p.standoff_m, Range::closed(0.0, 100.0));
  p.catch_radius_m = s.number("catch_radius_m", p.catch_radius_m, Range::closed(0.0, 10.0));
  p.gain_per_s2 = s.number("gain_per_s2", p.gain_per_s2, Range::above(0.0));
  p.damping_per_s = s.number("damping_per_s", p.damping_per_s, Range::atLeast(0.0));
  p.max_accel_mps2 = s.number("max_accel_mps2", p.max_accel_mps2, Range::above(0.0));
  p.velocity_filter = s.number("velocity_filter", p.velocity_filter, Range::openClosed(0.0, 1.0));
  return p;
}

/// Its modes (Pilot::modeNames), by index.
enum Mode { kNoTarget, kStandoff, kClimb };

class PursuitPilot : public Pilot {
 public:
  explicit PursuitPilot(const FlightParams& params)
      : p_(pilotSettings<PursuitSettings>(params, "pursuit")), catching_(params.catch_enabled) {}
  std::string kind() const override { return "pursuit"; }
  bool usesCamera() const override { return true; }
  std::vector<std::string> modeNames() const override { return {"no_target", "standoff", "climb"}; }
  int mode() const override { return mode_; }

  void reset(const PilotSetup& setup) override {
    camera_ = setup.camera;
    have_target_ = false;
    target_v_.setZero();
    goal_world_ = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
    mode_ = kNoTarget;
  }

  bool plan(const PilotInput& in, Trajectory& out) override {
    // Without a new valid detection keep flying the last plan (it ends at rest).
    if (!in.detection || !in.detection->valid || !(in.detection->d_m > 0.0)) return false;
    const Detection& det = *in.detection;
    const CarrierState& s = *in.carrier;
    // The target in the world: the detection's ray in the real, tilted camera.
    const Vec3 target = s.p_world + (s.q_world_body * in.camera_mount).normalized() *
                                        backProjectPinhole(camera_, Eigen::Vector2d(det.u_px, det.v_px), det.d_m);
    if (have_target_ && det.t_s > target_t_s_) {
      const Vec3 v_sample = (target - target_p_) / (det.t_s - target_t_s_);
      target_v_ += p_.velocity_filter * (v_sample - target_v_);
    }
    have_target_ = true;
    target_t_s_ = det.t_s;
    target_p_ = target;
    const bool below = (target - s.p_world).head<2>().norm() < p_.catch_radius_m;
    mode_ = catching_ && below ? kClimb : kStandoff;
    goal_world_ = target - Vec3(0, 0, mode_ == kClimb ? 0.0 : p_.standoff_m);
    // Semi-implicit Euler of the point mass towards the goal, which moves on at
    // the target's estimated velocity; |a| bounded by max_accel_mps2.
    Vec3 goal = goal_world_;
    rolloutPointMass(in.t_s, s.p_world, s.v_world, planner::yawOf(s.q_world_body), kPoints, kDt,
                     [this, &goal](double, const Vec3& p, const Vec3& v) {
                       Vec3 a = p_.gain_per_s2 * (goal - p) + p_.damping_per_s * (target_v_ - v);
                       if (a.norm() > p_.max_accel_mps2) a *= p_.max_accel_mps2 / a.norm();
                       goal += kDt * target_v_;
                       return a;
                     },
                     out);
    return true;
  }

  std::vector<std::string> logColumns() const override {
    return {"goal_x_m", "goal_y_m", "goal_z_m", "target_vx_mps", "target_vy_mps", "target_vz_mps"};
  }
  void logValues(std::vector<double>& out) const override {
    out.insert(out.end(), {goal_world_.x(), goal_world_.y(), goal_world_.z()});
    out.insert(out.end(), {target_v_.x(), target_v_.y(), target_v_.z()});
  }

 private:
  PursuitSettings p_;
  bool catching_;
  CameraIntrinsics camera_;
  bool have_target_ = false;
  double target_t_s_ = 0.0;
  Vec3 target_p_ = Vec3::Zero(), target_v_ = Vec3::Zero(), goal_world_ = Vec3::Zero();
  Mode mode_ = kNoTarget;
  static constexpr int kPoints = 200;  // 2 s at 0.01 s, like the RMP planner
  static constexpr double kDt = 0.01;
};

}  // namespace

PilotEntry pursuitPilot() {
  return {"pursuit", [](const FlightParams& params) { return std::make_unique<PursuitPilot>(params); },
          loadPursuitSettings};
}

}  // namespace rmpcatch::flight
