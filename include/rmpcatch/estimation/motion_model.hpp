#pragma once
// Discrete-time transition and process noise of the IMM's models over a step dt
// (docs/ESTIMATION.md "Models"). Per world axis the motion state is (p, v, a);
// the three axes are independent and alike, so F = F₁ ⊗ I₃ and Q = Q₁ ⊗ I₃.
// The noise states η follow η' = α η + w, α = exp(−dt/τ), Var w = 1 − α²
// (exact discretisation of a unit Gauss–Markov process).
#include <Eigen/Core>

#include "rmpcatch/estimation/params.hpp"

namespace rmpcatch::estimation {

/// Per-axis (p, v, a) transition F₁ and process noise Q₁ of a model over dt >= 0.
/// `cv_acceleration_var`: residual variance of a in constant-velocity models.
void axisTransition(const MotionModelParams& m, double dt, double cv_acceleration_var, Eigen::Matrix3d& F1,
                    Eigen::Matrix3d& Q1);

/// Full 12-state transition (p, v, a, η) and process noise; `noise_tau_s` is the
/// Gauss–Markov correlation time (0: white, η re-drawn every step).
void stateTransition(const MotionModelParams& m, double dt, double cv_acceleration_var, double noise_tau_s,
                     Eigen::Matrix<double, 12, 12>& F, Eigen::Matrix<double, 12, 12>& Q);

}  // namespace rmpcatch::estimation
