// Cost of the target estimator per call: one 30 Hz detection update (the IMM's
// three models, mixing, gate, history snapshot), a prediction to a later time
// (what a pilot asks at every tick), and a 50 ms late detection (inserted and
// the later ones re-run).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "rmpcatch/common/camera_model.hpp"
#include "rmpcatch/common/rng.hpp"
#include "rmpcatch/estimation/target_estimator.hpp"

namespace {

using namespace rmpcatch;

struct Frame {
  Detection det;
  CarrierState pose;
};

/// A target at 4 m/s, the carrier 7 m below it, 30 Hz, 3 px white pixel noise.
std::vector<Frame> frames(int n) {
  const CameraIntrinsics k;
  Rng rng(7);
  std::vector<Frame> out;
  for (int i = 0; i < n; ++i) {
    const double t = i / 30.0;
    const Vec3 target(4.0 * t, 0.5 * std::sin(0.3 * t), 17.0);
    Frame f;
    f.pose.p_world = Vec3(4.0 * t - 0.8, 0.0, 10.0);
    f.pose.q_world_body = Quat(Eigen::AngleAxisd(0.05 * std::sin(t), Vec3::UnitX()));
    const Vec3 p_cam = cameraFromWorld(f.pose, target);
    const Eigen::Vector2d uv = projectPinhole(k, p_cam);
    f.det = {t, uv.x() + 3.0 * rng.normal(), uv.y() + 3.0 * rng.normal(), p_cam.norm() + 0.3 * rng.normal(), true};
    out.push_back(f);
  }
  return out;
}

void BM_EstimatorUpdate(benchmark::State& bs) {
  const std::vector<Frame> fs = frames(3000);
  estimation::TargetEstimator est(estimation::EstimatorParams{}, CameraIntrinsics{});
  std::size_t i = 0;
  for (auto _ : bs) {
    if (i == fs.size()) {
      bs.PauseTiming();
      est = estimation::TargetEstimator(estimation::EstimatorParams{}, CameraIntrinsics{});
      i = 0;
      bs.ResumeTiming();
    }
    benchmark::DoNotOptimize(est.update(fs[i].det, fs[i].pose));
    ++i;
  }
}
BENCHMARK(BM_EstimatorUpdate);

void BM_EstimatorPredict(benchmark::State& bs) {
  const std::vector<Frame> fs = frames(300);
  estimation::TargetEstimator est(estimation::EstimatorParams{}, CameraIntrinsics{});
  for (const Frame& f : fs) est.update(f.det, f.pose);
  const double t0 = fs.back().det.t_s;
  double dt = 0.0;
  for (auto _ : bs) {
    const estimation::TargetTrack tr = est.track(t0 + 0.05 + dt);
    benchmark::DoNotOptimize(tr.p_world.data());
    dt = dt > 0.03 ? 0.0 : dt + 0.002;
  }
}
BENCHMARK(BM_EstimatorPredict);

void BM_EstimatorDelayedUpdate(benchmark::State& bs) {
  // Each iteration: the newest frame first, then the one 33 ms before it (which
  // is inserted before it and re-runs it): the cost of two updates and a replay.
  const std::vector<Frame> fs = frames(3000);
  estimation::TargetEstimator est(estimation::EstimatorParams{}, CameraIntrinsics{});
  std::size_t i = 1;
  est.update(fs[0].det, fs[0].pose);
  for (auto _ : bs) {
    if (i + 2 > fs.size()) {
      bs.PauseTiming();
      est = estimation::TargetEstimator(estimation::EstimatorParams{}, CameraIntrinsics{});
      est.update(fs[0].det, fs[0].pose);
      i = 1;
      bs.ResumeTiming();
    }
    benchmark::DoNotOptimize(est.update(fs[i + 1].det, fs[i + 1].pose));
    benchmark::DoNotOptimize(est.update(fs[i].det, fs[i].pose));
    i += 2;
  }
}
BENCHMARK(BM_EstimatorDelayedUpdate);

}  // namespace

BENCHMARK_MAIN();
