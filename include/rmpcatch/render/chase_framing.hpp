#pragma once
// The third-person chase view: a MuJoCo free camera, the projection it renders
// with, and ChaseFraming, which places it so that carrier and target stay in the
// middle of the frame. Geometry only: nothing here renders.
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "rmpcatch/common/types.hpp"
#include "rmpcatch/common/camera_model.hpp"

namespace rmpcatch::render {

/// A MuJoCo free camera (mjCAMERA_FREE) as mjv_updateCamera 2.2.2 reads it: the
/// eye sits at lookat - distance x forward, forward = (cos e cos a, cos e sin a, sin e),
/// up = (-sin e cos a, -sin e sin a, cos e), right = (sin a, -cos a, 0).
struct FreeCamera {
  Vec3 lookat_world = Vec3::Zero();
  double distance_m = 5.0;
  double azimuth_deg = 0.0;
  double elevation_deg = 0.0;
  /// ChaseFraming's state: the carrier–target midpoint this frame aimed at (its
  /// change to the next frame feeds the lookat filter forward: no lag on a
  /// steadily moving pair). Not part of the view.
  Vec3 midpoint_world = Vec3::Zero();

  Vec3 forwardWorld() const;
  Vec3 upWorld() const;
  Vec3 rightWorld() const;
  Vec3 eyeWorld() const { return lookat_world - distance_m * forwardWorld(); }
  mjvCamera toMjv() const;
};

/// What a free camera shows in a width x height frame: MuJoCo's frustum has the
/// model's vertical field of view (m->vis.global.fovy) and the frame's aspect, so
/// it is the pinhole f = (H/2) / tan(fovy/2) with square pixels, the same camera
/// model the detectors use.
class FreeCameraProjection {
 public:
  FreeCameraProjection(int width_px, int height_px, double fovy_deg);

  /// Camera frame in the perception convention (x right, y down, z = depth
  /// along forward), so that the CameraModel's (u, v) are image right and down.
  Vec3 cameraFromWorld(const FreeCamera& camera, const Vec3& p_world) const;
  /// Pixel (col, row) from the top-left of the frame, integer = pixel centre;
  /// only meaningful in front of the camera (depth > 0).
  Eigen::Vector2d pixel(const FreeCamera& camera, const Vec3& p_world) const;
  /// Normalised device coordinates, x right and y up, ±1 at the frame's edges.
  /// Behind the eye both are +infinity (never inside any box).
  Eigen::Vector2d ndc(const FreeCamera& camera, const Vec3& p_world) const;
  /// The largest |x_ndc| and |y_ndc| any point of a sphere of `radius_m` about
  /// p_world reaches (exact: the tangent planes through the eye); +infinity when
  /// the sphere is not wholly in front of the eye.
  Eigen::Vector2d ndcReach(const FreeCamera& camera, const Vec3& p_world, double radius_m) const;

  const CameraModel& model() const { return model_; }
  /// tan of the half field of view, horizontal and vertical (ndc = ±1).
  double tanHalfX() const { return tan_half_x_; }
  double tanHalfY() const { return tan_half_y_; }

