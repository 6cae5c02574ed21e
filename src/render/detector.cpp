#include "rmpcatch/render/detector.hpp"

#include "rmpcatch/perception/exposure.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace rmpcatch::render {

// ---------------------------------------------------------------------------
// KinematicsMirror

KinematicsMirror::~KinematicsMirror() {
  if (d_) mj_deleteData(d_);
}

mjData* KinematicsMirror::data(const mjModel* m) {
  if (m != m_) {
    if (d_) mj_deleteData(d_);
    d_ = mj_makeData(m);
    m_ = m;
  }
  return d_;
}

void KinematicsMirror::forward() {
  mj_kinematics(m_, d_);
  mj_comPos(m_, d_);  // subtree centres for trackcom cameras
  mj_camlight(m_, d_);
}

mjData* KinematicsMirror::copyPose(const sim::World& world) {
  // Physics and render model share bodies, joints and mocap bodies (checked by
  // sim::CompiledScene), so the pose copies over index for index.
  const mjModel* m = world.renderModel();
  const mjData* src = world.data();
  mjData* d = data(m);
  std::memcpy(d->qpos, src->qpos, sizeof(mjtNum) * m->nq);
  std::memcpy(d->mocap_pos, src->mocap_pos, sizeof(mjtNum) * 3 * m->nmocap);
  std::memcpy(d->mocap_quat, src->mocap_quat, sizeof(mjtNum) * 4 * m->nmocap);
  d->time = src->time;
  return d;
}

const mjData* KinematicsMirror::update(const sim::World& world) {
  mjData* d = copyPose(world);
  forward();
  return d;
}

Mat3 cameraRotation(const mjData* d, int cam_id) {
  const mjtNum* x = d->cam_xmat + 9 * cam_id;
  Mat3 R;
  // MuJoCo camera axes: x right, y up, z backwards; ours: x right, y down, z forward.
  R.col(0) = Vec3(x[0], x[3], x[6]);
  R.col(1) = -Vec3(x[1], x[4], x[7]);
  R.col(2) = -Vec3(x[2], x[5], x[8]);
  return R;
}

// ---------------------------------------------------------------------------
// AnalyticWorldDetector

AnalyticWorldDetector::AnalyticWorldDetector(const CameraIntrinsics& nominal, const AnalyticWorldDetectorParams& p)
    : analytic_(CameraModel(nominal), p.validity, p.target), terrain_occlusion_(p.terrain_occlusion) {}

CarrierState AnalyticWorldDetector::cameraPose(const sim::World& world) const {
  CarrierState s = world.carrierState();
  if (mount_.w() != 1.0) s.q_world_body = s.q_world_body * mount_;  // the camera's real frame
  return s;
}

Detection AnalyticWorldDetector::detect(const sim::World& world, double t_s) {
  const CarrierState s = cameraPose(world);
  const Vec3 target = world.targetPosition();
  Detection det = analytic_.detectBlurred(s, target, target_velocity_, exposure_, litFraction(), t_s);
  if (det.valid && terrain_occlusion_) {
    const Vec3 ray = target - s.p_world;
    const double dist = ray.norm();
    const Vec3 dir = ray / dist;
    mjtByte groups[mjNGROUP] = {1, 0, 0, 0, 0, 0};
    int geom = -1;
    const mjtNum from[3] = {s.p_world.x(), s.p_world.y(), s.p_world.z()};
    const mjtNum vec[3] = {dir.x(), dir.y(), dir.z()};
    const mjtNum hit = mj_ray(world.model(), world.data(), from, vec, groups, 1, world.carrierBodyId(), &geom);
    if (hit >= 0.0 && hit < dist) det.valid = false;
  }
  return det;
}

