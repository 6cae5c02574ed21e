#include "rmpcatch/estimation/designation_track.hpp"

#include <Eigen/Cholesky>

namespace rmpcatch::estimation {

void DesignationTrack::predicted(double dt, double& pp, double& pv, double& vv) const {
  // F = [1 dt; 0 1], Q = q [dt³/3 dt²/2; dt²/2 dt] (continuous white acceleration).
  const double q = params_.accel_std_mps2 * params_.accel_std_mps2;
  pp = pp_ + 2.0 * dt * pv_ + dt * dt * vv_ + q * dt * dt * dt / 3.0;
  pv = pv_ + dt * vv_ + q * dt * dt / 2.0;
  vv = vv_ + q * dt;
}

void DesignationTrack::update(double t_s, const Vec3& z_world) {
  const double r = params_.position_std_m * params_.position_std_m;
  if (!initialised_) {
    initialised_ = true;
    t_s_ = t_s;
    p_ = z_world;
    v_.setZero();
    pp_ = r, pv_ = 0.0, vv_ = params_.initial_speed_std_mps * params_.initial_speed_std_mps;
    return;
  }
  const double dt = t_s - t_s_;
  double pp, pv, vv;
  predicted(dt, pp, pv, vv);
  const Vec3 p_pred = p_ + dt * v_;
  // Scalar update per axis (H = [1 0]), Joseph-free form is exact for this gain.
  const double s = pp + r;
  const double kp = pp / s, kv = pv / s;
  const Vec3 nu = z_world - p_pred;
  p_ = p_pred + kp * nu;
  v_ = v_ + kv * nu;
  pp_ = (1.0 - kp) * pp;
  pv_ = (1.0 - kp) * pv;
  vv_ = vv - kv * pv;
  t_s_ = t_s;
}

Vec3 DesignationTrack::position(double t_s) const { return p_ + (t_s - t_s_) * v_; }

Mat3 DesignationTrack::positionCovariance(double t_s) const {
  double pp, pv, vv;
  predicted(t_s - t_s_, pp, pv, vv);
  return pp * Mat3::Identity();
}

double DesignationTrack::distance2(double t_s, const Vec3& p, const Mat3& P) const {
  const Mat3 S = positionCovariance(t_s) + P;
  const Vec3 nu = p - position(t_s);
  return nu.dot(S.ldlt().solve(nu));
}

}  // namespace rmpcatch::estimation
