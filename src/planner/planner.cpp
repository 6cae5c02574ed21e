#include "rmpcatch/planner/planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "rmpcatch/common/camera_model.hpp"

namespace rmpcatch::planner {

double yawOf(const Quat& q_world_body) {
  const Mat3 R = q_world_body.normalized().toRotationMatrix();
  return std::atan2(R(1, 0), R(0, 0));
}

Vec3 backProjectTarget(const CarrierState& state, const Detection& det, const CameraIntrinsics& cam) {
  const Vec3 p_body = backProjectPinhole(cam, Eigen::Vector2d(det.u_px, det.v_px), det.d_m);
  return state.p_world + state.q_world_body.normalized() * p_body;
}

Eigen::Vector2d projectZeroTilt(const Vec3& p_carrier_world, double yaw_rad,
                                const Vec3& p_target_world, const CameraIntrinsics& cam,
                                double min_height_m, bool* in_front) {
  const rmp::ImageMap map =
      rmp::ImageMap::make(p_target_world, yaw_rad, cam.fx_px, cam.fy_px, min_height_m);
  if (in_front) *in_front = map.inFront(p_carrier_world);
  return map.at(p_carrier_world).x;
}

namespace detail {

// The leaves of one mode with everything that is constant over a horizon.
struct Horizon {
  bool use_distance = false;
  bool use_image = false;
  bool use_ground = false;
  bool need_distance = false;  // for the distance leaf or for the damper switch
  bool image_full_metric = false;  // a_u > 0 and a_v > 0
  double dampers_off_below_m = 0.0;
  double image_z_scale = 1.0;
  double image_weight = 0.0;
  double metric_regularisation = 1e-9;
  double accel_limit_mps2 = 0.0;
  Summation summation = Summation::kThesis;
  rmp::DistanceMap distance_map;
  rmp::ImageMap image_map;
  rmp::DistancePolicy distance_damped, distance_undamped;
  rmp::ImagePolicy image_damped, image_undamped;
  rmp::GroundPolicy ground;
};

}  // namespace detail

namespace {

using detail::Horizon;

Horizon makeHorizon(const PlannerParams& params, const CameraIntrinsics& camera, Mode m,
                    bool target_known, const Vec3& p_target_world, double yaw_rad) {
  Horizon h;
  const ModeParams& mp = params.mode(m);
  const DampingColumn& col = params.dampingColumn();
  h.use_distance = target_known && mp.a_d > 0.0;
  h.use_image = target_known && (mp.a_u > 0.0 || mp.a_v > 0.0);
  h.use_ground = mp.a_d2g > 0.0;
  h.dampers_off_below_m = mp.dampers_off_below_m;
  h.need_distance = target_known && (h.use_distance || mp.dampers_off_below_m > 0.0);
  h.image_full_metric = mp.a_u > 0.0 && mp.a_v > 0.0;
  h.image_z_scale = mp.image_z_column_scale;
  h.image_weight = 0.5 * (mp.a_u + mp.a_v);  // eq. 3.22 from the metric as set
  h.metric_regularisation = params.metric_regularisation;
  h.accel_limit_mps2 = params.accel_limit_mps2;
  h.summation = mp.summation;

  h.distance_map.p_target_world = p_target_world;
  h.image_map = rmp::ImageMap::make(p_target_world, yaw_rad, camera.fx_px, camera.fy_px,
                                    params.min_target_height_m);

  rmp::DistancePolicy& dd = h.distance_damped;
  dd.d_goal_m = mp.d_goal_m;
  dd.f_max_mps2 = params.f_max_mps2;
  dd.beta_d = mp.distance_damper ? col.beta_d * mp.beta_d_scale : 0.0;
  dd.a_d = mp.a_d;
  dd.soft = params.soft_distance;
  h.distance_undamped = dd;
  h.distance_undamped.beta_d = 0.0;

  rmp::ImagePolicy& id = h.image_damped;
  id.uv_goal_px = Eigen::Vector2d(params.u_goal_px, params.v_goal_px);
  id.f_max_mps2 = params.f_max_mps2;
  id.beta_uv = mp.image_damper ? col.beta_uv : 0.0;
  id.a_u_set = mp.a_u;
  id.a_v_set = mp.a_v;
  id.fx_px = camera.fx_px;
  id.fy_px = camera.fy_px;
  id.soft = params.soft_image;
  h.image_undamped = id;
  h.image_undamped.beta_uv = 0.0;

  h.ground.alpha = col.alpha_d2g;
  h.ground.beta = col.beta_d2g;
  h.ground.f_max_mps2 = params.f_max_mps2;
  h.ground.a_d2g = mp.a_d2g;
  h.ground.min_distance_m = params.min_ground_distance_m;
  return h;
}

// How each summation takes a leaf and resolves at the root.
struct ThesisRoot {
  rmp::ThesisSum<3> sum;
  // J_d and J_gnd are unit vectors (J_d is 0 at d = 0), so |fQ| = |f| (eq. 3.1 closed form).
  void addUnit(const rmp::Rmp<1>& leaf, const rmp::Jac<1, 3>& J, bool unit) {
    sum.addWithPulledNorm<1>(leaf, J, leaf.A(0, 0), unit ? std::fabs(leaf.f(0)) : 0.0);
  }
  void addImage(const Horizon& h, const rmp::Rmp<2>& leaf, const rmp::Jac<2, 3>& Js) {
    // Both weights positive (every Table 3.2 mode that uses the leaf): the
    // closed form ‖J⁺f‖; otherwise the general diagonal-metric rule.
    const double n = h.image_full_metric ? rmp::minimumNormSolutionNorm<3>(Js, leaf.f) : -1.0;
    if (n >= 0.0) sum.addWithPulledNorm<2>(leaf, Js, h.image_weight, n);
    else sum.add<2>(leaf, Js, h.image_weight);
  }
  Vec3 resolve(const Horizon&) const { return sum.resolve(); }
};

struct MetricRoot {
  rmp::MetricSum<3> sum;
  void addUnit(const rmp::Rmp<1>& leaf, const rmp::Jac<1, 3>& J, bool) { sum.add<1>(leaf, J); }
  void addImage(const Horizon&, const rmp::Rmp<2>& leaf, const rmp::Jac<2, 3>& Js) {
    sum.add<2>(leaf, Js);
  }
  Vec3 resolve(const Horizon& h) const { return sum.resolve(h.metric_regularisation); }
};

// The RMP acceleration at one point: every active leaf evaluated at (p, v),
// pulled back and combined by `Root`, then capped.
template <class Root>
Vec3 evaluate(const Horizon& h, const Vec3& p, const Vec3& v, double z_ground_m,
              AccelerationBreakdown* detail) {
  Root root;

  double d_m = 0.0;
  rmp::TaskPoint<1> dist;
  if (h.need_distance) {
    dist = h.distance_map.at(p);
    d_m = dist.x(0);
  }
  const bool dampers_off = h.need_distance && d_m < h.dampers_off_below_m;

  if (h.use_distance) {
    const rmp::DistancePolicy& pol = dampers_off ? h.distance_undamped : h.distance_damped;
    const double d_dot = (dist.J * v)(0);  // ḋ = J_d ṗ, target held still
    const rmp::Rmp<1> leaf = pol.evaluate(d_m, d_dot);
    root.addUnit(leaf, dist.J, d_m > 0.0);
    if (detail) {
      detail->a_distance_world = rmp::pulledAcceleration<1, 3>(leaf, dist.J);  // eq. 3.1
      detail->f_distance_mps2 = leaf.f(0);
    }
  }

  if (h.use_image) {
    const rmp::TaskPoint<2> img = h.image_map.at(p);
    const rmp::ImagePolicy& pol = dampers_off ? h.image_undamped : h.image_damped;
    const Eigen::Vector2d uv_dot = img.J * v;  // unscaled J: the true image rate
    const rmp::Rmp<2> leaf = pol.evaluate(img.x, uv_dot, h.image_map.height(p));
    const rmp::Jac<2, 3> Js = rmp::scaleZColumn(img.J, h.image_z_scale);  // shapes the pullback only
    root.addImage(h, leaf, Js);
    if (detail) {
      detail->a_image_world = rmp::pulledAcceleration<2, 3>(leaf, Js);
      detail->f_image_pxps2 = leaf.f;
    }
  }

  if (h.use_ground && std::isfinite(z_ground_m)) {
    const rmp::TaskPoint<1> gnd = rmp::GroundMap{z_ground_m}.at(p);
    const rmp::Rmp<1> leaf = h.ground.evaluate(gnd.x(0), v.z());  // ḋ_gnd = ż
    root.addUnit(leaf, gnd.J, true);
    if (detail) {
      detail->a_ground_world = rmp::pulledAcceleration<1, 3>(leaf, gnd.J);
      detail->f_ground_mps2 = leaf.f(0);
    }
  }

  Vec3 a = root.resolve(h);
  const double limit = h.accel_limit_mps2;
  if (limit > 0.0) {
    const double n2 = a.squaredNorm();
    if (n2 > limit * limit) a *= limit / std::sqrt(n2);
  }

  if (detail) {
    detail->a_sum_world = a;
    detail->d_ground_m = p.z() - z_ground_m;
    detail->d_m = h.need_distance ? d_m : (p - h.distance_map.p_target_world).norm();
    detail->uv_zero_tilt_px = h.image_map.at(p).x;
  }
  return a;
}

}  // namespace

Planner::Planner(const PlannerParams& params, const CameraIntrinsics& camera)
    : params_(params), camera_(camera), mode_(params.initial_mode) {}

void Planner::setTerrain(TerrainHeightFn terrain) { terrain_ = std::move(terrain); }

void Planner::setFlatGround(double z_ground_m) {
  terrain_ = nullptr;
  flat_ground_m_ = z_ground_m;
}

double Planner::terrainAt(double x, double y) const {
  return terrain_ ? terrain_(x, y) : flat_ground_m_;
}

Vec3 Planner::acceleration(Mode m, const Vec3& p_world, const Vec3& v_world, bool target_known,
                           const Vec3& p_target_world, double yaw_rad, double z_ground_m,
                           AccelerationBreakdown* detail) const {
  const Horizon h = makeHorizon(params_, camera_, m, target_known, p_target_world, yaw_rad);
  return h.summation == Summation::kThesis
             ? evaluate<ThesisRoot>(h, p_world, v_world, z_ground_m, detail)
             : evaluate<MetricRoot>(h, p_world, v_world, z_ground_m, detail);
}

template <class Sum>
void Planner::integrate(const Horizon& h, const CarrierState& state, double yaw, Trajectory& out,
                        PlanReport* report) const {
  const std::size_t n = out.points.size();
  const double dt = out.dt_s;
  int guards = 0;
  auto accel = [&](const Vec3& p, const Vec3& v, AccelerationBreakdown* detail) {
    // The terrain is read only where it is used (the ground leaf, the log).
    const double z_ground = (h.use_ground || detail) ? terrainAt(p.x(), p.y())
                                                     : std::numeric_limits<double>::quiet_NaN();
    Vec3 a = evaluate<Sum>(h, p, v, z_ground, detail);
    if (!std::isfinite(a.x() + a.y() + a.z())) {  // never expected; counted so tests can see it
      ++guards;
      a.setZero();
    }
    return a;
  };

  // Explicit trapezoidal integration (Heun): the acceleration of point i+1 is
  // evaluated at the state predicted from point i, and then (p, v, a) of
  // consecutive points satisfy the trapezoidal rule exactly:
  //   v[i+1] = v[i] + dt/2 (a[i] + a[i+1]),  p[i+1] = p[i] + dt/2 (v[i] + v[i+1]).
  // One RMP evaluation per point.
  Vec3 p = state.p_world;
  Vec3 v = state.v_world;
  Vec3 a = accel(p, v, report ? &report->first : nullptr);
  for (std::size_t i = 0; i < n; ++i) {
    TrajectoryPoint& tp = out.points[i];
    tp.p_world = p;
    tp.v_world = v;
    tp.a_world = a;
    tp.yaw_rad = yaw;
    if (i + 1 == n) break;
    const Vec3 v_pred = v + dt * a;
    const Vec3 p_pred = p + dt * v + (0.5 * dt * dt) * a;
    const Vec3 a_next = accel(p_pred, v_pred, nullptr);
    const Vec3 v_next = v + (0.5 * dt) * (a + a_next);
    p = p + (0.5 * dt) * (v + v_next);
    v = v_next;
    a = a_next;
  }
  if (report) report->nonfinite_guards = guards;
}

PlanStatus Planner::replan(const CarrierState& state, const Detection& det, double t_s,
                           Trajectory& out, PlanReport* report) {
  const double qn = state.q_world_body.coeffs().norm();
  if (!state.p_world.allFinite() || !state.v_world.allFinite() || !(qn > 1e-9) ||
      !std::isfinite(qn) || !std::isfinite(t_s)) {
    if (report) {
      report->status = PlanStatus::kInvalidState;
      report->mode = report->previous_mode = mode_;
    }
    return PlanStatus::kInvalidState;
  }

  const double yaw = yawOf(state.q_world_body);  // held over the horizon (docs/PLANNER.md)
  const double z_ground0 = terrainAt(state.p_world.x(), state.p_world.y());
  ModeInputs in;
  in.altitude_m = std::isfinite(z_ground0) ? state.p_world.z() - z_ground0
                                           : std::numeric_limits<double>::infinity();
  in.descent_rate_mps = std::max(0.0, -state.v_world.z());
  const bool det_ok = det.valid && std::isfinite(det.u_px) && std::isfinite(det.v_px) &&
                      std::isfinite(det.d_m) && det.d_m > 0.0;
  Vec3 p_target = Vec3::Zero();
  if (det_ok) {
    p_target = backProjectTarget(state, det, camera_);  // Algorithm 1 `transform`
    in.target_known = p_target.allFinite();
  }
  if (in.target_known) {
    in.uv_zero_tilt_px = projectZeroTilt(state.p_world, yaw, p_target, camera_,
                                         params_.min_target_height_m, &in.target_in_front);
    in.d_m = det.d_m;
  }

  const Mode previous = mode_;
  mode_ = nextMode(mode_, in, params_, camera_);

  if (report) {
    *report = PlanReport{};
    report->mode = mode_;
    report->previous_mode = previous;
    report->target_known = in.target_known;
    report->p_target_world = p_target;
    report->uv_real_px = Eigen::Vector2d(det.u_px, det.v_px);
    report->uv_zero_tilt_px = in.uv_zero_tilt_px;
    report->target_in_front = in.target_in_front;
    report->d_m = in.d_m;
    report->altitude_m = in.altitude_m;
  }

  // Without a target only the ground leaf can plan, and only inside the
  // ground band: above it the last trajectory is kept (it ends in a hold).
  const bool ground_only = mode_ == Mode::kPreventGroundCrash &&
                           !(in.altitude_m > params_.ground_exit_altitude_m + groundBrakingMargin(in, params_));
  if (!in.target_known && !ground_only) {
    if (report) report->status = PlanStatus::kNoDetection;
    return PlanStatus::kNoDetection;
  }

  const Horizon h = makeHorizon(params_, camera_, mode_, in.target_known, p_target, yaw);
  const std::size_t n = static_cast<std::size_t>(params_.num_points > 0 ? params_.num_points : 0);
  out.t_start_s = t_s;
  out.dt_s = params_.dt_s;
  if (out.points.size() != n) out.points.resize(n);  // the only allocation, when n changes
  if (h.summation == Summation::kThesis) integrate<ThesisRoot>(h, state, yaw, out, report);
  else integrate<MetricRoot>(h, state, yaw, out, report);

  if (report) report->status = PlanStatus::kPlanned;
  return PlanStatus::kPlanned;
}

}  // namespace rmpcatch::planner
