#pragma once
// Kinematic target paths (thesis §4.1, SPEC "The experiments"): stationary,
// linear, random walk and scripted waypoints; and two evasive paths (ours,
// issue 9): zigzag (legs at ±zigzag_angle about a drawn mean heading, turning
// whenever the lateral offset reaches ±zigzag_amplitude) and turn (linear,
// then one sudden turn of turn_angle, side drawn, at turn_after_s). With
// max_accel_mps2 > 0 the target follows its path's velocity at bounded
// acceleration instead of jumping with it. Each path is seeded and advanced
// with the physics step; linear and random paths reflect off a floor kept above
// the terrain. Recorded (issue 23): a recorded real flight (RecordedTrack),
// placed by a rigid transform; it ends when the recording does. Evader: not a
// path (the scene flies sim::Evader); the TargetPath holds still after drawing
// the heading the evader cruises along.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "rmpcatch/common/rng.hpp"
#include "rmpcatch/common/types.hpp"
#include "rmpcatch/sim/recorded_track.hpp"

namespace rmpcatch::sim {

struct ScriptedWaypoint {
  Vec3 p_world = Vec3::Zero();
  double speed_mps = 2.0;  ///< speed on the leg that ends at this waypoint
};

/// The path kinds, parsed once from their names (target.path) at the edge.
/// kEvader: the target is sim::Evader (evader.hpp), flown by the TargetScene,
/// which reacts to the carrier; its TargetPath only draws the start heading.
enum class PathKind { kStationary, kLinear, kRandom, kScripted, kZigzag, kTurn, kRecorded, kEvader };
/// "stationary", "linear", ...: the names of target.path, in PathKind's order.
const std::vector<std::string>& pathKindNames();
const char* pathKindName(PathKind kind);
/// The kind of a name of pathKindNames(); std::invalid_argument for any other.
PathKind parsePathKind(const std::string& name);

struct TargetPathParams {
  PathKind kind = PathKind::kStationary;
  double speed_mps = 2.0;
  /// Direction: azimuth phi (from +x, counter-clockwise) and polar angle theta
  /// (from +z): theta < 90° climbs, > 90° descends. Drawn uniformly per flight.
  double phi_min_rad = 0.0, phi_max_rad = 2.0 * M_PI;
  double theta_min_rad = M_PI / 3.0, theta_max_rad = 2.0 * M_PI / 3.0;
  /// Random walk: every `random_step_s`, phi += U[-dphi, dphi], theta += U[-dtheta, dtheta].
  double random_step_s = 0.01;
  double random_dphi_rad = 1.5 * M_PI / 180.0;
  double random_dtheta_rad = 1.0 * M_PI / 180.0;
  /// Linear/random paths keep at least this clearance above the terrain by
  /// reflecting theta (theta -> pi - theta) when they reach it going down.
  double floor_clearance_m = 8.0;
  /// Zigzag: legs at ±angle from the mean heading, lateral offset within ±amplitude.
  double zigzag_amplitude_m = 3.0;
  double zigzag_angle_rad = M_PI / 4.0;
  /// Turn: after this long the heading turns by turn_angle (left or right, drawn).
  double turn_after_s = 4.0;
  double turn_angle_rad = M_PI / 2.0;
  /// Scripted: legs from the start through each waypoint; holds at the last.
  std::vector<ScriptedWaypoint> waypoints;
  /// Largest acceleration of the moving kinds (linear, random, zigzag, turn),
  /// m/s²: the target's velocity follows the path's velocity changing by at
  /// most this per second (a real multicopter's bound). 0 = unbounded: the
  /// velocity jumps with the path (the thesis's kinematic target). Scripted
  /// paths go through their waypoints exactly and ignore it.
  double max_accel_mps2 = 0.0;
  /// Recorded: the fitted recording (shared, read-only). The curve's point at
  /// recording time startTime() + recorded_time_offset_s is placed on the start;
  /// the flight's time t plays recording time startTime() + offset + scale t;
  /// the displacement from the placed point is turned by recorded_yaw_rad about
  /// the vertical (z is kept relative: translation only). The attitude, when
  /// recorded, is turned by the same yaw. Ignores max_accel_mps2 and the floor.
  std::shared_ptr<const RecordedTrack> recorded;
  double recorded_yaw_rad = 0.0;
  double recorded_time_offset_s = 0.0;
  double recorded_time_scale = 1.0;  ///< > 0; 2 = plays twice as fast
};

class TargetPath {
 public:
  using HeightFn = std::function<double(double, double)>;
  /// `terrain_height` gives the ground height below (x, y); null = flat at 0.
  TargetPath(const TargetPathParams& params, const Vec3& start_world, std::uint64_t seed,
             HeightFn terrain_height = nullptr);

