#include "rmpcatch/render/renderer.hpp"

#include <GL/osmesa.h>

#include <algorithm>
#include <cstring>
#include <string>

#include "rmpcatch/sim/world.hpp"

namespace rmpcatch::render {

namespace {

// FNV-1a over raw bytes.
struct Hasher {
  std::uint64_t h = 1469598103934665603ULL;
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ULL;
  }
  template <class T>
  void value(const T& v) { bytes(&v, sizeof v); }
};

// Every window-system buffer is unused: MuJoCo draws into its off-screen FBO.
constexpr int kWindowSize = 16;

}  // namespace

void Image::toTopDown() {
  if (!bottom_up) return;
  const std::size_t stride = static_cast<std::size_t>(3 * width);
  std::vector<std::uint8_t> tmp(stride);
  for (int r = 0; r < height / 2; ++r) {
    std::uint8_t* a = rgb.data() + stride * r;
    std::uint8_t* b = rgb.data() + stride * (height - 1 - r);
    std::memcpy(tmp.data(), a, stride);
    std::memcpy(a, b, stride);
    std::memcpy(b, tmp.data(), stride);
  }
  bottom_up = false;
}

RenderOptions RenderOptions::targetOnly() {
  RenderOptions o;
  o.geom_groups.fill(false);
  o.geom_groups[2] = true;
  o.skybox = false;
  return o;
}

mjvCamera fixedCamera(int camera_id) {
  mjvCamera c;
  mjv_defaultCamera(&c);
  c.type = mjCAMERA_FIXED;
  c.fixedcamid = camera_id;
  return c;
}

mjvCamera trackingCamera(int body_id, double distance_m, double azimuth_deg, double elevation_deg) {
  mjvCamera c;
  mjv_defaultCamera(&c);
  c.type = mjCAMERA_TRACKING;
  c.trackbodyid = body_id;
  c.distance = distance_m;
  c.azimuth = azimuth_deg;
  c.elevation = elevation_deg;
  return c;
}

Renderer::Renderer(const mjModel* m) {
  if (!m) throw RenderError("render: no model");
  sim::installMujocoHandlers();
  // Compatibility profile (NOTES: a core profile lacks what MuJoCo 2.2.2 needs).
  osmesa_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!osmesa_) throw RenderError("render: OSMesaCreateContextExt failed (is libOSMesa installed?)");
  window_buffer_.assign(static_cast<std::size_t>(4 * kWindowSize * kWindowSize), 0);
  makeCurrent();
  mjr_defaultContext(&con_);
  mjv_defaultScene(&scn_);
  m_ = m;
  makeGlContext();
}

Renderer::~Renderer() {
  if (osmesa_) {
    makeCurrent();
    freeGlContext();
    OSMesaDestroyContext(static_cast<OSMesaContext>(osmesa_));
  }
}

void Renderer::makeCurrent() {
  auto* ctx = static_cast<OSMesaContext>(osmesa_);
  if (OSMesaGetCurrentContext() == ctx) return;
  if (!OSMesaMakeCurrent(ctx, window_buffer_.data(), GL_UNSIGNED_BYTE, kWindowSize, kWindowSize)) {
    throw RenderError("render: OSMesaMakeCurrent failed");
  }
}

void Renderer::makeGlContext() {
  mjr_makeContext(m_, &con_, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  if (con_.currentBuffer != mjFB_OFFSCREEN) throw RenderError("render: off-screen framebuffer not available");
  mjv_makeScene(m_, &scn_, 2000);
  scene_made_ = true;
  asset_hash_ = assetHash(m_);
}

void Renderer::freeGlContext() {
  if (scene_made_) mjv_freeScene(&scn_);
  scene_made_ = false;
  mjr_freeContext(&con_);
}

std::uint64_t Renderer::assetHash(const mjModel* m) const {
  // What mjr_makeContext uploads besides height-field data: textures, meshes,
  // skins, height-field sizes, and the buffer settings.
  Hasher h;
  h.value(m->ntex);
  h.bytes(m->tex_width, sizeof(int) * m->ntex);
  h.bytes(m->tex_height, sizeof(int) * m->ntex);
  h.bytes(m->tex_type, sizeof(int) * m->ntex);
  h.bytes(m->tex_rgb, static_cast<std::size_t>(m->ntexdata));
  h.value(m->nmesh);
  h.bytes(m->mesh_vertnum, sizeof(int) * m->nmesh);
  h.bytes(m->mesh_facenum, sizeof(int) * m->nmesh);
  h.bytes(m->mesh_vert, sizeof(float) * 3 * m->nmeshvert);
  h.value(m->nskin);
  h.value(m->nhfield);
  h.bytes(m->hfield_nrow, sizeof(int) * m->nhfield);
  h.bytes(m->hfield_ncol, sizeof(int) * m->nhfield);
  h.bytes(m->hfield_size, sizeof(mjtNum) * 4 * m->nhfield);
  // Plane grids are display lists in plane order, sized by the plane and its
  // texture repeat, clipped at zfar (sim::CompiledScene's physics model keeps
  // every plane, so a context made from it serves the render model).
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_type[g] != mjGEOM_PLANE) continue;
    h.bytes(m->geom_size + 3 * g, sizeof(mjtNum) * 3);
    const int mat = m->geom_matid[g];
    h.value(mat);
    if (mat >= 0) h.bytes(m->mat_texrepeat + 2 * mat, sizeof(float) * 2);
  }
  h.value(m->stat.extent);
  h.value(m->vis.map.zfar);
  h.value(m->vis.quality.shadowsize);
  h.value(m->vis.quality.offsamples);
  return h.h;
}