void AnalyticWorldDetector::detectCandidates(const sim::World& world, double t_s, std::vector<Detection>& out) {
  out.assign(1, detect(world, t_s));
  const CarrierState s = cameraPose(world);
  const double target_size = analytic_.target().size_m;
  for (int i = 0; i < world.decoyCount(); ++i) {
    const double size = sim::decoySize(world.decoyLook(i));
    perception::TargetGeometry g = analytic_.target();
    g.area_m2 *= (size / target_size) * (size / target_size);
    const perception::AnalyticDetector decoy(analytic_.camera(), analytic_.validity(), g);
    Detection d = decoy.detectBlurred(s, world.decoyPosition(i), decoyVelocity(i), exposure_, litFraction(), t_s);
    if (!d.valid) continue;
    d.d_m *= target_size / size;  // a size-based range assumes the target's size
    out.push_back(d);
  }
}

// ---------------------------------------------------------------------------
// RenderedDetector

namespace {

// A blob found in a window that touches one of the window's edges inside the
// frame may be cut by it: not trustworthy.
bool touchesInnerEdge(const perception::Blob& b, const Roi& roi, int w, int h) {
  return (b.col_min == roi.col0 && roi.col0 > 0) || (b.row_min == roi.row0 && roi.row0 > 0) ||
         (b.col_max == roi.col0 + roi.width - 1 && roi.col0 + roi.width < w) ||
         (b.row_max == roi.row0 + roi.height - 1 && roi.row0 + roi.height < h);
}

CameraModel detectionCameraOf(const RenderedDetectorParams& p) {
  const CameraModel nominal(p.nominal);
  if (p.width_px <= 0 || p.height_px <= 0) return nominal;
  return nominal.scaled(p.width_px, p.height_px);
}

}  // namespace

RenderedDetector::RenderedDetector(Renderer& renderer, const RenderedDetectorParams& params)
    : renderer_(renderer), p_(params), nominal_(params.nominal), detect_(detectionCameraOf(params)),
      shape_(params.shape), blobs_(params.colour) {}

void RenderedDetector::bindModel(const sim::World& world) {
  const mjModel* m = world.renderModel();
  if (m == bound_) return;
  const int cam = world.upCameraId();
  const double want = fovyDeg(p_.nominal);
  if (std::fabs(m->cam_fovy[cam] - want) > 1e-4) {
    throw RenderError("render: up_camera fovy " + std::to_string(m->cam_fovy[cam]) +
                      " deg does not match the camera intrinsics (" + std::to_string(want) +
                      " deg): set sim::WorldParams::camera_fovy_deg = fovyDeg(intrinsics)");
  }
  if (renderer_.model() != m) renderer_.bind(m);
  bound_ = m;
  if (p_.calibrate) calibrate(world);
}

bool RenderedDetector::findInRender(const mjData* d, int cam_id, const RenderOptions& opt, const Roi* roi,
                                    bool* cut) {
  renderer_.render(d, fixedCamera(cam_id), detect_.width(), detect_.height(), opt, &image_, nullptr, roi);
  perception::ImageView view = image_.view();
  if (roi) {
    view.col0 = roi->col0;
    view.row0 = roi->row0;
    view.frame_width = detect_.width();
    view.frame_height = detect_.height();
  }
  blob_ = blobs_.find(view);
  if (cut) *cut = false;
  if (!blob_.found) return false;
  if (roi) {
    if (touchesInnerEdge(blob_, *roi, detect_.width(), detect_.height())) {
      if (cut) *cut = true;
      return false;  // cut by the window: not trustworthy
    }
  }
  return true;
}

