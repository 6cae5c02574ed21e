#pragma once
// Terrain generated from parameters: the height grid that fills the MJCF height
// field, and the same surface as a function height(x, y) for the planner.
#include <string>
#include <vector>

namespace rmpcatch::sim {

struct TerrainParams {
  /// "flat" (no height field), "hill" (Gaussian peak), "ridge" (Gaussian ridge
  /// along the y axis through the centre).
  std::string type = "flat";
  double peak_height_m = 8.0;    ///< height of the peak / ridge crest above the plane
  double sigma_m = 10.0;         ///< Gaussian width (standard deviation)
  double center_x_m = 20.0;
  double center_y_m = 0.0;
  double half_size_m = 60.0;     ///< the height field covers [-h, h]^2 around the origin
  int grid_points = 121;         ///< samples per side
};

/// The sampled surface: row i ↔ y = -h + 2h i/(n-1), column j ↔ x likewise
/// (MuJoCo's hfield layout). Between samples MuJoCo's collision uses two
/// triangles per cell; height() interpolates on the same triangles, so the
/// planner and the physics see the same ground.
class Terrain {
 public:
  explicit Terrain(const TerrainParams& p);
  bool flat() const { return grid_.empty(); }
  double height(double x_m, double y_m) const;
  /// Highest sample (the hfield's elevation scale; 0 for flat).
  double maxHeight() const { return max_height_; }
  const std::vector<float>& grid() const { return grid_; }
  const TerrainParams& params() const { return p_; }

 private:
  double analytic(double x, double y) const;
  TerrainParams p_;
  std::vector<float> grid_;  ///< heights in m, row-major, nrow = ncol = grid_points
  double max_height_ = 0.0;
};

}  // namespace rmpcatch::sim
