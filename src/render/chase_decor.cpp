// The chase video's decorations: trails (scene geoms), the upward camera's
// inset and the telemetry strip (pixels). All integer or fixed-order double
// arithmetic, so a video stays byte-identical run to run.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "rmpcatch/render/video.hpp"

namespace rmpcatch::render {

void addTrails(mjvScene* scn, const std::vector<Trail>& trails) {
  for (const Trail& t : trails) {
    const std::size_t n = t.points_world.size();
    if (n < 2) continue;
    // Newest segments first while there is room; drawn order does not matter (opaque).
    for (std::size_t i = n - 1; i >= 1; --i) {
      if (scn->ngeom >= scn->maxgeom) return;
      const Vec3& a = t.points_world[i - 1];
      const Vec3& b = t.points_world[i];
      if ((b - a).squaredNorm() < 1e-12) continue;
      mjvGeom* g = scn->geoms + scn->ngeom;
      mjv_initGeom(g, mjGEOM_CAPSULE, nullptr, nullptr, nullptr, t.rgba);
      mjv_makeConnector(g, mjGEOM_CAPSULE, t.radius_m, a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
      g->emission = 0.5f;
      g->category = mjCAT_DECOR;
      g->objtype = mjOBJ_UNKNOWN;
      g->objid = -1;
      g->segid = scn->ngeom;
      ++scn->ngeom;
    }
  }
}

namespace {

std::uint8_t* pixel(Image& f, int x, int y) {
  const int row = f.bottom_up ? f.height - 1 - y : y;
  return &f.rgb[static_cast<std::size_t>(3 * (row * f.width + x))];
}

const std::uint8_t* pixel(const Image& f, int x, int y) {
  const int row = f.bottom_up ? f.height - 1 - y : y;
  return &f.rgb[static_cast<std::size_t>(3 * (row * f.width + x))];
}

}  // namespace

void pasteInset(Image& frame, const Image& inset, int width, int margin, Rgb border) {
  if (inset.width <= 0 || inset.height <= 0 || width <= 0) return;
  const int k = std::max(1, (inset.width + width - 1) / width);  // box-filter factor
  const int w = inset.width / k, h = inset.height / k;
  const int x0 = frame.width - margin - w, y0 = margin;
  if (x0 < 2 || y0 < 2 || y0 + h + 2 > frame.height) return;
  for (int y = y0 - 2; y < y0 + h + 2; ++y) {
    for (int x = x0 - 2; x < x0 + w + 2; ++x) {
      std::uint8_t* p = pixel(frame, x, y);
      p[0] = border.r, p[1] = border.g, p[2] = border.b;
    }
  }
  const int area = k * k;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      int sum[3] = {0, 0, 0};
      for (int dy = 0; dy < k; ++dy) {
        for (int dx = 0; dx < k; ++dx) {
          const std::uint8_t* s = pixel(inset, k * x + dx, k * y + dy);
          sum[0] += s[0], sum[1] += s[1], sum[2] += s[2];
        }
      }
      std::uint8_t* p = pixel(frame, x0 + x, y0 + y);
      for (int c = 0; c < 3; ++c) p[c] = static_cast<std::uint8_t>((sum[c] + area / 2) / area);
    }
  }
}

void drawTelemetry(Image& frame, double t_s, double distance_m, double relative_speed_mps,
                   const std::string& mode_name) {
  const int scale = frame.height >= 400 ? 2 : 1;
  const int band = 7 * scale + 8 * scale;
  if (frame.height < band || frame.width < 8) return;
  for (int y = frame.height - band; y < frame.height; ++y) {
    for (int x = 0; x < frame.width; ++x) {
      std::uint8_t* p = pixel(frame, x, y);
      for (int c = 0; c < 3; ++c) p[c] = static_cast<std::uint8_t>(p[c] / 4);  // darken to a quarter
    }
  }
  char buf[160];
  const auto num = [](double x, const char* fmt, char* out, std::size_t n) {
    if (std::isfinite(x)) std::snprintf(out, n, fmt, x);
    else std::snprintf(out, n, "-");
  };
  char d[32], v[32];
  num(distance_m, "%.2f M", d, sizeof d);
  num(relative_speed_mps, "%.2f M/S", v, sizeof v);
  std::snprintf(buf, sizeof buf, "T %6.2f S   DIST %s   VREL %s   MODE %s", t_s, d, v, mode_name.c_str());
  drawText(frame, 4 * scale, frame.height - band + 4 * scale, buf, Rgb{255, 255, 255}, scale);
}

}  // namespace rmpcatch::render