RenderedDetector::Window RenderedDetector::windowOf(const mjData* d, int cam_id, const RenderOptions& opt,
                                                    Roi* roi) const {
  const mjModel* m = renderer_.model();
  const Mat3 R = cameraRotation(d, cam_id);
  const Vec3 c(d->cam_xpos[3 * cam_id], d->cam_xpos[3 * cam_id + 1], d->cam_xpos[3 * cam_id + 2]);
  const int w = detect_.width(), h = detect_.height();
  // MuJoCo's pinhole (square pixels, principal point at the centre, fovy of the
  // model's camera), which is what the pixels come from.
  const double f = 0.5 * h / std::tan(0.5 * m->cam_fovy[cam_id] * M_PI / 180.0);
  // Closer than this to the camera plane a sphere's image is unbounded (or
  // clipped by the near plane): draw the full frame.
  const double min_z = 0.05;
  constexpr int kMarginPx = 2;  // beyond the exact sphere bounds (rasterisation rounding is < 1 px)
  bool any = false;
  double u_lo = 0, u_hi = 0, v_lo = 0, v_hi = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    const int group = m->geom_group[g];
    if (group < 0 || group >= mjNGROUP || !opt.geom_groups[static_cast<std::size_t>(group)]) continue;
    const int type = m->geom_type[g];
    if (type == mjGEOM_PLANE || type == mjGEOM_HFIELD) return Window::kFull;
    const double r = m->geom_rbound[g] * (1.0 + 1e-6) + 1e-6;
    if (!(r > 1e-6)) return Window::kFull;
    const Vec3 p = R.transpose() * (Vec3(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]) - c);
    if (p.z() + r <= 0.0) continue;             // wholly behind the camera: never drawn
    if (p.z() - r <= min_z) return Window::kFull;
    // Extreme image coordinates of a sphere: the tangent planes through the
    // camera's y (for u) or x (for v) axis, i.e. the 2-D tangents in xz / yz.
    auto extent = [&](double q, double* lo, double* hi) {
      const double a = std::atan2(q, p.z());
      const double s = std::asin(std::min(1.0, r / std::hypot(q, p.z())));
      *lo = f * std::tan(a - s);
      *hi = f * std::tan(a + s);
    };
    double gl, gh, hl, hh;
    extent(p.x(), &gl, &gh);
    extent(p.y(), &hl, &hh);
    if (!any) {
      u_lo = gl, u_hi = gh, v_lo = hl, v_hi = hh;
      any = true;
    } else {
      u_lo = std::min(u_lo, gl), u_hi = std::max(u_hi, gh);
      v_lo = std::min(v_lo, hl), v_hi = std::max(v_hi, hh);
    }
  }
  if (!any) return Window::kNone;
  // Image coordinates (origin at the centre) → pixel columns/rows, top-left origin.
  const double c_lo = std::floor(u_lo + 0.5 * w) - kMarginPx, c_hi = std::floor(u_hi + 0.5 * w) + kMarginPx;
  const double r_lo = std::floor(v_lo + 0.5 * h) - kMarginPx, r_hi = std::floor(v_hi + 0.5 * h) + kMarginPx;
  if (c_hi < 0 || r_hi < 0 || c_lo > w - 1 || r_lo > h - 1) return Window::kNone;
  const int col0 = static_cast<int>(std::max(0.0, c_lo)), col1 = static_cast<int>(std::min<double>(w - 1, c_hi));
  const int row0 = static_cast<int>(std::max(0.0, r_lo)), row1 = static_cast<int>(std::min<double>(h - 1, r_hi));
  roi->col0 = col0;
  roi->row0 = row0;
  roi->width = col1 - col0 + 1;
  roi->height = row1 - row0 + 1;
  return Window::kWindow;
}

bool RenderedDetector::renderAndFind(const mjData* d, int cam_id, const RenderOptions& opt) {
  if (p_.roi && p_.hide_non_target) {
    Roi roi;
    switch (windowOf(d, cam_id, opt, &roi)) {
      case Window::kNone:
        // Nothing drawn can reach the image: the frame would be black.
        info_.skipped_render = true;
        blob_ = perception::Blob{};
        image_ = Image{};
        return false;
      case Window::kWindow: {
        bool cut = false;
        const bool found = findInRender(d, cam_id, opt, &roi, &cut);
        if (!cut) {
          info_.used_roi = true;
          info_.window = roi;
          return found;  // every pixel the target can light is in the window
        }
        info_.roi_fallback = true;
        break;
      }
      case Window::kFull:
        break;
    }
  }
  return findInRender(d, cam_id, opt, nullptr, nullptr);
}

