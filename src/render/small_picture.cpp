#include "rmpcatch/render/small_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

namespace rmpcatch::render {

SkyLookup::SkyLookup(const mjModel* m) {
  for (int t = 0; t < m->ntex; ++t) {
    if (m->tex_type[t] != mjTEXTURE_SKYBOX) continue;
    const int w = m->tex_width[t], h = m->tex_height[t];
    const std::uint8_t* src = m->tex_rgb + m->tex_adr[t];
    const std::size_t face = static_cast<std::size_t>(3) * w * w;
    rgb_.resize(6 * face);
    // As mjr_uploadTexture: one square image is every face, a 6w-high one the
    // six faces in GL's order (+X, -X, +Y, -Y, +Z, -Z).
    if (w == h) {
      for (int f = 0; f < 6; ++f) std::memcpy(rgb_.data() + f * face, src, face);
    } else if (h == 6 * w) {
      std::memcpy(rgb_.data(), src, 6 * face);
    } else {
      rgb_.clear();
      return;
    }
    face_ = w;
    return;  // mjr_render draws the first skybox only
  }
}

void SkyLookup::colour(const double d[3], float out[3]) const {
  // mjr_render's skybox texgen: s = x, t = z, r = -y of the direction.
  const double rx = d[0], ry = d[2], rz = -d[1];
  const double ax = std::fabs(rx), ay = std::fabs(ry), az = std::fabs(rz);
  int f;
  double sc, tc, ma;
  // GL's cube-map face selection (OpenGL 4.6, table 8.19).
  if (ax >= ay && ax >= az) {
    f = rx >= 0 ? 0 : 1, ma = ax, sc = rx >= 0 ? -rz : rz, tc = -ry;
  } else if (ay >= az) {
    f = ry >= 0 ? 2 : 3, ma = ay, sc = rx, tc = ry >= 0 ? rz : -rz;
  } else {
    f = rz >= 0 ? 4 : 5, ma = az, sc = rz >= 0 ? rx : -rx, tc = -ry;
  }
  const int n = face_;
  const double u = 0.5 * (sc / ma + 1.0) * n - 0.5, v = 0.5 * (tc / ma + 1.0) * n - 0.5;
  const int u0 = std::clamp(static_cast<int>(std::floor(u)), 0, n - 1), v0 = std::clamp(static_cast<int>(std::floor(v)), 0, n - 1);
  const int u1 = std::min(u0 + 1, n - 1), v1 = std::min(v0 + 1, n - 1);
  const float fu = static_cast<float>(std::clamp(u - u0, 0.0, 1.0)), fv = static_cast<float>(std::clamp(v - v0, 0.0, 1.0));
  const std::uint8_t* face = rgb_.data() + static_cast<std::size_t>(f) * 3 * n * n;
  const std::uint8_t* p00 = face + 3 * (v0 * n + u0);
  const std::uint8_t* p01 = face + 3 * (v0 * n + u1);
  const std::uint8_t* p10 = face + 3 * (v1 * n + u0);
  const std::uint8_t* p11 = face + 3 * (v1 * n + u1);
  for (int k = 0; k < 3; ++k) {
    const float top = p00[k] + fu * (p01[k] - p00[k]);
    const float bottom = p10[k] + fu * (p11[k] - p10[k]);
    out[k] = top + fv * (bottom - top);
  }
}

SmallPicture::SmallPicture(const SmallPictureParams& params, Backend backend) : params_(params), backend_(backend) {
  if (params.size_px < 8 || params.size_px > 256) {
    throw RenderError("render: small picture side must be in [8, 256], got " + std::to_string(params.size_px));
  }
  if (params.supersample < 1 || params.supersample > 4) {
    throw RenderError("render: small picture supersampling must be in [1, 4], got " + std::to_string(params.supersample));
  }
  if (params.slices < 3 || params.stacks < 2 || params.quads < 1) {
    throw RenderError("render: small picture tessellation must have slices >= 3, stacks >= 2, quads >= 1");
  }
  // mjr_render draws a transparent geom twice (front to back, then back to
  // front) with GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA over the skybox. Over the
  // black, alpha-0 clear the pixel's alpha is A = a²(2 − a) for one layer of
  // opacity a, and the sky it would have shown weighs (1 − a)²: invert A per
  // 8-bit value (A = 0: all sky; 255: none).
  alpha_weight_.resize(256);
  for (int A = 0; A < 256; ++A) {
    const double target = A / 255.0;
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 40; ++i) {
      const double mid = 0.5 * (lo + hi);
      (mid * mid * (2.0 - mid) < target ? lo : hi) = mid;
    }
    const double a = 0.5 * (lo + hi);
    alpha_weight_[static_cast<std::size_t>(A)] = A == 0 ? 1.0f : A == 255 ? 0.0f : static_cast<float>((1 - a) * (1 - a));
  }
}

