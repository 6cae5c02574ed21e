#include "rmpcatch/render/chase_framing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rmpcatch::render {

namespace {

constexpr double kDegToRad = M_PI / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();

CameraIntrinsics freeCameraIntrinsics(int width_px, int height_px, double fovy_deg) {
  if (!(fovy_deg > 0.0 && fovy_deg < 180.0)) {
    throw CameraError("chase camera: fovy must be in (0, 180) degrees, got " + std::to_string(fovy_deg));
  }
  const double f_px = 0.5 * height_px / std::tan(0.5 * fovy_deg * kDegToRad);
  return CameraIntrinsics{width_px, height_px, f_px, f_px};
}

// Largest |tan| of the angle off the optical axis that a sphere of radius r about
// (lateral, depth) reaches in that plane: the tangent through the eye.
double tanReach(double lateral, double depth, double r) {
  const double rho = std::hypot(lateral, depth);
  if (depth <= 0.0 || rho <= r) return kInf;
  const double angle = std::atan2(std::fabs(lateral), depth) + std::asin(r / rho);
  return angle < 0.5 * M_PI ? std::tan(angle) : kInf;
}

template <class T>
T lag(const T& from, const T& to, double gain) {
  return from + gain * (to - from);
}

}  // namespace

Vec3 FreeCamera::forwardWorld() const {
  const double a = azimuth_deg * kDegToRad, e = elevation_deg * kDegToRad;
  return Vec3(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
}

Vec3 FreeCamera::upWorld() const {
  const double a = azimuth_deg * kDegToRad, e = elevation_deg * kDegToRad;
  return Vec3(-std::sin(e) * std::cos(a), -std::sin(e) * std::sin(a), std::cos(e));
}

Vec3 FreeCamera::rightWorld() const {
  const double a = azimuth_deg * kDegToRad;
  return Vec3(std::sin(a), -std::cos(a), 0.0);
}

mjvCamera FreeCamera::toMjv() const {
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) cam.lookat[i] = lookat_world[i];
  cam.distance = distance_m;
  cam.azimuth = azimuth_deg;
  cam.elevation = elevation_deg;
  return cam;
}

FreeCameraProjection::FreeCameraProjection(int width_px, int height_px, double fovy_deg)
    : model_(freeCameraIntrinsics(width_px, height_px, fovy_deg)),
      tan_half_x_(0.5 * width_px / model_.f()),
      tan_half_y_(0.5 * height_px / model_.f()) {}

Vec3 FreeCameraProjection::cameraFromWorld(const FreeCamera& camera, const Vec3& p_world) const {
  // Stereo is off, so MuJoCo renders from the mean of its two eyes (mjv_averageCamera):
  // the ipd offsets along `right` cancel and the eye is eyeWorld().
  const Vec3 q = p_world - camera.eyeWorld();
  return Vec3(q.dot(camera.rightWorld()), -q.dot(camera.upWorld()), q.dot(camera.forwardWorld()));
}

Eigen::Vector2d FreeCameraProjection::pixel(const FreeCamera& camera, const Vec3& p_world) const {
  return model_.pixelFromUv(model_.project(cameraFromWorld(camera, p_world)));
}

Eigen::Vector2d FreeCameraProjection::ndc(const FreeCamera& camera, const Vec3& p_world) const {
  const Vec3 p_cam = cameraFromWorld(camera, p_world);
  if (p_cam.z() <= 0.0) return Eigen::Vector2d(kInf, kInf);
  return Eigen::Vector2d(p_cam.x() / (p_cam.z() * tan_half_x_), -p_cam.y() / (p_cam.z() * tan_half_y_));
}

Eigen::Vector2d FreeCameraProjection::ndcReach(const FreeCamera& camera, const Vec3& p_world,
                                               double radius_m) const {
  const Vec3 p_cam = cameraFromWorld(camera, p_world);
  return Eigen::Vector2d(tanReach(p_cam.x(), p_cam.z(), radius_m) / tan_half_x_,
                         tanReach(p_cam.y(), p_cam.z(), radius_m) / tan_half_y_);
}

ChaseFraming::ChaseFraming(const ChaseFramingParams& params, const FreeCameraProjection& projection)
    : p_(params), projection_(projection) {}

