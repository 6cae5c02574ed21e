#include "rmpcatch/render/detector.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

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

const mjData* KinematicsMirror::update(const sim::World& world) {
  // Physics and render model share bodies, joints and mocap bodies (checked by
  // sim::CompiledScene), so the pose copies over index for index.
  const mjModel* m = world.renderModel();
  const mjData* src = world.data();
  mjData* d = data(m);
  std::memcpy(d->qpos, src->qpos, sizeof(mjtNum) * m->nq);
  std::memcpy(d->mocap_pos, src->mocap_pos, sizeof(mjtNum) * 3 * m->nmocap);
  std::memcpy(d->mocap_quat, src->mocap_quat, sizeof(mjtNum) * 4 * m->nmocap);
  d->time = src->time;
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

Detection AnalyticWorldDetector::detect(const sim::World& world, double t_s) {
  const CarrierState s = world.carrierState();
  const Vec3 target = world.targetPosition();
  Detection det = analytic_.detect(s, target, t_s);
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

// ---------------------------------------------------------------------------
// RenderedDetector

namespace {

CameraModel detectionCameraOf(const RenderedDetectorParams& p) {
  const CameraModel nominal(p.nominal);
  if (p.width_px <= 0 || p.height_px <= 0) return nominal;
  return nominal.scaled(p.width_px, p.height_px);
}

// Shifts a blob found in a window at (col0, row0) into full-image coordinates.
void offsetBlob(perception::Blob& b, int col0, int row0, int w, int h) {
  for (auto& r : b.runs) {
    r.row += row0;
    r.col0 += col0;
    r.col1 += col0;
  }
  b.col_min += col0;
  b.col_max += col0;
  b.row_min += row0;
  b.row_max += row0;
  b.centroid_col += col0;
  b.centroid_row += row0;
  b.touches_border = b.col_min == 0 || b.row_min == 0 || b.col_max == w - 1 || b.row_max == h - 1;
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
  have_last_ = false;
  if (p_.calibrate) calibrate(world);
}

bool RenderedDetector::findInRender(const mjData* d, int cam_id, const RenderOptions& opt, const Roi* roi) {
  renderer_.render(d, fixedCamera(cam_id), detect_.width(), detect_.height(), opt, &image_, nullptr, roi);
  blob_ = blobs_.find(image_.view());
  if (!blob_.found) return false;
  if (roi) {
    const bool inner_edge = (blob_.col_min == 0 && roi->col0 > 0) || (blob_.row_min == 0 && roi->row0 > 0) ||
                            (blob_.col_max == roi->width - 1 && roi->col0 + roi->width < detect_.width()) ||
                            (blob_.row_max == roi->height - 1 && roi->row0 + roi->height < detect_.height());
    offsetBlob(blob_, roi->col0, roi->row0, detect_.width(), detect_.height());
    if (inner_edge) return false;  // cut by the window: not trustworthy
  }
  return true;
}

Roi RenderedDetector::roiAroundLast() const {
  const int w = detect_.width(), h = detect_.height();
  const int span = std::max(blob_.col_max - blob_.col_min + 1, blob_.row_max - blob_.row_min + 1);
  const int side_w = std::min(w, std::max(p_.roi_size_px, 3 * span));
  const int side_h = std::min(h, std::max(p_.roi_size_px, 3 * span));
  Roi r;
  r.width = side_w;
  r.height = side_h;
  r.col0 = std::clamp(static_cast<int>(std::lround(blob_.centroid_col - 0.5 * side_w)), 0, w - side_w);
  r.row0 = std::clamp(static_cast<int>(std::lround(blob_.centroid_row - 0.5 * side_h)), 0, h - side_h);
  return r;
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
  if (!findInRender(d, cam_id, opt, nullptr)) return {};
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
  have_last_ = false;
}

Detection RenderedDetector::detect(const sim::World& world, double t_s) {
  bindModel(world);
  info_ = RenderedFrameInfo{};
  Detection det;
  det.t_s = t_s;
  const int cam = world.upCameraId();
  const mjData* d = mirror_.update(world);
  const Mat3 R = cameraRotation(d, cam);
  const Vec3 c(d->cam_xpos[3 * cam], d->cam_xpos[3 * cam + 1], d->cam_xpos[3 * cam + 2]);

  RenderOptions opt = RenderOptions::full();
  if (p_.hide_non_target) {
    opt = RenderOptions::targetOnly();
    info_.rendered_terrain = terrainMayOcclude(world, c, world.targetPosition());
    opt.geom_groups[0] = info_.rendered_terrain;
  } else {
    info_.rendered_terrain = true;
  }

  bool found = false;
  if (p_.roi && have_last_) {
    const Roi roi = roiAroundLast();
    found = findInRender(d, cam, opt, &roi);
    info_.used_roi = found;
  }
  if (!found) found = findInRender(d, cam, opt, nullptr);
  have_last_ = false;
  if (!found) return det;

  const perception::PlaneMoments pm = perception::planeMoments(blob_, detect_, R);
  const perception::TargetEstimate e = perception::estimateTarget(pm, shape_, R);
  const double s = nominal_.scaleTo(detect_);  // detection pixels per nominal pixel
  info_.blob_pixels = blob_.pixel_count;
  info_.area_nominal_px = blob_.pixel_count / (s * s);
  if (!e.ok) return det;
  const Eigen::Vector2d uv = nominal_.project(e.p_cam);
  det.u_px = uv.x();
  det.v_px = uv.y();
  det.d_m = e.p_cam.norm();
  info_.d_size_m = det.d_m;
  have_last_ = true;  // even if invalid below: the blob is where to look next
  if (!(e.p_cam.z() > p_.validity.min_depth_m)) return det;
  if (!nominal_.inImage(uv)) return det;
  if (det.d_m > p_.validity.max_range_m) return det;
  // Both the pixels seen and the area the estimated pose implies must reach the
  // minimum: rasterising a sub-pixel target can light more pixels than its area.
  const Vec3 up_cam = R.transpose() * Vec3::UnitZ();
  const double area_model = perception::apparentAreaPx(nominal_.f(), shape_.area_m2, e.p_cam, up_cam);
  if (std::min(info_.area_nominal_px, area_model) < p_.validity.min_area_px) return det;
  det.valid = true;
  return det;
}

}  // namespace rmpcatch::render
