#include <algorithm>
#include <cmath>
#include <cstdio>

#include "rmpcatch/render/video.hpp"

namespace rmpcatch::render {

namespace {

struct Glyph {
  char c;
  std::uint8_t rows[7];  // 5 bits each, MSB = leftmost column
};

constexpr Glyph kFont[] = {
    {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}}, {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}}, {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
    {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}}, {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
    {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}}, {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
    {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}}, {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
    {'A', {0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}}, {'B', {0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E}},
    {'C', {0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E}}, {'D', {0x1C, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1C}},
    {'E', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F}}, {'F', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10}},
    {'G', {0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F}}, {'H', {0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},
    {'I', {0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E}}, {'J', {0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C}},
    {'K', {0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11}}, {'L', {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F}},
    {'M', {0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11}}, {'N', {0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11}},
    {'O', {0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}}, {'P', {0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10}},
    {'Q', {0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D}}, {'R', {0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11}},
    {'S', {0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E}}, {'T', {0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}},
    {'U', {0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}}, {'V', {0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04}},
    {'W', {0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A}}, {'X', {0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11}},
    {'Y', {0x11, 0x11, 0x11, 0x0A, 0x04, 0x04, 0x04}}, {'Z', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F}},
    {' ', {0, 0, 0, 0, 0, 0, 0}},                      {'.', {0, 0, 0, 0, 0, 0x0C, 0x0C}},
    {',', {0, 0, 0, 0, 0x0C, 0x04, 0x08}},             {':', {0, 0x0C, 0x0C, 0, 0x0C, 0x0C, 0}},
    {'-', {0, 0, 0, 0x1F, 0, 0, 0}},                   {'+', {0, 0x04, 0x04, 0x1F, 0x04, 0x04, 0}},
    {'/', {0, 0x01, 0x02, 0x04, 0x08, 0x10, 0}},       {'%', {0x18, 0x19, 0x02, 0x04, 0x08, 0x13, 0x03}},
    {'=', {0, 0, 0x1F, 0, 0x1F, 0, 0}},                {'(', {0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02}},
    {')', {0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08}}, {'_', {0, 0, 0, 0, 0, 0, 0x1F}},
    {'?', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x00, 0x04}},
};

const Glyph& glyph(char c) {
  if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  for (const Glyph& g : kFont) {
    if (g.c == c) return g;
  }
  return kFont[sizeof kFont / sizeof kFont[0] - 1];  // '?'
}

void put(Image& f, int x, int y, Rgb c) {
  if (x < 0 || y < 0 || x >= f.width || y >= f.height) return;
  const int row = f.bottom_up ? f.height - 1 - y : y;
  std::uint8_t* p = &f.rgb[static_cast<std::size_t>(3 * (row * f.width + x))];
  p[0] = c.r;
  p[1] = c.g;
  p[2] = c.b;
}

void blend(Image& f, int x, int y, Rgb c, double alpha) {
  if (x < 0 || y < 0 || x >= f.width || y >= f.height) return;
  const int row = f.bottom_up ? f.height - 1 - y : y;
  std::uint8_t* p = &f.rgb[static_cast<std::size_t>(3 * (row * f.width + x))];
  p[0] = static_cast<std::uint8_t>(std::lround((1 - alpha) * p[0] + alpha * c.r));
  p[1] = static_cast<std::uint8_t>(std::lround((1 - alpha) * p[1] + alpha * c.g));
  p[2] = static_cast<std::uint8_t>(std::lround((1 - alpha) * p[2] + alpha * c.b));
}

}  // namespace

std::array<int, 25> fig32Grid(int current, int follow, int recover, int catching, bool catch_enabled) {
  std::array<int, 25> g;
  for (int r = 0; r < 5; ++r) {
    for (int c = 0; c < 5; ++c) {
      const bool outer = r == 0 || r == 4 || c == 0 || c == 4;
      const bool centre = r == 2 && c == 2;
      int m = current;
      if (current == follow) {
        m = outer ? recover : (centre && catch_enabled ? catching : follow);
      } else if (current == recover) {
        m = outer ? recover : follow;
      } else if (current == catching) {
        m = outer ? recover : catching;
      }
      g[static_cast<std::size_t>(5 * r + c)] = m;
    }
  }
  return g;
}

