#pragma once
// An independent rigid-body model of a multirotor for closed-loop tests of the
// controller without MuJoCo: Newton-Euler equations integrated with RK4, rotor
// thrusts behind a first-order lag with separate up/down time constants. It
// computes forces and torques from the rotor geometry directly (cross
// products), not through the controller's allocation matrix.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include "rmpcatch/common/types.hpp"
#include "rmpcatch/common/vehicle.hpp"

namespace rmpcatch::control_test {

struct PlantParams {
  VehicleParams vehicle;
  double motor_tau_up_s = 0.0125;
  double motor_tau_down_s = 0.025;
  int substeps = 4;  ///< integration steps per controller step
};

class RigidBodyPlant {
 public:
  explicit RigidBodyPlant(const PlantParams& params)
      : params_(params), thrust_n_(params.vehicle.rotors.size(), 0.0) {}

  CarrierState& state() { return state_; }
  const CarrierState& state() const { return state_; }
  const std::vector<double>& rotorThrust() const { return thrust_n_; }
  void setRotorThrust(double f_n) { std::fill(thrust_n_.begin(), thrust_n_.end(), f_n); }

  /// Advance by dt_s with the rotor commands held (zero-order hold).
  template <class Commands>
  void step(const Commands& cmd_n, double dt_s) {
    const double h = dt_s / params_.substeps;
    for (int k = 0; k < params_.substeps; ++k) {
      // Motor lag, exact for a constant command over the substep.
      for (std::size_t i = 0; i < thrust_n_.size(); ++i) {
        const double c = std::clamp(static_cast<double>(cmd_n[static_cast<int>(i)]),
                                     params_.vehicle.rotor_thrust_min_n,
                                     params_.vehicle.rotor_thrust_max_n);
        const double tau = c > thrust_n_[i] ? params_.motor_tau_up_s : params_.motor_tau_down_s;
        thrust_n_[i] = c + (thrust_n_[i] - c) * std::exp(-h / tau);
      }
      rk4(h);
    }
  }

  double tiltRad() const {
    const Vec3 z_body = state_.q_world_body * Vec3::UnitZ();
    return std::acos(std::clamp(z_body.z(), -1.0, 1.0));
  }

 private:
  struct Deriv {
    Vec3 dp, dv;
    Eigen::Vector4d dq;  // (w, x, y, z)
    Vec3 dw;
  };

  Deriv derivative(const CarrierState& s) const {
    const VehicleParams& v = params_.vehicle;
    double total_n = 0.0;
    Vec3 torque_body = Vec3::Zero();
    for (std::size_t i = 0; i < thrust_n_.size(); ++i) {
      const Vec3 f_body(0.0, 0.0, thrust_n_[i]);
      torque_body += v.rotors[i].position_body.cross(f_body);
      torque_body += v.rotors[i].spin * v.yaw_moment_coeff_m * f_body;
      total_n += thrust_n_[i];
    }
    Deriv d;
    d.dp = s.v_world;
    d.dv = s.q_world_body * Vec3(0.0, 0.0, total_n / v.mass_kg) - Vec3(0.0, 0.0, v.gravity_mps2);
    const Quat omega_q(0.0, s.omega_body.x(), s.omega_body.y(), s.omega_body.z());
    const Quat qd = s.q_world_body * omega_q;
    d.dq = 0.5 * Eigen::Vector4d(qd.w(), qd.x(), qd.y(), qd.z());
    const Mat3& j = v.inertia_body;
    d.dw = j.ldlt().solve(torque_body - s.omega_body.cross(j * s.omega_body));
    return d;
  }

  static CarrierState advance(const CarrierState& s, const Deriv& d, double h) {
    CarrierState o;
    o.p_world = s.p_world + h * d.dp;
    o.v_world = s.v_world + h * d.dv;
    o.q_world_body = Quat(s.q_world_body.w() + h * d.dq(0), s.q_world_body.x() + h * d.dq(1),
                          s.q_world_body.y() + h * d.dq(2), s.q_world_body.z() + h * d.dq(3));
    o.omega_body = s.omega_body + h * d.dw;
    return o;
  }

  void rk4(double h) {
    const CarrierState& s = state_;
    const Deriv k1 = derivative(s);
    const Deriv k2 = derivative(advance(s, k1, 0.5 * h));
    const Deriv k3 = derivative(advance(s, k2, 0.5 * h));
    const Deriv k4 = derivative(advance(s, k3, h));
    Deriv sum;
    sum.dp = (k1.dp + 2.0 * k2.dp + 2.0 * k3.dp + k4.dp) / 6.0;
    sum.dv = (k1.dv + 2.0 * k2.dv + 2.0 * k3.dv + k4.dv) / 6.0;
    sum.dq = (k1.dq + 2.0 * k2.dq + 2.0 * k3.dq + k4.dq) / 6.0;
    sum.dw = (k1.dw + 2.0 * k2.dw + 2.0 * k3.dw + k4.dw) / 6.0;
    state_ = advance(s, sum, h);
    state_.q_world_body.normalize();
  }

  PlantParams params_;
  CarrierState state_;
  std::vector<double> thrust_n_;
};

}  // namespace rmpcatch::control_test