double ChaseFraming::requiredDistance(const FreeCamera& camera, const Vec3& carrier_world, const Vec3& target_world,
                                      double box_ndc) const {
  // A sphere (centre at lateral offset x, depth z) lies inside the frustum plane
  // x = k z through the eye iff its distance to that plane is at least r:
  // |x| + r sqrt(1 + k²) <= k z. Depth is q·forward + distance, so each body and
  // each frame edge gives a lower bound on the distance, linear in it.
  const Vec3 f = camera.forwardWorld(), up = camera.upWorld(), right = camera.rightWorld();
  const double kx = box_ndc * projection_.tanHalfX(), ky = box_ndc * projection_.tanHalfY();
  const double r = p_.body_radius_m;
  double need_m = 0.0;
  for (const Vec3& p : {carrier_world, target_world}) {
    const Vec3 q = p - camera.lookat_world;
    const double along = q.dot(f);
    need_m = std::max(need_m, (std::fabs(q.dot(right)) + r * std::sqrt(1.0 + kx * kx)) / kx - along);
    need_m = std::max(need_m, (std::fabs(q.dot(up)) + r * std::sqrt(1.0 + ky * ky)) / ky - along);
  }
  return need_m;
}

double ChaseFraming::fillDistance(const FreeCamera& camera, const Vec3& carrier_world, const Vec3& target_world,
                                  double fill) const {
  // Extent along up (both spheres) over the frame's height at the lookat's depth.
  const double extent_m = std::fabs((target_world - carrier_world).dot(camera.upWorld())) + 2.0 * p_.body_radius_m;
  return extent_m / (2.0 * fill * projection_.tanHalfY());
}

double ChaseFraming::requiredDistance(const FreeCamera& camera, const DrawnPair& drawn, double box_ndc) const {
  // A point (lateral x, depth z) is inside the frustum plane x = k z iff |x| <= k z,
  // and z = q·forward + distance: a lower bound on the distance per point and edge.
  const Vec3 f = camera.forwardWorld(), up = camera.upWorld(), right = camera.rightWorld();
  const double kx = box_ndc * projection_.tanHalfX(), ky = box_ndc * projection_.tanHalfY();
  double need_m = 0.0;
  for (const std::vector<Vec3>* body : {&drawn.carrier_world, &drawn.target_world}) {
    for (const Vec3& p : *body) {
      const Vec3 q = p - camera.lookat_world;
      const double along = q.dot(f);
      need_m = std::max(need_m, std::fabs(q.dot(right)) / kx - along);
      need_m = std::max(need_m, std::fabs(q.dot(up)) / ky - along);
    }
  }
  return need_m;
}

double ChaseFraming::fillDistance(const FreeCamera& camera, const DrawnPair& drawn, double fill) const {
  const Vec3 up = camera.upWorld();
  double top = -kInf, bottom = kInf;
  for (const std::vector<Vec3>* body : {&drawn.carrier_world, &drawn.target_world}) {
    for (const Vec3& p : *body) {
      const double h = p.dot(up);
      top = std::max(top, h);
      bottom = std::min(bottom, h);
    }
  }
  return (top - bottom) / (2.0 * fill * projection_.tanHalfY());
}

double ChaseFraming::goalElevationDeg(const Vec3& carrier_world, const Vec3& target_world) const {
  // A vertical pair is seen (90° - |elevation|) off the viewing direction, so
  // |elevation| <= 90° - min_side_angle keeps it seen from the side. The limit
  // fades out as the line flattens (steepness |dz| / |d|) and as the bodies meet
  // (the separation floor), where the line's direction means nothing.
  const Vec3 d = target_world - carrier_world;
  const double steepness = std::fabs(d.z()) / std::max(d.norm(), 2.0 * p_.body_radius_m);
  const double limit_deg = 90.0 - p_.min_side_angle_deg * steepness;
  return std::clamp(p_.elevation_deg, -limit_deg, limit_deg);
}

FreeCamera ChaseFraming::at(const Vec3& carrier_world, const Vec3& target_world,
                            const std::optional<FreeCamera>& previous, double dt_s) const {
  return at(carrier_world, target_world, DrawnPair{}, previous, dt_s);
}

