#include "rmpcatch/render/renderer.hpp"

// Types and enums only: the renderer's own GL calls go through GlFunctions,
// loaded from the context's platform (NOTES: never link OpenGL::GL).
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <chrono>
#include <cmath>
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

}  // namespace

// The GL calls the renderer makes itself (MuJoCo loads its own): from the
// context's GetProcAddress, so they reach whichever backend drew.
struct Renderer::GlFunctions {
  void(APIENTRY* genTextures)(GLsizei, GLuint*) = nullptr;
  PFNGLGENFRAMEBUFFERSPROC genFramebuffers = nullptr;
  PFNGLGENRENDERBUFFERSPROC genRenderbuffers = nullptr;
  PFNGLBINDRENDERBUFFERPROC bindRenderbuffer = nullptr;
  PFNGLRENDERBUFFERSTORAGEPROC renderbufferStorage = nullptr;
  PFNGLBINDFRAMEBUFFERPROC bindFramebuffer = nullptr;
  PFNGLFRAMEBUFFERRENDERBUFFERPROC framebufferRenderbuffer = nullptr;
  PFNGLCHECKFRAMEBUFFERSTATUSPROC checkFramebufferStatus = nullptr;
  PFNGLDELETEFRAMEBUFFERSPROC deleteFramebuffers = nullptr;
  PFNGLDELETERENDERBUFFERSPROC deleteRenderbuffers = nullptr;
  void(APIENTRY* drawBuffer)(GLenum) = nullptr;
  void(APIENTRY* readBuffer)(GLenum) = nullptr;
  void(APIENTRY* getIntegerv)(GLenum, GLint*) = nullptr;
  void(APIENTRY* pixelStorei)(GLenum, GLint) = nullptr;
  void(APIENTRY* readPixels)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*) = nullptr;

  explicit GlFunctions(const GlContext& c) {
    load(c, &genTextures, "glGenTextures");
    load(c, &genFramebuffers, "glGenFramebuffers");
    load(c, &genRenderbuffers, "glGenRenderbuffers");
    load(c, &bindRenderbuffer, "glBindRenderbuffer");
    load(c, &renderbufferStorage, "glRenderbufferStorage");
    load(c, &bindFramebuffer, "glBindFramebuffer");
    load(c, &framebufferRenderbuffer, "glFramebufferRenderbuffer");
    load(c, &checkFramebufferStatus, "glCheckFramebufferStatus");
    load(c, &deleteFramebuffers, "glDeleteFramebuffers");
    load(c, &deleteRenderbuffers, "glDeleteRenderbuffers");
    load(c, &drawBuffer, "glDrawBuffer");
    load(c, &readBuffer, "glReadBuffer");
    load(c, &getIntegerv, "glGetIntegerv");
    load(c, &pixelStorei, "glPixelStorei");
    load(c, &readPixels, "glReadPixels");
  }
  template <class F>
  static void load(const GlContext& c, F* f, const char* name) {
    *f = reinterpret_cast<F>(c.procAddress(name));
    if (!*f) throw RenderError(std::string("render: ") + backendName(c.backend()) + " has no " + name);
  }
};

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

Renderer::Renderer(const mjModel* m, Backend backend, TextureUpload textures) : texture_upload_(textures) {
  if (!m) throw RenderError("render: no model");
  sim::installMujocoHandlers();
  gl_ = render::makeGlContext(backend);
  fn_ = std::make_unique<GlFunctions>(*gl_);
  makeCurrent();
  mjr_defaultContext(&con_);
  mjv_defaultScene(&scn_);
  m_ = m;
  makeGlContext();
}

Renderer::~Renderer() {
  if (gl_) {
    makeCurrent();
    freeGlContext();
    gl_.reset();  // after MuJoCo's objects, which need it current
  }
}

void Renderer::makeCurrent() { gl_->makeCurrent(); }

void Renderer::makeGlContext() {
  // mjr_makeContext uploads textures only through its texture step (ntex of
  // them, con.ntexture = ntex): given a shallow copy of the model without
  // textures it makes everything else alike, and uploadTextures() does that
  // step later, as MuJoCo does it.
  mjModel untextured = *m_;
  untextured.ntex = 0;
  mjr_makeContext(texture_upload_ == TextureUpload::kAtOnce ? m_ : &untextured, &con_, mjFONTSCALE_100);
  textures_uploaded_ = texture_upload_ == TextureUpload::kAtOnce || m_->ntex == 0;
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  if (con_.currentBuffer != mjFB_OFFSCREEN) throw RenderError("render: off-screen framebuffer not available");
  mjv_makeScene(m_, &scn_, 2000);
  scene_made_ = true;
  asset_hash_ = assetHash(m_);
}