bool RenderedDetector::renderFrame(const sim::World& world, const mjData* d, int cam_id, const RenderOptions& opt) {
  if (!exposure_.enabled()) return renderAndFind(d, cam_id, opt);
  const bool found = renderExposure(world, cam_id, opt);
  mirror_.update(world);  // back to the frame time
  applyMount(world, mirror_.data(world.renderModel()));
  return found;
}

void RenderedDetector::poseBack(const sim::World& world, double tau_s) {
  const mjModel* m = world.renderModel();
  mjData* d = mirror_.copyPose(world);
  // The carrier's free joint: qpos (origin, quaternion) moved back by its qvel
  // (origin velocity in the world, angular velocity in the body frame), as
  // perception::backExtrapolate does for the carrier state.
  const int jnt = m->body_jntadr[world.carrierBodyId()];
  const int qadr = m->jnt_qposadr[jnt], vadr = m->jnt_dofadr[jnt];
  const mjtNum* qvel = world.data()->qvel + vadr;
  CarrierState s;
  s.p_world = Vec3(d->qpos[qadr], d->qpos[qadr + 1], d->qpos[qadr + 2]);
  s.q_world_body = Quat(d->qpos[qadr + 3], d->qpos[qadr + 4], d->qpos[qadr + 5], d->qpos[qadr + 6]);
  s.v_world = Vec3(qvel[0], qvel[1], qvel[2]);
  s.omega_body = Vec3(qvel[3], qvel[4], qvel[5]);
  s = perception::backExtrapolate(s, tau_s);
  for (int k = 0; k < 3; ++k) d->qpos[qadr + k] = s.p_world[k];
  d->qpos[qadr + 3] = s.q_world_body.w();
  d->qpos[qadr + 4] = s.q_world_body.x();
  d->qpos[qadr + 5] = s.q_world_body.y();
  d->qpos[qadr + 6] = s.q_world_body.z();
  auto moveBack = [&](int mocap, const Vec3& v) {
    for (int k = 0; k < 3; ++k) d->mocap_pos[3 * mocap + k] -= tau_s * v[k];
  };
  moveBack(world.targetMocapId(), target_velocity_);
  for (int i = 0; i < world.decoyCount(); ++i) moveBack(world.decoyMocapId(i), decoyVelocity(i));
  mirror_.forward();
  applyMount(world, d);
}

void RenderedDetector::applyMount(const sim::World& world, mjData* d) const {
  if (mount_.w() == 1.0) return;
  const int cam = world.upCameraId();
  const mjtNum* xb = d->xmat + 9 * world.carrierBodyId();
  Mat3 R_wb;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R_wb(r, c) = xb[3 * r + c];
  const Mat3 turn = R_wb * mount_.toRotationMatrix() * R_wb.transpose();
  mjtNum* xc = d->cam_xmat + 9 * cam;
  Mat3 C;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) C(r, c) = xc[3 * r + c];
  C = turn * C;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) xc[3 * r + c] = C(r, c);
}

