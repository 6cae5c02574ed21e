#include "rmpcatch/sim/terrain.hpp"

#include <algorithm>
#include <cmath>

namespace rmpcatch::sim {

Terrain::Terrain(const TerrainParams& p) : p_(p) {
  if (p_.type == "flat") return;
  const int n = p_.grid_points;
  grid_.resize(static_cast<std::size_t>(n) * n);
  for (int i = 0; i < n; ++i) {
    const double y = -p_.half_size_m + 2.0 * p_.half_size_m * i / (n - 1);
    for (int j = 0; j < n; ++j) {
      const double x = -p_.half_size_m + 2.0 * p_.half_size_m * j / (n - 1);
      const double h = analytic(x, y);
      grid_[static_cast<std::size_t>(i) * n + j] = static_cast<float>(h);
      max_height_ = std::max(max_height_, h);
    }
  }
}

double Terrain::analytic(double x, double y) const {
  const double dx = x - p_.center_x_m;
  const double dy = y - p_.center_y_m;
  const double s2 = 2.0 * p_.sigma_m * p_.sigma_m;
  if (p_.type == "hill") return p_.peak_height_m * std::exp(-(dx * dx + dy * dy) / s2);
  if (p_.type == "ridge") return p_.peak_height_m * std::exp(-(dx * dx) / s2);
  return 0.0;
}

double Terrain::height(double x, double y) const {
  if (grid_.empty()) return 0.0;
  const int n = p_.grid_points;
  const double cell = 2.0 * p_.half_size_m / (n - 1);
  const double fx = (x + p_.half_size_m) / cell;
  const double fy = (y + p_.half_size_m) / cell;
  if (!(fx >= 0.0 && fy >= 0.0 && fx <= n - 1 && fy <= n - 1)) return 0.0;  // outside: the ground plane
  const int j = std::min(static_cast<int>(fx), n - 2);
  const int i = std::min(static_cast<int>(fy), n - 2);
  const double a = fx - j;
  const double b = fy - i;
  auto z = [&](int ii, int jj) { return static_cast<double>(grid_[static_cast<std::size_t>(ii) * n + jj]); };
  // MuJoCo splits each cell along the diagonal (i, j)–(i+1, j+1).
  if (a >= b) return z(i, j) + a * (z(i, j + 1) - z(i, j)) + b * (z(i + 1, j + 1) - z(i, j + 1));
  return z(i, j) + b * (z(i + 1, j) - z(i, j)) + a * (z(i + 1, j + 1) - z(i + 1, j));
}

}  // namespace rmpcatch::sim
