#include "rmpcatch/estimation/motion_model.hpp"

#include <cmath>

namespace rmpcatch::estimation {

void axisTransition(const MotionModelParams& m, double dt, double cv_acceleration_var, Eigen::Matrix3d& F1,
                    Eigen::Matrix3d& Q1) {
  const double q = m.process_noise_psd;
  const double dt2 = dt * dt, dt3 = dt2 * dt;
  F1.setZero();
  Q1.setZero();
  switch (m.kind) {
    case MotionModelKind::kConstantVelocity:
      // Continuous white-noise acceleration (Bar-Shalom et al. 2001, §6.2.2).
      F1 << 1.0, dt, 0.0,  //
          0.0, 1.0, 0.0,   //
          0.0, 0.0, 0.0;   // a is not part of this model: reset to zero ...
      Q1(0, 0) = q * dt3 / 3.0;
      Q1(0, 1) = Q1(1, 0) = q * dt2 / 2.0;
      Q1(1, 1) = q * dt;
      Q1(2, 2) = cv_acceleration_var;  // ... with a small residual variance
      if (dt == 0.0) {  // no time passes: nothing changes (a duplicate frame time)
        F1.setIdentity();
        Q1.setZero();
      }
      break;
    case MotionModelKind::kConstantAcceleration: {
      // Continuous Wiener-process acceleration (white jerk), ibid. §6.2.3.
      const double dt4 = dt3 * dt, dt5 = dt4 * dt;
      F1 << 1.0, dt, 0.5 * dt2,  //
          0.0, 1.0, dt,          //
          0.0, 0.0, 1.0;
      Q1 << dt5 / 20.0, dt4 / 8.0, dt3 / 6.0,  //
          dt4 / 8.0, dt3 / 3.0, dt2 / 2.0,     //
          dt3 / 6.0, dt2 / 2.0, dt;
      Q1 *= q;
      break;
    }
  }
}

void stateTransition(const MotionModelParams& m, double dt, double cv_acceleration_var, double noise_tau_s,
                     Eigen::Matrix<double, 12, 12>& F, Eigen::Matrix<double, 12, 12>& Q) {
  Eigen::Matrix3d F1, Q1;
  axisTransition(m, dt, cv_acceleration_var, F1, Q1);
  F.setZero();
  Q.setZero();
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      F.block<3, 3>(3 * i, 3 * j) = F1(i, j) * I;
      Q.block<3, 3>(3 * i, 3 * j) = Q1(i, j) * I;
    }
  }
  const double alpha = dt == 0.0 ? 1.0 : (noise_tau_s > 0.0 ? std::exp(-dt / noise_tau_s) : 0.0);
  F.block<3, 3>(9, 9) = alpha * I;
  Q.block<3, 3>(9, 9) = (1.0 - alpha * alpha) * I;
}

}  // namespace rmpcatch::estimation
