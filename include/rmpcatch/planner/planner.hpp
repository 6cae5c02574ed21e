#pragma once
// The RMP planner (thesis §3.6, Algorithm 1): from the carrier's state and a
// detection, pick the mode and integrate the RMP acceleration into a 2 s
// trajectory. No MuJoCo, no I/O, no heap allocation inside replan() once the
// output trajectory has the right size.
#include <Eigen/Core>

#include <functional>

#include "rmpcatch/common/types.hpp"
#include "rmpcatch/planner/mode_machine.hpp"
#include "rmpcatch/planner/params.hpp"
#include "rmpcatch/rmp/policies.hpp"
#include "rmpcatch/rmp/task_maps.hpp"

namespace rmpcatch::planner {

/// Terrain height z_gnd [m] straight below world point (x, y). Called once per
/// integration point; it must not allocate.
using TerrainHeightFn = std::function<double(double x_m, double y_m)>;

/// Yaw of a body attitude: the heading of the body x axis projected on the
/// horizontal plane, atan2(R10, R00) (0 when the x axis is vertical).
double yawOf(const Quat& q_world_body);

/// Algorithm 1 `transform`: the target in world frame from a detection in the
/// real, tilted camera (camera = body frame, looking along body +z; a body
/// point (xb, yb, zb) images at u = fx xb/zb, v = fy yb/zb). The ray
/// (u/fx, v/fy, 1) is scaled to length d and rotated into world.
Vec3 backProjectTarget(const CarrierState& state, const Detection& det, const CameraIntrinsics& cam);

/// SPEC's zero-roll/pitch projection (A.12) of a world point, for the mode
/// switches and the log. `in_front` is false when the target is not more than
/// `min_height_m` above the carrier (then uv is the clamped-depth projection).
Eigen::Vector2d projectZeroTilt(const Vec3& p_carrier_world, double yaw_rad,
                                const Vec3& p_target_world, const CameraIntrinsics& cam,
                                double min_height_m, bool* in_front);

/// The acceleration at one point and where it came from (world frame).
struct AccelerationBreakdown {
  Vec3 a_distance_world = Vec3::Zero();  ///< distance leaf pulled back (eq. 3.1), 0 if inactive
  Vec3 a_image_world = Vec3::Zero();     ///< image leaf pulled back
  Vec3 a_ground_world = Vec3::Zero();    ///< ground leaf pulled back
  Vec3 a_sum_world = Vec3::Zero();       ///< combined, after the accel limit
  double f_distance_mps2 = 0.0;          ///< task-space policy outputs
  Eigen::Vector2d f_image_pxps2 = Eigen::Vector2d::Zero();
  double f_ground_mps2 = 0.0;
  double d_m = 0.0;                       ///< distance to the target at this point
  Eigen::Vector2d uv_zero_tilt_px = Eigen::Vector2d::Zero();
  double d_ground_m = 0.0;
};

enum class PlanStatus {
  kPlanned,         ///< a new trajectory was written
  kNoDetection,     ///< no valid detection: the output trajectory is untouched
  kInvalidState,    ///< non-finite carrier state: the output is untouched, the mode kept
};

/// What one replanning did, for the log.
struct PlanReport {
  PlanStatus status = PlanStatus::kNoDetection;
  Mode mode = Mode::kFollow;           ///< mode used for this replanning
  Mode previous_mode = Mode::kFollow;
  bool target_known = false;
  Vec3 p_target_world = Vec3::Zero();  ///< back-projected target (if known)
  Eigen::Vector2d uv_real_px = Eigen::Vector2d::Zero();       ///< detection as given
  Eigen::Vector2d uv_zero_tilt_px = Eigen::Vector2d::Zero();  ///< A.12 projection
  bool target_in_front = false;
  double d_m = 0.0;
  double altitude_m = 0.0;  ///< carrier height above the terrain below it
  AccelerationBreakdown first;  ///< accelerations at the first trajectory point
  int nonfinite_guards = 0;  ///< points whose acceleration was non-finite and zeroed (expect 0)
};

namespace detail {
struct Horizon;  // the leaves of one mode, fixed over one horizon (planner.cpp)
}  // namespace detail

class Planner {
 public:
  explicit Planner(const PlannerParams& params, const CameraIntrinsics& camera = {});

  /// Terrain below the carrier; default flat ground at z = 0. A non-finite
  /// height means "no ground information": the ground leaf is inactive and the
  /// altitude counts as infinite.
  void setTerrain(TerrainHeightFn terrain);
  void setFlatGround(double z_ground_m);

  /// One replanning (the flight calls it at sim.planner_rate_hz). `state` is the
  /// carrier at time `t_s`; `det` the latest detection (u, v, d in the real
  /// camera; `valid` false or non-finite/non-positive d = missing). On
  /// kPlanned, `out` holds num_points points from t_s at dt_s, yaw held at the
  /// carrier's current yaw; its storage is reused. Missing detection: the mode
  /// machine still runs (the ground rule needs no target); in prevent ground
  /// crash at or below its exit altitude a ground-only trajectory is planned,
  /// otherwise `out` is untouched and the runner keeps flying the last one.
  PlanStatus replan(const CarrierState& state, const Detection& det, double t_s, Trajectory& out,
                    PlanReport* report = nullptr);

  /// The combined acceleration of mode `m` at carrier position/velocity
  /// (p, v) for a target held at p_target (`target_known` false: only the
  /// ground leaf) and terrain height z_ground below p. The single evaluation
  /// replan() integrates.
  Vec3 acceleration(Mode m, const Vec3& p_world, const Vec3& v_world, bool target_known,
                    const Vec3& p_target_world, double yaw_rad, double z_ground_m,
                    AccelerationBreakdown* detail = nullptr) const;

  Mode mode() const { return mode_; }
  void setMode(Mode m) { mode_ = m; }  ///< e.g. a scenario's initial mode
  const PlannerParams& params() const { return params_; }
  const CameraIntrinsics& camera() const { return camera_; }

 private:
  double terrainAt(double x, double y) const;
  template <class Sum>
  void integrate(const detail::Horizon& h, const CarrierState& state, double yaw, Trajectory& out,
                 PlanReport* report) const;

  PlannerParams params_;
  CameraIntrinsics camera_;
  TerrainHeightFn terrain_;
  double flat_ground_m_ = 0.0;
  Mode mode_ = Mode::kFollow;
};

}  // namespace rmpcatch::planner