void Renderer::uploadTexturesIfDrawn() {
  if (textures_uploaded_) return;
  // mjr_render samples a texture only for a geom (or skin) with one and for the
  // sky box; reflections and shadows draw the same geoms again.
  bool drawn = scn_.flags[mjRND_SKYBOX] != 0 || scn_.nskin > 0;
  for (int i = 0; i < scn_.ngeom && !drawn; ++i) drawn = scn_.geoms[i].texid >= 0;
  if (drawn) uploadTextures();
}

void Renderer::uploadTextures() {
  // MuJoCo 2.2.2's makeTexture: names, types, then each texture's upload.
  constexpr int kMax = static_cast<int>(sizeof con_.texture / sizeof con_.texture[0]);
  if (m_->ntex > kMax) throw RenderError("render: more than " + std::to_string(kMax) + " textures");
  con_.ntexture = m_->ntex;
  fn_->genTextures(m_->ntex, con_.texture);
  for (int i = 0; i < m_->ntex; ++i) {
    con_.textureType[i] = m_->tex_type[i];
    mjr_uploadTexture(m_, &con_, i);
  }
  textures_uploaded_ = true;
}

void Renderer::freeGlContext() {
  freeWindowBuffers();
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

namespace {

// The colour every pixel of the scene's geoms is drawn in when that colour is
// exact whatever the lighting: opaque, untextured, non-specular geoms whose
// every channel is either 0 (then ambient, diffuse and emission terms are all
// 0 x something) or saturated by the emission alone (rgba * emission >= 1, so
// the lit sum clamps to 1). Red must be saturated (the window buffer keeps only
// red). False when some geom does not qualify.
bool flatEmissiveColour(const mjvScene& scn, std::array<std::uint8_t, 3>* colour) {
  if (scn.ngeom == 0) return false;
  std::array<std::uint8_t, 3> c{};
  for (int i = 0; i < scn.ngeom; ++i) {
    const mjvGeom& g = scn.geoms[i];
    if (g.type == mjGEOM_PLANE || g.type == mjGEOM_HFIELD || g.type == mjGEOM_LINE || g.texid >= 0 ||
        g.rgba[3] < 1.0f || g.specular != 0.0f || g.reflectance != 0.0f || g.label[0] != '\0') {
      return false;
    }
    std::array<std::uint8_t, 3> gc{};
    for (int k = 0; k < 3; ++k) {
      if (g.rgba[k] == 0.0f) gc[k] = 0;
      else if (g.rgba[k] * g.emission >= 1.0f) gc[k] = 255;
      else return false;
    }
    if (gc[0] != 255 || (i > 0 && gc != c)) return false;
    c = gc;
  }
  *colour = c;
  return true;
}

}  // namespace

Renderer::WindowBuffer& Renderer::windowBuffer(int width, int height) {
  // Sizes rounded up to 256 px steps: a handful of buffers serve every window.
  const int w = ((width + 255) / 256) * 256;
  const int h = ((height + 255) / 256) * 256;
  for (WindowBuffer& b : window_fbos_) {
    if (b.width == w && b.height == h) return b;
  }
  WindowBuffer b;
  b.width = w;
  b.height = h;
  fn_->genFramebuffers(1, &b.fbo);
  fn_->genRenderbuffers(1, &b.colour);
  fn_->bindRenderbuffer(GL_RENDERBUFFER, b.colour);
  fn_->renderbufferStorage(GL_RENDERBUFFER, GL_R8, w, h);
  fn_->bindFramebuffer(GL_FRAMEBUFFER, b.fbo);
  fn_->framebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, b.colour);
  const GLenum status = fn_->checkFramebufferStatus(GL_FRAMEBUFFER);
  mjr_restoreBuffer(&con_);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    fn_->deleteFramebuffers(1, &b.fbo);
    fn_->deleteRenderbuffers(1, &b.colour);
    throw RenderError("render: window framebuffer incomplete (status " + std::to_string(status) + ")");
  }
  window_fbos_.push_back(b);
  return window_fbos_.back();
}

void Renderer::freeWindowBuffers() {
  for (WindowBuffer& b : window_fbos_) {
    fn_->deleteFramebuffers(1, &b.fbo);
    fn_->deleteRenderbuffers(1, &b.colour);
  }
  window_fbos_.clear();
}

