#include "rmpcatch/flight/replay_log.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "rmpcatch/flight/csv_log.hpp"
#include "rmpcatch/flight/flight.hpp"

namespace rmpcatch::flight {

void ReplayLogObserver::onStart(const Flight& f) {
  period_ticks_ = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(1.0 / (kRateHz * f.timestep_s()))));
  decoys_ = f.world().decoyCount();
  text_ = "t_s";
  for (int k = 0; k < kPlanSamples; ++k) {
    for (const char* a : {"x", "y", "z"}) text_ += ",plan" + std::to_string(k) + "_" + a + "_m";
  }
  text_ += ",est_valid,est_x_m,est_y_m,est_z_m";
  for (int k = 0; k < 3; ++k) {
    for (const char* a : {"x", "y", "z"}) text_ += ",est_axis" + std::to_string(k) + "_" + a + "_m";
  }
  for (int i = 0; i < decoys_; ++i) {
    for (const char* a : {"x", "y", "z"}) text_ += ",decoy" + std::to_string(i) + "_" + a + "_m";
  }
  text_ += ",target_qw,target_qx,target_qy,target_qz\n";
  terrain_.clear();
  const sim::Terrain& terrain = f.world().terrain();
  if (!terrain.flat()) {
    const auto& p = terrain.params();
    terrain_ = "{\"type\": \"" + p.type + "\", \"half_size_m\": ";
    appendDouble(terrain_, p.half_size_m);
    terrain_ += ", \"n\": " + std::to_string(p.grid_points) + ", \"heights_m\": [";
    const std::vector<float>& g = terrain.grid();
    for (std::size_t i = 0; i < g.size(); ++i) {
      if (i) terrain_ += ',';
      appendDouble(terrain_, std::round(static_cast<double>(g[i]) * 1000.0) / 1000.0);
    }
    terrain_ += "]}\n";
  }
}

void ReplayLogObserver::onTick(const Flight& f) {
  if (f.tick() % period_ticks_ != 0) return;
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const double t = f.time_s();
  appendDouble(text_, t);
  const auto add = [&](double x) {
    text_ += ',';
    appendDouble(text_, x);
  };
  const Trajectory& plan = f.activeTrajectory();
  const double end_s = plan.t_start_s + plan.duration_s();
  for (int k = 0; k < kPlanSamples; ++k) {
    const double tk = t + k * kPlanStep_s;
    const bool ok = !plan.empty() && tk <= end_s + 1e-9;
    const Vec3 p = ok ? plan.sample(tk).p_world : Vec3::Constant(nan);
    add(p.x()), add(p.y()), add(p.z());
  }
  const estimation::TargetTrack track = f.targetTrack(t);
  add(track.valid() ? 1.0 : 0.0);
  for (int i = 0; i < 3; ++i) add(track.valid() ? track.p_world(i) : nan);
  // Principal axes of the position covariance, 1 sigma, largest first.
  Mat3 axes = Mat3::Constant(nan);
  if (track.valid()) {
    const Mat3 P = 0.5 * (track.covariance.topLeftCorner<3, 3>() + track.covariance.topLeftCorner<3, 3>().transpose());
    Eigen::SelfAdjointEigenSolver<Mat3> es(P);
    if (es.info() == Eigen::Success) {
      for (int k = 0; k < 3; ++k) {
        axes.col(k) = std::sqrt(std::max(es.eigenvalues()(2 - k), 0.0)) * es.eigenvectors().col(2 - k);
      }
    }
  }
  for (int k = 0; k < 3; ++k) add(axes(0, k)), add(axes(1, k)), add(axes(2, k));
  for (int i = 0; i < decoys_; ++i) {
    const Vec3 p = f.world().decoyPosition(i);
    add(p.x()), add(p.y()), add(p.z());
  }
  const Quat q = f.world().targetOrientation();
  add(q.w()), add(q.x()), add(q.y()), add(q.z());
  text_ += '\n';
}

}  // namespace rmpcatch::flight