 private:
  CameraModel model_;
  double tan_half_x_, tan_half_y_;
};

struct ChaseFramingParams {
  /// VideoParams::chase_distance_m: the distance the camera keeps while the pair is
  /// small on screen at it; it comes closer as the pair closes (min_fill).
  double min_distance_m = 5.0;
  /// The camera comes closer than min_distance_m until carrier and target together
  /// (their drawn geoms when the caller gives them, DrawnPair, else both spheres;
  /// their extent along the frame's up) fill this fraction of the frame's height;
  /// the box_ndc bound still wins. 0 = never closer than min_distance_m.
  double min_fill = 0.65;
  /// Closest the camera ever comes (eye to lookat).
  double closest_distance_m = 1.0;
  double azimuth_deg = 225.0;    ///< VideoParams::chase_azimuth_deg: the viewing direction
  double elevation_deg = -10.0;  ///< VideoParams::chase_elevation_deg (adapted for steep pairs)
  /// Hard bound: every point of both bodies has |x_ndc|, |y_ndc| <= box_ndc
  /// (0.8 = the middle 80 % of the frame, 10 % margins on each side).
  double box_ndc = 0.8;
  /// The smoothed camera aims at this smaller box, so that following a growing
  /// separation rarely reaches the hard bound (where the distance is clamped, not smoothed).
  double aim_box_ndc = 0.72;
  /// Bounding sphere of either body about its origin: the carrier's net rim
  /// (0.326 m at 0.12 m above the origin) reaches 0.348 m; the target 0.2 m.
  double body_radius_m = 0.35;
  double time_constant_s = 0.3;  ///< first-order filter of lookat, distance and elevation
  /// The distance's filter while it shrinks (the pair closing): faster, so the
  /// camera keeps up with a closing pair; growth stays on time_constant_s (and the box bound).
  double closing_time_constant_s = 0.1;
  /// A steep carrier→target line is seen at least this far off the viewing
  /// direction (elevation is brought towards the horizon), so the pair is seen
  /// from the side, not one body behind the other.
  double min_side_angle_deg = 45.0;
};

/// What is drawn of carrier and target: the corners of every visual geom's
/// bounding box (world frame), from the render model's kinematics (drawnPoints).
/// Empty: the bodies are the spheres of body_radius_m about their origins.
struct DrawnPair {
  std::vector<Vec3> carrier_world, target_world;
  bool empty() const { return carrier_world.empty() || target_world.empty(); }
};

/// The 8 corners of the bounding box, in its own frame, of every geom of
/// `group` whose body is `body_id` or one of its descendants, in world
/// coordinates from d's geom_xpos/geom_xmat (after mj_kinematics). Boxes,
/// spheres, capsules, cylinders and ellipsoids exactly; other types by their
/// bounding sphere (geom_rbound) as a cube.
std::vector<Vec3> drawnPoints(const mjModel* m, const mjData* d, int body_id, int group);

/// Places the chase camera for carrier and target positions, frame by frame:
/// looks at their midpoint from the configured direction, smoothed by a first-order
/// filter fed forward with the midpoint's motion (no lag at a steady velocity), and never closer than the distance that keeps both bodies (spheres of
/// body_radius_m) inside the box_ndc box from the camera's actual lookat. A value type:
/// the previous camera goes in, the next comes out.
class ChaseFraming {
 public:
  ChaseFraming(const ChaseFramingParams& params, const FreeCameraProjection& projection);

  /// The camera for this frame; `previous` is the last frame's camera (none on
  /// the first frame, which is then framed without smoothing), dt_s the time since it.
  FreeCamera at(const Vec3& carrier_world, const Vec3& target_world, const std::optional<FreeCamera>& previous,
                double dt_s) const;
  /// The same framing measured on what is drawn: the box bound and the fill
  /// use the drawn points (exact for them) instead of spheres; `drawn` empty
  /// is the sphere framing above.
  FreeCamera at(const Vec3& carrier_world, const Vec3& target_world, const DrawnPair& drawn,
                const std::optional<FreeCamera>& previous, double dt_s) const;

  /// Smallest distance at which, from camera's lookat and direction, both bodies
  /// lie inside the box_ndc box (closed form, per body and frame edge).
  double requiredDistance(const FreeCamera& camera, const Vec3& carrier_world, const Vec3& target_world,
                          double box_ndc) const;
  /// The same for points (every drawn point inside the box; exact).
  double requiredDistance(const FreeCamera& camera, const DrawnPair& drawn, double box_ndc) const;
  /// Distance at which, from camera's lookat and direction, the pair fills
  /// `fill` of the frame's height (their extent along up, spheres included).
  double fillDistance(const FreeCamera& camera, const Vec3& carrier_world, const Vec3& target_world,
                      double fill) const;
  /// The same for the drawn points (their extent along up at the lookat's depth).
  double fillDistance(const FreeCamera& camera, const DrawnPair& drawn, double fill) const;
  /// The elevation the filter moves towards for this pair (configured, or closer
  /// to the horizon when the pair is steep).
  double goalElevationDeg(const Vec3& carrier_world, const Vec3& target_world) const;

  const ChaseFramingParams& params() const { return p_; }
  const FreeCameraProjection& projection() const { return projection_; }

 private:
  ChaseFramingParams p_;
  FreeCameraProjection projection_;
};

}  // namespace rmpcatch::render