namespace {

// The view frustum of the scene's (mono-averaged) camera for a width x height
// viewport, as mjr_render sets it up: glFrustum(center ± halfwidth, bottom,
// top, near, far) with halfwidth = aspect · (top − bottom)/2, looking along
// `forward` with `up`, in world coordinates.
struct Frustum {
  std::array<double, 3> pos{}, fwd{}, up{}, right{};
  double near = 0, far = 0, left = 0, rightx = 0, bottom = 0, top = 0;  // at the near plane

  Frustum(const mjvScene& scn, int width, int height) {
    const mjvGLCamera cam = mjv_averageCamera(&scn.camera[0], &scn.camera[1]);
    for (int k = 0; k < 3; ++k) pos[k] = cam.pos[k], fwd[k] = cam.forward[k], up[k] = cam.up[k];
    right = {fwd[1] * up[2] - fwd[2] * up[1], fwd[2] * up[0] - fwd[0] * up[2], fwd[0] * up[1] - fwd[1] * up[0]};
    const double half = 0.5 * static_cast<double>(width) / height * (cam.frustum_top - cam.frustum_bottom);
    near = cam.frustum_near, far = cam.frustum_far;
    left = cam.frustum_center - half, rightx = cam.frustum_center + half;
    bottom = cam.frustum_bottom, top = cam.frustum_top;
  }
  // A world point in camera coordinates: x right, y up, z along the view.
  std::array<double, 3> local(const float* p) const {
    const double d[3] = {p[0] - pos[0], p[1] - pos[1], p[2] - pos[2]};
    auto dot = [&d](const std::array<double, 3>& a) { return d[0] * a[0] + d[1] * a[1] + d[2] * a[2]; };
    return {dot(right), dot(up), dot(fwd)};
  }
  // True when a sphere (centre, radius) lies wholly outside one of the six planes.
  bool sphereOutside(const float* centre, double radius) const {
    const std::array<double, 3> c = local(centre);
    if (c[2] < near - radius || c[2] > far + radius) return true;
    // Side planes through the eye: n·(x, z) >= 0 inside, n normalised.
    auto out = [radius](double a, double b, double x, double z) { return (a * x + b * z) / std::hypot(a, b) < -radius; };
    return out(near, -left, c[0], c[2]) || out(-near, rightx, c[0], c[2]) || out(near, -bottom, c[1], c[2]) ||
           out(-near, top, c[1], c[2]);
  }
  // True when the infinite plane through `point` with `normal` misses the
  // frustum: all eight corners lie strictly on one side of it.
  bool planeMisses(const float* point, const float* normal, double margin) const {
    int above = 0, below = 0;
    for (double z : {near, far}) {
      const double s = z / near;
      for (double x : {left * s, rightx * s}) {
        for (double y : {bottom * s, top * s}) {
          double side = 0;
          for (int k = 0; k < 3; ++k) side += (pos[k] + fwd[k] * z + right[k] * x + up[k] * y - point[k]) * normal[k];
          above += side > margin;
          below += side < -margin;
        }
      }
    }
    return above == 8 || below == 8;
  }
};

// The radius of a sphere about the geom's frame holding all of it: geom_rbound,
// except for a height field, whose geom_rbound does not cover the heights
// filled in at run time (tested: culling by it removed visible terrain); its
// box (radius_x, radius_y, elevation_z above and base_z below the frame) instead.
double boundingRadius(const mjModel* m, const mjvGeom& g) {
  const int id = g.objid;
  if (g.type == mjGEOM_HFIELD && m->geom_dataid[id] >= 0) {
    const mjtNum* s = m->hfield_size + 4 * m->geom_dataid[id];
    return std::sqrt(s[0] * s[0] + s[1] * s[1] + std::pow(std::max(s[2], s[3]), 2));
  }
  return m->geom_rbound[id];
}

// Removes the model geoms that cannot reach the viewport (their bounding
// sphere, geom_rbound about the geom's frame, outside the frustum; a plane
// missing it altogether), keeping the order of the rest. Decoration geoms
// (not model geoms) are kept. No fragment of a removed geom would have landed
// in the picture, so without shadows and reflections the pixels are the same.
int cullOutsideFrustum(const mjModel* m, mjvScene* scn, int width, int height) {
  const Frustum f(*scn, width, height);
  int kept = 0;
  for (int i = 0; i < scn->ngeom; ++i) {
    const mjvGeom& g = scn->geoms[i];
    bool outside = false;
    if (g.objtype == mjOBJ_GEOM && g.objid >= 0 && g.objid < m->ngeom) {
      const double dist = std::sqrt(std::pow(g.pos[0] - f.pos[0], 2) + std::pow(g.pos[1] - f.pos[1], 2) +
                                    std::pow(g.pos[2] - f.pos[2], 2));
      const double margin = 1e-3 + 1e-4 * dist;  // float rounding in the GL transform, with room to spare
      if (g.type == mjGEOM_PLANE) {
        const float normal[3] = {g.mat[2], g.mat[5], g.mat[8]};  // the geom frame's z axis
        outside = f.planeMisses(g.pos, normal, margin);
      } else {
        outside = f.sphereOutside(g.pos, boundingRadius(m, g) + margin);
      }
    }
    if (!outside) scn->geoms[kept++] = g;
  }
  const int removed = scn->ngeom - kept;
  scn->ngeom = kept;
  return removed;
}

}  // namespace

