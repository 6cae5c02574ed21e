// The policy's observation and action mapping (policy_io.hpp), shared by the
// Python environment and the learned pilot.
#include "rmpcatch/flight/policy_io.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rmpcatch/flight/flight.hpp"
#include "rmpcatch/flight/point_mass.hpp"
#include "rmpcatch/planner/planner.hpp"

namespace rmpcatch::flight {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

const std::array<PolicyObservationElement, kPolicyObservationSize>& policyObservationLayout() {
  static const std::array<PolicyObservationElement, kPolicyObservationSize> layout = {{
      {"carrier_x", "m", -kInf, kInf},
      {"carrier_y", "m", -kInf, kInf},
      {"carrier_z", "m", -kInf, kInf},
      {"carrier_vx", "m/s", -kInf, kInf},
      {"carrier_vy", "m/s", -kInf, kInf},
      {"carrier_vz", "m/s", -kInf, kInf},
      {"carrier_qw", "1", -1.0, 1.0},
      {"carrier_qx", "1", -1.0, 1.0},
      {"carrier_qy", "1", -1.0, 1.0},
      {"carrier_qz", "1", -1.0, 1.0},
      {"carrier_wx", "rad/s", -kInf, kInf},
      {"carrier_wy", "rad/s", -kInf, kInf},
      {"carrier_wz", "rad/s", -kInf, kInf},
      {"target_rel_x", "m", -kInf, kInf},
      {"target_rel_y", "m", -kInf, kInf},
      {"target_rel_z", "m", -kInf, kInf},
      {"target_rel_vx", "m/s", -kInf, kInf},
      {"target_rel_vy", "m/s", -kInf, kInf},
      {"target_rel_vz", "m/s", -kInf, kInf},
      {"estimate_valid", "1", 0.0, 1.0},
      {"time_since_detection_s", "s", 0.0, kInf},
      {"detection_valid", "1", 0.0, 1.0},
      {"detection_u", "1", -1.0, 1.0},
      {"detection_v", "1", -1.0, 1.0},
      {"detection_distance_m", "m", 0.0, kInf},
  }};
  return layout;
}

PolicyObservation policyObservation(const Flight& f) {
  PolicyObservation obs{};
  const CarrierState c = f.world().carrierState();  // the true state at time_s()
  double* o = obs.data();
  for (int i = 0; i < 3; ++i) o[i] = c.p_world[i], o[3 + i] = c.v_world[i], o[10 + i] = c.omega_body[i];
  const Quat& q = c.q_world_body;
  o[6] = std::clamp(q.w(), -1.0, 1.0), o[7] = std::clamp(q.x(), -1.0, 1.0);
  o[8] = std::clamp(q.y(), -1.0, 1.0), o[9] = std::clamp(q.z(), -1.0, 1.0);
  const double t = f.time_s();
  const estimation::TargetTrack tr = f.targetTrackMean(t);  // the mean and status; no covariance needed
  const bool est = tr.valid();
  for (int i = 0; i < 3; ++i) {
    o[13 + i] = est ? tr.p_world[i] - c.p_world[i] : 0.0;
    o[16 + i] = est ? tr.v_world[i] - c.v_world[i] : 0.0;
  }
  o[19] = est ? 1.0 : 0.0;
  o[20] = std::max(0.0, t - f.lastValidDetection_s());
  const Detection& d = f.lastDelivered();
  const CameraIntrinsics& cam = f.params().perception.intrinsics;
  o[21] = d.valid ? 1.0 : 0.0;
  o[22] = d.valid ? std::clamp(d.u_px / (0.5 * cam.width_px), -1.0, 1.0) : 0.0;
  o[23] = d.valid ? std::clamp(d.v_px / (0.5 * cam.height_px), -1.0, 1.0) : 0.0;
  o[24] = d.valid ? std::max(0.0, d.d_m) : 0.0;
  for (int i = 0; i < kPolicyObservationSize; ++i) {
    if (!std::isfinite(o[i])) o[i] = 0.0;  // a diverged flight's state; it has ended
  }
  return obs;
}

void accelerationActionBox(const AccelerationEnvelope& e, Vec3& low, Vec3& high) {
  const double h = e.horizontal_max_mps2();
  low = Vec3(-h, -h, -e.down_max_mps2());
  high = Vec3(h, h, e.up_max_mps2());
}

double fromNormalizedAction(double x, double low, double high) {
  const double c = std::clamp(x, -1.0, 1.0);
  return low + 0.5 * (c + 1.0) * (high - low);
}

void holdAcceleration(double t_s, const CarrierState& carrier, const Vec3& a_world, Trajectory& out) {
  constexpr double kDt_s = 0.01;
  const int n = static_cast<int>(std::lround(kSetpointHorizon_s / kDt_s)) + 1;
  rolloutPointMass(t_s, carrier.p_world, carrier.v_world, planner::yawOf(carrier.q_world_body), n, kDt_s,
                   [&a_world](double, const Vec3&, const Vec3&) { return a_world; }, out);
}

}  // namespace rmpcatch::flight