FreeCamera ChaseFraming::at(const Vec3& carrier_world, const Vec3& target_world, const DrawnPair& drawn,
                            const std::optional<FreeCamera>& previous, double dt_s) const {
  const bool points = !drawn.empty();
  const auto required = [&](const FreeCamera& c, double box) {
    return points ? requiredDistance(c, drawn, box) : requiredDistance(c, carrier_world, target_world, box);
  };
  const Vec3 midpoint = 0.5 * (carrier_world + target_world);
  const double goal_elevation_deg = goalElevationDeg(carrier_world, target_world);
  // First-order lag over dt (exact for an input held over the step); the first
  // frame starts on its goal.
  const double gain = previous ? 1.0 - std::exp(-std::max(dt_s, 0.0) / p_.time_constant_s) : 1.0;
  FreeCamera cam;
  cam.azimuth_deg = p_.azimuth_deg;
  // The lookat moves with the midpoint (feed-forward), then lags towards it: a
  // pair moving steadily is looked at, not trailed by velocity x time constant.
  cam.midpoint_world = midpoint;
  cam.lookat_world =
      previous ? lag(Vec3(previous->lookat_world + (midpoint - previous->midpoint_world)), midpoint, gain) : midpoint;
  cam.elevation_deg = previous ? lag(previous->elevation_deg, goal_elevation_deg, gain) : goal_elevation_deg;
  // Preferred: min_distance_m, closer while the pair would look small from there
  // (closing in as they close); never nearer than the aim box allows.
  double near_m = p_.min_distance_m;
  if (p_.min_fill > 0.0) {
    near_m = std::min(near_m, points ? fillDistance(cam, drawn, p_.min_fill)
                                     : fillDistance(cam, carrier_world, target_world, p_.min_fill));
  }
  near_m = std::max(near_m, p_.closest_distance_m);
  const double aim_m = std::max(near_m, required(cam, p_.aim_box_ndc));
  const double closing_gain =
      previous ? 1.0 - std::exp(-std::max(dt_s, 0.0) / p_.closing_time_constant_s) : 1.0;
  cam.distance_m = previous ? lag(previous->distance_m, aim_m, aim_m < previous->distance_m ? closing_gain : gain)
                            : aim_m;
  // The filter lags a growing separation; the bound from the positions of this
  // very frame, from the lookat and direction just chosen, keeps both in the box.
  cam.distance_m = std::max(cam.distance_m, required(cam, p_.box_ndc));
  return cam;
}

std::vector<Vec3> drawnPoints(const mjModel* m, const mjData* d, int body_id, int group) {
  std::vector<Vec3> out;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_group[g] != group) continue;
    int b = m->geom_bodyid[g];
    while (b > 0 && b != body_id) b = m->body_parentid[b];
    if (b != body_id) continue;
    const mjtNum* s = m->geom_size + 3 * g;
    Vec3 half;
    switch (m->geom_type[g]) {
      case mjGEOM_BOX:
      case mjGEOM_ELLIPSOID: half = Vec3(s[0], s[1], s[2]); break;
      case mjGEOM_SPHERE: half = Vec3(s[0], s[0], s[0]); break;
      case mjGEOM_CAPSULE: half = Vec3(s[0], s[0], s[1] + s[0]); break;
      case mjGEOM_CYLINDER: half = Vec3(s[0], s[0], s[1]); break;
      default: half = Vec3::Constant(m->geom_rbound[g]); break;
    }
    const mjtNum* x = d->geom_xpos + 3 * g;
    const mjtNum* R = d->geom_xmat + 9 * g;  // row-major, local → world
    for (int c = 0; c < 8; ++c) {
      const Vec3 l((c & 1 ? 1 : -1) * half.x(), (c & 2 ? 1 : -1) * half.y(), (c & 4 ? 1 : -1) * half.z());
      out.emplace_back(x[0] + R[0] * l.x() + R[1] * l.y() + R[2] * l.z(),
                       x[1] + R[3] * l.x() + R[4] * l.y() + R[5] * l.z(),
                       x[2] + R[6] * l.x() + R[7] * l.y() + R[8] * l.z());
    }
  }
  return out;
}

}  // namespace rmpcatch::render