void Renderer::checkRenderArgs(int width, int height, const Roi* roi) const {
  if (width <= 0 || height <= 0) throw RenderError("render: image size must be positive");
  if (width > con_.offWidth || height > con_.offHeight) {
    throw RenderError("render: " + std::to_string(width) + "x" + std::to_string(height) +
                      " exceeds the off-screen buffer " + std::to_string(con_.offWidth) + "x" +
                      std::to_string(con_.offHeight) +
                      " (raise sim::WorldParams::offscreen_width_px/height_px)");
  }
  if (roi && (roi->width <= 0 || roi->height <= 0 || roi->col0 < 0 || roi->row0 < 0 ||
              roi->col0 + roi->width > width || roi->row0 + roi->height > height)) {
    throw RenderError("render: region of interest outside the image");
  }
}

void Renderer::updateScene(const mjData* d, const mjvCamera& camera, int width, int height,
                           const RenderOptions& options) {
  mjvOption opt;
  mjv_defaultOption(&opt);
  for (int g = 0; g < mjNGROUP; ++g) {
    opt.geomgroup[g] = options.geom_groups[static_cast<std::size_t>(g)] ? 1 : 0;
    opt.sitegroup[g] = options.sites ? 1 : 0;
  }
  mjvCamera cam = camera;
  // mjv_updateScene only reads mjData (its pointer is not const in 2.2.2).
  mjv_updateScene(m_, const_cast<mjData*>(d), &opt, nullptr, &cam, mjCAT_ALL, &scn_);
  if (options.decorate) options.decorate(&scn_);
  scn_.flags[mjRND_SKYBOX] = options.skybox;
  scn_.flags[mjRND_SHADOW] = options.shadows;
  scn_.flags[mjRND_REFLECTION] = options.reflections;
  uploadTexturesIfDrawn();
  // Culling is exact only where nothing off screen shows: no shadows, no reflections.
  last_culled_ = options.cull && !options.shadows && !options.reflections ? cullOutsideFrustum(m_, &scn_, width, height)
                                                                          : 0;
}

void Renderer::drawWindowFast(int width, int height, int gl_left, int gl_bottom, int vw, int vh,
                              const std::array<std::uint8_t, 3>& flat, Image* rgb, double* drawn_s) {
  const WindowBuffer& b = windowBuffer(gl_left + vw, gl_bottom + vh);
  fn_->bindFramebuffer(GL_FRAMEBUFFER, b.fbo);
  fn_->drawBuffer(GL_COLOR_ATTACHMENT0);
  mjr_render(mjrRect{0, 0, width, height}, &scn_, &con_);  // ends by re-binding MuJoCo's buffer
  if (drawn_s) *drawn_s = finishForProfile();
  rgb->width = vw;
  rgb->height = vh;
  rgb->bottom_up = true;
  red_.resize(static_cast<std::size_t>(vw * vh));
  rgb->rgb.resize(static_cast<std::size_t>(3 * vw * vh));
  readColour(b.fbo, gl_left, gl_bottom, vw, vh, GL_RED, red_.data());
  std::uint8_t* out = rgb->rgb.data();
  for (std::size_t i = 0; i < red_.size(); ++i, out += 3) {
    if (red_[i]) {
      out[0] = flat[0];
      out[1] = flat[1];
      out[2] = flat[2];
    } else {
      out[0] = out[1] = out[2] = 0;
    }
  }
}