  const Vec3& position() const { return p_; }
  /// The target's velocity: the path's velocity, or with max_accel_mps2 > 0
  /// its bounded-acceleration follower.
  const Vec3& velocity() const { return v_; }
  /// The velocity the path asks for (= velocity() when unbounded).
  const Vec3& pathVelocity() const { return bounded() ? v_path_ : v_; }
  double phi() const { return phi_; }
  double theta() const { return theta_; }
  /// Advances the path by dt (any step; the random walk ticks at its own rate).
  void advance(double dt_s);
  /// Recorded: the recording has ended (the target stays at its last point). Other kinds: never.
  bool ended() const { return ended_; }
  /// Recorded with attitudes: the target body's attitude in the world; else upright (identity).
  bool hasAttitude() const { return has_attitude_; }
  Quat attitude() const;

 private:
  bool bounded() const { return bounded_; }
  void initRecorded();
  void advanceRecorded(double dt_s);
  void advanceScripted(double dt_s);
  void walk(double dt_s);    // random: the heading's random walk
  void zigzag(double dt_s);  // zigzag: reverses the leg at ±amplitude
  void turn(double dt_s);    // turn: the one turn at turn_after_s
  void updateVelocity();
  void reflectOffFloor();
  /// Bounded acceleration: moves v_ towards v_path_ by at most max_accel dt.
  void followPathVelocity(double dt_s);
  TargetPathParams p_params_;
  bool bounded_;  // max_accel_mps2 > 0 on a kind it applies to
  HeightFn height_;
  Rng rng_;
  Vec3 p_;
  Vec3 start_;  // zigzag (bounded): the mean line passes through it
  Vec3 v_ = Vec3::Zero();
  Vec3 v_path_ = Vec3::Zero();  // bounded acceleration: the path's velocity
  double phi_ = 0.0;
  double theta_ = M_PI / 2.0;
  double walk_clock_s_ = 0.0;
  std::size_t leg_ = 0;
  double heading_offset_rad_ = 0.0;  // zigzag: ±angle about phi
  double lateral_m_ = 0.0;           // zigzag (unbounded): offset from the mean line
  double clock_s_ = 0.0;             // turn: time since the start
  double turn_sign_ = 1.0;
  bool turned_ = false;
  // Recorded: the placement and the clock.
  bool ended_ = false;
  bool has_attitude_ = false;
  double rec_clock_s_ = 0.0;
  double rec_t0_ = 0.0;  // recording time placed on the start
  Vec3 rec_p0_ = Vec3::Zero();
  Quat rec_yaw_ = Quat::Identity();
};

/// Start position relative to a carrier at `carrier_p` with yaw `carrier_yaw`:
/// distance d, image radius e (px, zero tilt) in direction `angle_rad` on the
/// image: the target is above the carrier at height h = d / sqrt(1 + (e/f)^2)
/// (CameraModel's backProjectPolar).
Vec3 relativeStart(const Vec3& carrier_p, double carrier_yaw_rad, double distance_m, double pixel_error_px,
                   double angle_rad, const CameraIntrinsics& camera);

}  // namespace rmpcatch::sim
