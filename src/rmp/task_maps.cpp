#include "rmpcatch/rmp/task_maps.hpp"

#include <cmath>

namespace rmpcatch::rmp {

ImageMap ImageMap::make(const Vec3& p_target_world, double yaw_rad, double fx_px, double fy_px,
                        double min_height_m) {
  ImageMap m;
  m.p_target_world = p_target_world;
  m.cos_yaw = std::cos(yaw_rad);
  m.sin_yaw = std::sin(yaw_rad);
  m.fx_px = fx_px;
  m.fy_px = fy_px;
  m.min_height_m = min_height_m;
  return m;
}

}  // namespace rmpcatch::rmp