void Renderer::drawAndRead(int width, int height, int gl_left, int gl_bottom, int vw, int vh, Image* rgb,
                           DepthImage* depth, double* drawn_s) {
  mjr_render(mjrRect{0, 0, width, height}, &scn_, &con_);
  if (drawn_s) *drawn_s = finishForProfile();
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
  mjr_readPixels(rgb ? rgb->rgb.data() : nullptr, raw, mjrRect{gl_left, gl_bottom, vw, vh}, &con_);
}

double Renderer::finishForProfile() {
  mjr_finish();
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void Renderer::render(const mjData* d, const mjvCamera& camera, int width, int height, const RenderOptions& options,
                      Image* rgb, DepthImage* depth, const Roi* roi) {
  checkRenderArgs(width, height, roi);
  const int vw = roi ? roi->width : width;
  const int vh = roi ? roi->height : height;
  makeCurrent();
  const bool prof = profile_.enabled;
  auto now = [] { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); };
  const double t0 = prof ? now() : 0.0;
  updateScene(d, camera, width, height, options);
  // A window is drawn with the full image's viewport and projection, so every
  // vertex lands on the same (fixed-point) window coordinates and each pixel of
  // the window is the full render's pixel, bit for bit; only the rectangle read
  // back, and (fast path) the buffer drawn into, are smaller. GL's origin is the
  // bottom-left corner: the window's rows [row0, row0 + h) from the top are GL
  // rows [height - row0 - h, height - row0).
  const int gl_left = roi ? roi->col0 : 0;
  const int gl_bottom = roi ? height - roi->row0 - roi->height : 0;
  std::array<std::uint8_t, 3> flat{};
  // Fast path: a window of a picture in one exact flat colour (the detector's
  // target-only frame) is drawn into a one-channel buffer without depth that
  // reaches just past the window: the clear and the rasterisation cover that
  // buffer, not the full image. With one colour the depth test cannot change a
  // pixel (the first fragment colours it, later ones repaint the same colour),
  // and red alone tells the colour from the black background.
  const bool fast = roi && !depth && rgb && !options.skybox && !options.shadows && !options.reflections &&
                    flatEmissiveColour(scn_, &flat);
  const double t1 = prof ? now() : 0.0;
  double t2 = 0.0;
  if (fast) {
    drawWindowFast(width, height, gl_left, gl_bottom, vw, vh, flat, rgb, prof ? &t2 : nullptr);
  } else {
    drawAndRead(width, height, gl_left, gl_bottom, vw, vh, rgb, depth, prof ? &t2 : nullptr);
  }
  last_fast_ = fast;
  if (prof) {
    ++profile_.frames;
    profile_.fast_frames += fast ? 1 : 0;
    profile_.scene_s += t1 - t0;
    profile_.draw_s += t2 - t1;
    profile_.readback_s += now() - t2;
    profile_.pixels += static_cast<long>(vw) * vh;
    profile_.culled_geoms += last_culled_;
  }
  if (depth) {
    toMetricDepth(vw, vh, depth);
  }
}

void Renderer::renderRgba(const mjData* d, const mjvCamera& camera, int width, int height,
                          const RenderOptions& options, std::vector<std::uint8_t>* rgba) {
  checkRenderArgs(width, height, nullptr);
  if (con_.offSamples > 0) {
    throw RenderError("render: an RGBA read-back needs a context without multisampling (offsamples 0), got " +
                      std::to_string(con_.offSamples));
  }
  makeCurrent();
  updateScene(d, camera, width, height, options);
  mjr_render(mjrRect{0, 0, width, height}, &scn_, &con_);
  rgba->resize(static_cast<std::size_t>(4) * static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  readColour(con_.offFBO, 0, 0, width, height, GL_RGBA, rgba->data());
}

void Renderer::readColour(unsigned fbo, int left, int bottom, int width, int height, unsigned format, void* out) {
  GLint pack = 4;
  fn_->getIntegerv(GL_PACK_ALIGNMENT, &pack);
  fn_->pixelStorei(GL_PACK_ALIGNMENT, 1);
  fn_->bindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
  fn_->readBuffer(GL_COLOR_ATTACHMENT0);
  fn_->readPixels(left, bottom, width, height, format, GL_UNSIGNED_BYTE, out);
  fn_->pixelStorei(GL_PACK_ALIGNMENT, pack);
  mjr_restoreBuffer(&con_);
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