bool Renderer::bind(const mjModel* m) {
  if (!m) throw RenderError("render: no model");
  makeCurrent();
  const bool fits = m->vis.global.offwidth <= con_.offWidth && m->vis.global.offheight <= con_.offHeight;
  if (fits && assetHash(m) == asset_hash_) {
    m_ = m;
    // Same scene, possibly other terrain heights (NOTES: without the upload the
    // picture shows the old terrain).
    uploadHeightFields();
    return true;
  }
  freeGlContext();
  mjr_defaultContext(&con_);
  mjv_defaultScene(&scn_);
  m_ = m;
  makeGlContext();
  return false;
}

void Renderer::uploadHeightFields() {
  makeCurrent();
  for (int i = 0; i < m_->nhfield; ++i) mjr_uploadHField(m_, &con_, i);
}

void Renderer::render(const mjData* d, const mjvCamera& camera, int width, int height, const RenderOptions& options,
                      Image* rgb, DepthImage* depth, const Roi* roi) {
  if (width <= 0 || height <= 0) throw RenderError("render: image size must be positive");
  const int vw = roi ? roi->width : width;
  const int vh = roi ? roi->height : height;
  if (vw > con_.offWidth || vh > con_.offHeight || (!roi && (width > con_.offWidth || height > con_.offHeight))) {
    throw RenderError("render: " + std::to_string(vw) + "x" + std::to_string(vh) +
                      " exceeds the off-screen buffer " + std::to_string(con_.offWidth) + "x" +
                      std::to_string(con_.offHeight) +
                      " (raise sim::WorldParams::offscreen_width_px/height_px)");
  }
  if (roi && (roi->width <= 0 || roi->height <= 0 || roi->col0 < 0 || roi->row0 < 0 ||
              roi->col0 + roi->width > width || roi->row0 + roi->height > height)) {
    throw RenderError("render: region of interest outside the image");
  }
  makeCurrent();
  mjvOption opt;
  mjv_defaultOption(&opt);
  for (int g = 0; g < mjNGROUP; ++g) {
    opt.geomgroup[g] = options.geom_groups[static_cast<std::size_t>(g)] ? 1 : 0;
    opt.sitegroup[g] = options.sites ? 1 : 0;
  }
  mjvCamera cam = camera;
  // mjv_updateScene only reads mjData (its pointer is not const in 2.2.2).
  mjv_updateScene(m_, const_cast<mjData*>(d), &opt, nullptr, &cam, mjCAT_ALL, &scn_);
  scn_.flags[mjRND_SKYBOX] = options.skybox;
  scn_.flags[mjRND_SHADOW] = options.shadows;
  scn_.flags[mjRND_REFLECTION] = options.reflections;
  if (roi) {
    // NOTES: region-of-interest frustum, set on both eyes (mono averages them).
    // s = near / f in frustum units per pixel of the full w x h image.
    for (int e = 0; e < 2; ++e) {
      mjvGLCamera& c = scn_.camera[e];
      const double s = 2.0 * c.frustum_top / height;
      c.frustum_center = static_cast<float>((roi->col0 + 0.5 * roi->width - 0.5 * width) * s);
      c.frustum_top = static_cast<float>((0.5 * height - roi->row0) * s);
      c.frustum_bottom = static_cast<float>((0.5 * height - roi->row0 - roi->height) * s);
    }
  }
  const mjrRect viewport{0, 0, vw, vh};
  mjr_render(viewport, &scn_, &con_);
  if (rgb) {
    rgb->width = vw;
    rgb->height = vh;
    rgb->bottom_up = true;
    rgb->rgb.resize(static_cast<std::size_t>(3 * vw * vh));
  }
  float* raw = nullptr;
  if (depth) {
    depth_raw_.resize(static_cast<std::size_t>(vw * vh));
    raw = depth_raw_.data();
  }
  mjr_readPixels(rgb ? rgb->rgb.data() : nullptr, raw, viewport, &con_);
  if (depth) {
    toMetricDepth(vw, vh, depth);
  }
}

void Renderer::readDepth(int left, int bottom, int width, int height, DepthImage* depth) {
  makeCurrent();
  depth_raw_.resize(static_cast<std::size_t>(width * height));
  mjr_readPixels(nullptr, depth_raw_.data(), mjrRect{left, bottom, width, height}, &con_);
  toMetricDepth(width, height, depth);
}

void Renderer::toMetricDepth(int width, int height, DepthImage* depth) const {
  // NOTES: window depth d → distance along the optical axis.
  depth->width = width;
  depth->height = height;
  depth->bottom_up = true;
  depth->z_m.resize(depth_raw_.size());
  const double zn = m_->vis.map.znear * m_->stat.extent;
  const double zf = m_->vis.map.zfar * m_->stat.extent;
  for (std::size_t i = 0; i < depth_raw_.size(); ++i) {
    depth->z_m[i] = static_cast<float>(zn * zf / (zf - depth_raw_[i] * (zf - zn)));
  }
}

}  // namespace rmpcatch::render