SmallPicture::~SmallPicture() {
  renderer_.reset();
  if (copy_) mj_deleteModel(copy_);
}

void SmallPicture::prepare(const mjModel* m) {
  if (m == source_ && renderer_) return;
  mjModel* copy = mj_copyModel(nullptr, m);
  if (!copy) throw RenderError("render: could not copy the model for a small picture");
  copy->vis.global.offwidth = params_.size_px * params_.supersample;
  copy->vis.global.offheight = params_.size_px * params_.supersample;
  copy->vis.quality.offsamples = 0;
  copy->vis.quality.shadowsize = 0;
  copy->vis.quality.numslices = params_.slices;
  copy->vis.quality.numstacks = params_.stacks;
  copy->vis.quality.numquads = params_.quads;
  if (!renderer_) {
    renderer_ = std::make_unique<Renderer>(copy, backend_);
  } else {
    renderer_->bind(copy);
  }
  if (copy_) mj_deleteModel(copy_);
  copy_ = copy;
  sky_ = std::make_unique<SkyLookup>(copy_);
  source_ = m;
}

namespace {
// Pixel centres at which the sky is looked up along one side of n pixels
// (every kSkyStep-th and the last), and for every pixel the node before it and
// its fraction of the way to the next.
constexpr int kSkyStep = 4;
void skyNodes(int n, std::vector<int>* nodes, std::vector<int>* index, std::vector<float>* frac) {
  nodes->clear();
  for (int p = 0; p < n - 1; p += kSkyStep) nodes->push_back(p);
  nodes->push_back(n - 1);
  index->resize(static_cast<std::size_t>(n));
  frac->resize(static_cast<std::size_t>(n));
  std::size_t j = 0;
  for (int p = 0; p < n; ++p) {
    while (j + 2 < nodes->size() && (*nodes)[j + 1] <= p) ++j;
    const int a = (*nodes)[j], b = nodes->size() > 1 ? (*nodes)[j + 1] : a;
    (*index)[static_cast<std::size_t>(p)] = static_cast<int>(j);
    (*frac)[static_cast<std::size_t>(p)] = b > a ? static_cast<float>(p - a) / static_cast<float>(b - a) : 0.0f;
  }
}
}  // namespace

void SmallPicture::draw(const mjModel* m, const mjData* d, int camera_id, std::vector<std::uint8_t>* rgb) {
  if (!m || !d) throw RenderError("render: small picture without a model or data");
  if (camera_id < 0 || camera_id >= m->ncam) throw RenderError("render: small picture of a camera the model lacks");
  prepare(m);
  const int s = params_.size_px, k = params_.supersample, n = s * k;
  RenderOptions options = RenderOptions::full();
  options.cull = true;
  options.skybox = false;  // painted below
  renderer_->renderRgba(d, fixedCamera(camera_id), n, n, options, &rgba_);
  ++pictures_;
  // Box-filter k x k down to s x s, top row first (GL's rows are bottom-up),
  // with how much sky each output pixel shows (the mean of its pixels' weights).
  rgb->resize(static_cast<std::size_t>(3) * s * s);
  sky_weight_.assign(static_cast<std::size_t>(s) * s, 0.0f);
  const int area = k * k;
  bool any_sky = false;
  for (int row = 0; row < s; ++row) {
    for (int col = 0; col < s; ++col) {
      int sum[3] = {0, 0, 0};
      float w = 0.0f;
      for (int dy = 0; dy < k; ++dy) {
        const int gl_row = n - 1 - (row * k + dy);
        const std::uint8_t* src = rgba_.data() + (static_cast<std::size_t>(gl_row) * n + col * k) * 4;
        for (int dx = 0; dx < k; ++dx, src += 4) {
          sum[0] += src[0], sum[1] += src[1], sum[2] += src[2];
          w += alpha_weight_[src[3]];
        }
      }
      const std::size_t i = static_cast<std::size_t>(row) * s + col;
      sky_weight_[i] = w / static_cast<float>(area);
      any_sky = any_sky || w > 0.0f;
      for (int q = 0; q < 3; ++q) rgb->data()[3 * i + q] = static_cast<std::uint8_t>((sum[q] + area / 2) / area);
    }
  }
  if (params_.sky && sky_->valid() && any_sky) paintSky(rgb);
}