bool RenderedDetector::renderExposure(const sim::World& world, int cam_id, const RenderOptions& opt) {
  const int K = exposure_.samples;
  const int w = detect_.width(), h = detect_.height();
  // The window every sub-frame's geoms can reach (the full frame if one is unbounded).
  bool full = !(p_.roi && p_.hide_non_target), any = false;
  Roi roi;
  for (int j = 0; j < K && !full; ++j) {
    poseBack(world, exposure_.offset_s(j));
    Roi one;
    const Window win = windowOf(mirror_.data(world.renderModel()), cam_id, opt, &one);
    if (win == Window::kFull) full = true;
    if (win != Window::kWindow) continue;
    if (!any) {
      roi = one;
      any = true;
    } else {
      const int c1 = std::max(roi.col0 + roi.width, one.col0 + one.width);
      const int r1 = std::max(roi.row0 + roi.height, one.row0 + one.height);
      roi.col0 = std::min(roi.col0, one.col0), roi.row0 = std::min(roi.row0, one.row0);
      roi.width = c1 - roi.col0, roi.height = r1 - roi.row0;
    }
  }
  if (!full && !any) {
    info_.skipped_render = true;
    blob_ = perception::Blob{};
    image_ = Image{};
    return false;
  }
  for (int attempt = 0; attempt < 2; ++attempt) {
    const Roi* window = full ? nullptr : &roi;
    for (int j = 0; j < K; ++j) {
      poseBack(world, exposure_.offset_s(j));
      renderer_.render(mirror_.data(world.renderModel()), fixedCamera(cam_id), w, h, opt, &image_, nullptr, window);
      if (j == 0) exposure_sum_.assign(image_.rgb.size(), 0);
      for (std::size_t i = 0; i < image_.rgb.size(); ++i) exposure_sum_[i] += image_.rgb[i];
    }
    for (std::size_t i = 0; i < image_.rgb.size(); ++i) {
      image_.rgb[i] = static_cast<std::uint8_t>((exposure_sum_[i] + static_cast<std::uint32_t>(K / 2)) / K);
    }
    perception::ImageView view = image_.view();
    if (window) {
      view.col0 = roi.col0;
      view.row0 = roi.row0;
      view.frame_width = w;
      view.frame_height = h;
    }
    blob_ = blobs_.find(view);
    if (!blob_.found) return false;
    if (!window || !touchesInnerEdge(blob_, roi, w, h)) {
      if (window) {
        info_.used_roi = true;
        info_.window = roi;
      }
      return true;
    }
    info_.roi_fallback = true;
    full = true;
  }
  return false;
}

bool RenderedDetector::terrainMayOcclude(const sim::World& world, const Vec3& c, const Vec3& t) const {
  // Sample the terrain below the segment camera → target (and the ground plane at
  // z = 0). Between samples 0.25 m apart a slope below 1 changes the height by less
  // than the margin's default, so this is conservative for the scenes we have.
  const double len = (t - c).norm();
  const int n = std::max(2, static_cast<int>(std::ceil(len / 0.25)) + 1);
  for (int i = 0; i < n; ++i) {
    const Vec3 q = c + (t - c) * (static_cast<double>(i) / (n - 1));
    const double ground = std::max(0.0, world.terrainHeight(q.x(), q.y()));
    if (q.z() - ground < p_.occlusion_margin_m) return true;
  }
  return false;
}

perception::PlaneMoments RenderedDetector::measure(const mjData* d, int cam_id, const RenderOptions& opt,
                                                   Mat3* R) {
  *R = cameraRotation(d, cam_id);
  if (!renderAndFind(d, cam_id, opt)) return {};
  return perception::planeMoments(blob_, detect_, *R);
}

