#pragma once
// A pointed camera (camera.gimbal; docs/PERCEPTION.md "Gimbal"). The upward
// camera on a two-axis gimbal: its optical axis (body +z when centred) turns
// towards a world direction (the carrier's belief of where the target is), at
// most `rate` rad/s along the great circle and within `max_angle` of the body's
// up axis. The camera frame is the centred frame turned by the shortest
// rotation from body +z to the optical axis; the gimbal's angles are known
// (encoders), so detections are back-projected through them. Pure math, no MuJoCo.
#include "rmpcatch/common/types.hpp"

namespace rmpcatch::perception {

struct GimbalParams {
  bool enabled = false;
  double max_angle_rad = 80.0 * M_PI / 180.0;  ///< optical axis from the body's up axis, (0, pi/2]
  double rate_rad_s = 2.0 * M_PI;              ///< slew rate, > 0
};

/// ParamError-free check of the parameters: empty when valid, else which and why.
const char* gimbalParamsError(const GimbalParams& p);

class Gimbal {
 public:
  explicit Gimbal(const GimbalParams& params) : p_(params) {}
  /// Centred (optical axis = body +z).
  void reset() { axis_ = Vec3::UnitZ(); }
  /// One step of `dt_s`: turns the optical axis towards the world direction
  /// `aim_world` (need not be unit; a zero vector keeps the axis) as seen from a
  /// body of attitude `q_world_body`; the goal is clamped into the cone of
  /// max_angle about body +z, the turn to rate * dt.
  void point(const Quat& q_world_body, const Vec3& aim_world, double dt_s);
  /// The optical axis in body coordinates (unit).
  const Vec3& axisBody() const { return axis_; }
  /// body <- camera: the shortest rotation from body +z to the optical axis.
  Quat mount() const;
  /// The angle of the optical axis from body +z, rad.
  double angle() const;

 private:
  GimbalParams p_;
  Vec3 axis_ = Vec3::UnitZ();
};

}  // namespace rmpcatch::perception