void drawText(Image& f, int x, int y, const std::string& text, Rgb colour, int scale) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const Glyph& g = glyph(text[i]);
    const int x0 = x + static_cast<int>(i) * 6 * scale;
    for (int r = 0; r < 7; ++r) {
      for (int c = 0; c < 5; ++c) {
        if (!(g.rows[r] & (0x10 >> c))) continue;
        for (int dy = 0; dy < scale; ++dy)
          for (int dx = 0; dx < scale; ++dx) put(f, x0 + c * scale + dx, y + r * scale + dy, colour);
      }
    }
  }
}

void drawCameraOverlay(Image& f, const OverlayInfo& info) {
  const int w = f.width, h = f.height;
  // The grid covers the camera image |u| <= W/2, |v| <= H/2 (SPEC), mapped to the
  // frame by the height ratio (fovy-based camera: square pixels, same fovy).
  const double s = static_cast<double>(h) / info.nominal.height_px;
  const double gw = info.nominal.width_px * s, gh = info.nominal.height_px * s;
  const double x0 = 0.5 * w - 0.5 * gw, y0 = 0.5 * h - 0.5 * gh;
  const double alpha = 0.22;
  for (int y = 0; y < h; ++y) {
    const int r = static_cast<int>(std::floor((y + 0.5 - y0) / gh * 5));
    if (r < 0 || r > 4) continue;
    for (int x = 0; x < w; ++x) {
      const int c = static_cast<int>(std::floor((x + 0.5 - x0) / gw * 5));
      if (c < 0 || c > 4) continue;
      const int mode = info.grid_modes[static_cast<std::size_t>(5 * r + c)];
      if (mode >= 0 && mode < static_cast<int>(info.mode_colours.size())) {
        blend(f, x, y, info.mode_colours[static_cast<std::size_t>(mode)], alpha);
      }
    }
  }
  const Rgb line{20, 20, 20};
  for (int k = 0; k <= 5; ++k) {
    const int x = std::clamp(static_cast<int>(std::lround(x0 + gw * k / 5)), 0, w - 1);
    const int y = std::clamp(static_cast<int>(std::lround(y0 + gh * k / 5)), 0, h - 1);
    for (int t = 0; t < h; ++t) put(f, x, t, line);
    for (int t = 0; t < w; ++t) put(f, t, y, line);
  }
  // Detection marker: a cyan cross and box (contrasts with the magenta target).
  if (info.detection_valid) {
    const int cx = static_cast<int>(std::lround(0.5 * w + info.u_px * s));
    const int cy = static_cast<int>(std::lround(0.5 * h + info.v_px * s));
    const Rgb cyan{0, 255, 255};
    const int arm = std::max(6, h / 40);
    for (int t = -arm; t <= arm; ++t) {
      for (int k = -1; k <= 1; ++k) {
        put(f, cx + t, cy + k, cyan);
        put(f, cx + k, cy + t, cyan);
      }
      put(f, cx + t, cy - arm, cyan);
      put(f, cx + t, cy + arm, cyan);
      put(f, cx - arm, cy + t, cyan);
      put(f, cx + arm, cy + t, cyan);
    }
  }
  // Mode, distance and time on a dark band.
  const int scale = std::max(1, h / 300);
  char text[128];
  if (info.detection_valid) {
    std::snprintf(text, sizeof text, "%s  D %.1f M  T %.2f S", info.mode_name.c_str(), info.d_m, info.t_s);
  } else {
    std::snprintf(text, sizeof text, "%s  NO DETECTION  T %.2f S", info.mode_name.c_str(), info.t_s);
  }
  const int band = 11 * scale;
  for (int y = 0; y < band && y < h; ++y)
    for (int x = 0; x < w; ++x) blend(f, x, y, Rgb{0, 0, 0}, 0.6);
  Rgb colour{255, 255, 255};
  if (info.mode_id >= 0 && info.mode_id < static_cast<int>(info.mode_colours.size())) {
    colour = info.mode_colours[static_cast<std::size_t>(info.mode_id)];
  }
  drawText(f, 2 * scale, 2 * scale, text, colour, scale);
}

}  // namespace rmpcatch::render