void RenderedDetector::calibrate(const sim::World& world) {
  const mjModel* m = world.renderModel();
  if (renderer_.model() != m) renderer_.bind(m);
  mjData* d = mirror_.data(m);
  const int cam = world.upCameraId();
  const int jnt = m->body_jntadr[world.carrierBodyId()];
  const int qadr = m->jnt_qposadr[jnt];
  const int mocap = m->body_mocapid[world.targetBodyId()];
  mj_resetData(m, d);
  auto pose = [&](const Vec3& target, double target_yaw) {
    for (int k = 0; k < 7; ++k) d->qpos[qadr + k] = (k == 3) ? 1.0 : 0.0;
    d->mocap_pos[3 * mocap + 0] = target.x();
    d->mocap_pos[3 * mocap + 1] = target.y();
    d->mocap_pos[3 * mocap + 2] = target.z();
    d->mocap_quat[4 * mocap + 0] = std::cos(0.5 * target_yaw);
    d->mocap_quat[4 * mocap + 1] = 0.0;
    d->mocap_quat[4 * mocap + 2] = 0.0;
    d->mocap_quat[4 * mocap + 3] = std::sin(0.5 * target_yaw);
    mirror_.forward();
  };
  const RenderOptions opt = RenderOptions::targetOnly();
  // From straight below, ~120 detection pixels across (0.37 m rotor span), 1.5–4 m:
  // polar moment and area, averaged over four yaws against pixel quantisation.
  const double h = std::clamp(0.37 * detect_.f() / 120.0, 1.5, 4.0);
  perception::TargetShape s = shape_;
  double polar = 0.0, area = 0.0;
  int n = 0;
  for (double yaw : {0.0, 0.4, 0.9, 1.3}) {
    pose(Vec3(0, 0, h), yaw);
    Mat3 R;
    const perception::PlaneMoments pm = measure(d, cam, opt, &R);
    if (pm.pixels == 0) continue;
    perception::TargetShape one;
    perception::calibrateMoments(pm, Vec3(0, 0, h), one);
    polar += one.polar_moment_m4;
    area += one.area_m2;
    ++n;
  }
  if (n == 0) throw RenderError("render: calibration found no target in the up camera (is the target in group 2?)");
  s.polar_moment_m4 = polar / n;
  s.area_m2 = area / n;
  // 30° off the optical axis in four directions: the centroid's height offset.
  double hstar = 0.0, gain = 0.0;
  n = 0;
  const double off = h * std::tan(30.0 * M_PI / 180.0);
  const Vec3 dirs[] = {{off, 0, h}, {-off, 0, h}, {0, off, h}, {0, -off, h}};
  double yaw = 0.2;
  for (const Vec3& t : dirs) {
    pose(t, yaw);
    yaw += 0.35;
    Mat3 R;
    const perception::PlaneMoments pm = measure(d, cam, opt, &R);
    if (pm.pixels == 0) continue;
    perception::TargetShape one = s;
    perception::calibrateCentroidHeight(pm, t, one);
    perception::calibrateObliqueGain(pm, t, one);
    hstar += one.centroid_height_m;
    gain += one.oblique_moment_gain;
    ++n;
  }
  if (n > 0) {
    s.centroid_height_m = hstar / n;
    s.oblique_moment_gain = gain / n;
  }
  shape_ = s;
}

// What a frame draws: the target's geom group (it holds the decoys too), and
// the terrain when it may cut the line of sight; or the full scene.
RenderOptions RenderedDetector::frameOptions(const sim::World& world, const Vec3& cam_world) {
  if (!p_.hide_non_target) {
    info_.rendered_terrain = true;
    return RenderOptions::full();
  }
  RenderOptions opt = RenderOptions::targetOnly();
  info_.rendered_terrain = terrainMayOcclude(world, cam_world, world.targetPosition());
  opt.geom_groups[0] = info_.rendered_terrain;
  return opt;
}

bool RenderedDetector::takeFrame(const sim::World& world, Mat3* R) {
  bindModel(world);
  info_ = RenderedFrameInfo{};
  const int cam = world.upCameraId();
  const mjData* d = mirror_.update(world);
  applyMount(world, mirror_.data(world.renderModel()));
  *R = cameraRotation(d, cam);
  const Vec3 c(d->cam_xpos[3 * cam], d->cam_xpos[3 * cam + 1], d->cam_xpos[3 * cam + 2]);
  return renderFrame(world, d, cam, frameOptions(world, c));
}

Detection RenderedDetector::detect(const sim::World& world, double t_s) {
  Mat3 R;
  if (!takeFrame(world, &R)) {
    Detection none;
    none.t_s = t_s;
    return none;
  }
  return fromBlob(blob_, R, t_s, true);
}