void SmallPicture::paintSky(std::vector<std::uint8_t>* rgb) {
  const int s = params_.size_px;
  // The sky behind each output pixel: looked up at a grid of pixel centres (the
  // view's frustum as mjr_render sets it up), bilinear in between, so that a
  // smooth sky costs a few hundred look-ups; added with the pixel's weight.
  const mjvScene& scn = renderer_->scene();
  const mjvGLCamera cam = mjv_averageCamera(&scn.camera[0], &scn.camera[1]);
  const double fwd[3] = {cam.forward[0], cam.forward[1], cam.forward[2]};
  const double up[3] = {cam.up[0], cam.up[1], cam.up[2]};
  const double right[3] = {fwd[1] * up[2] - fwd[2] * up[1], fwd[2] * up[0] - fwd[0] * up[2],
                           fwd[0] * up[1] - fwd[1] * up[0]};
  const double half = 0.5 * (cam.frustum_top - cam.frustum_bottom);  // square viewport
  const double left = cam.frustum_center - half, width = 2.0 * half;
  const double top = cam.frustum_top, height = cam.frustum_top - cam.frustum_bottom;
  skyNodes(s, &nodes_, &node_index_, &node_frac_);
  const std::size_t g = nodes_.size();
  sky_grid_.resize(3 * g * g);
  for (std::size_t r = 0; r < g; ++r) {  // r: rows from the top
    const double y = top - height * (nodes_[r] + 0.5) / s;
    for (std::size_t c = 0; c < g; ++c) {
      const double x = left + width * (nodes_[c] + 0.5) / s;
      double dir[3];
      for (int q = 0; q < 3; ++q) dir[q] = fwd[q] * cam.frustum_near + right[q] * x + up[q] * y;
      sky_->colour(dir, &sky_grid_[3 * (r * g + c)]);
    }
  }
  for (int row = 0; row < s; ++row) {
    const std::size_t r0 = static_cast<std::size_t>(node_index_[static_cast<std::size_t>(row)]);
    const std::size_t r1 = std::min(r0 + 1, g - 1);
    const float fr = node_frac_[static_cast<std::size_t>(row)];
    for (int col = 0; col < s; ++col) {
      const std::size_t i = static_cast<std::size_t>(row) * s + col;
      const float w = sky_weight_[i];
      if (w == 0.0f) continue;
      const std::size_t c0 = static_cast<std::size_t>(node_index_[static_cast<std::size_t>(col)]);
      const std::size_t c1 = std::min(c0 + 1, g - 1);
      const float fc = node_frac_[static_cast<std::size_t>(col)];
      const float* a = &sky_grid_[3 * (r0 * g + c0)];
      const float* b = &sky_grid_[3 * (r0 * g + c1)];
      const float* c = &sky_grid_[3 * (r1 * g + c0)];
      const float* e = &sky_grid_[3 * (r1 * g + c1)];
      std::uint8_t* px = rgb->data() + 3 * i;
      for (int q = 0; q < 3; ++q) {
        const float lo = a[q] + fc * (b[q] - a[q]), hi = c[q] + fc * (e[q] - c[q]);
        px[q] = static_cast<std::uint8_t>(std::min(255.0f, px[q] + w * (lo + fr * (hi - lo)) + 0.5f));
      }
    }
  }
}

}  // namespace rmpcatch::render