Detection RenderedDetector::fromBlob(const perception::Blob& blob, const Mat3& R, double t_s, bool record) {
  Detection det;
  det.t_s = t_s;
  const double s = nominal_.scaleTo(detect_);  // detection pixels per nominal pixel
  const double area_nominal_px = blob.pixel_count / (s * s);
  if (record) {
    info_.blob_pixels = blob.pixel_count;
    info_.area_nominal_px = area_nominal_px;
  }
  if (p_.drop_border_blobs && blob.touches_border) return det;  // cut by the frame: no range
  const perception::PlaneMoments pm = perception::planeMoments(blob, detect_, R);
  const perception::TargetEstimate e = perception::estimateTarget(pm, shape_, R);
  if (!e.ok) return det;
  const Eigen::Vector2d uv = nominal_.project(e.p_cam);
  det.u_px = uv.x();
  det.v_px = uv.y();
  det.d_m = e.p_cam.norm();
  if (record) info_.d_size_m = det.d_m;
  if (!(e.p_cam.z() > p_.validity.min_depth_m)) return det;
  if (!nominal_.inImage(uv)) return det;
  if (det.d_m > p_.validity.max_range_m) return det;
  // Both the pixels seen and the area the estimated pose implies must reach the
  // minimum: rasterising a sub-pixel target can light more pixels than its area.
  const Vec3 up_cam = R.transpose() * Vec3::UnitZ();
  const double area_model = perception::apparentAreaPx(nominal_.f(), shape_.area_m2, e.p_cam, up_cam);
  if (std::min(area_nominal_px, area_model) < p_.validity.min_area_px) return det;
  det.valid = true;
  return det;
}

// Every blob of the frame as a candidate, each measured as if it were the
// target (its size-based range then is wrong for a decoy of another size). The
// simulator knows which blob is the target's: the one nearest the true target's
// projection, within the blob's own extent (+ 3 px); it goes first, as the
// Detector interface asks (for the decoy-frame count only; the flight's
// association does not look at the order). No such blob: the first candidate
// is an invalid detection (the target unseen).
void RenderedDetector::detectCandidates(const sim::World& world, double t_s, std::vector<Detection>& out) {
  out.clear();
  Detection none;
  none.t_s = t_s;
  out.push_back(none);
  Mat3 R;
  if (!takeFrame(world, &R)) return;
  const int cam = world.upCameraId();
  const mjData* d = mirror_.data(world.renderModel());
  const Vec3 c(d->cam_xpos[3 * cam], d->cam_xpos[3 * cam + 1], d->cam_xpos[3 * cam + 2]);
  perception::ImageView view = image_.view();
  if (info_.used_roi) {
    view.col0 = info_.window.col0;
    view.row0 = info_.window.row0;
    view.frame_width = detect_.width();
    view.frame_height = detect_.height();
  }
  blobs_.findAll(view, 1, all_blobs_);
  // The true target's pixel in the detection image (top-left origin).
  const Vec3 p_cam = R.transpose() * (world.targetPosition() - c);
  int target_blob = -1;
  if (p_cam.z() > 0.0) {
    const Eigen::Vector2d uv = detect_.project(p_cam);
    const double col = uv.x() + 0.5 * detect_.width(), row = uv.y() + 0.5 * detect_.height();
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < all_blobs_.size(); ++i) {
      const perception::Blob& b = all_blobs_[i];
      const double reach = 0.5 * std::hypot(b.col_max - b.col_min + 1, b.row_max - b.row_min + 1) + 3.0;
      const double dist = std::hypot(b.centroid_col - col, b.centroid_row - row);
      if (dist <= reach && dist < best) best = dist, target_blob = static_cast<int>(i);
    }
  }
  for (std::size_t i = 0; i < all_blobs_.size(); ++i) {
    const Detection det = fromBlob(all_blobs_[i], R, t_s, static_cast<int>(i) == target_blob);
    if (static_cast<int>(i) == target_blob) {
      out.front() = det;
    } else if (det.valid) {
      out.push_back(det);
    }
  }
}

}  // namespace rmpcatch::render
