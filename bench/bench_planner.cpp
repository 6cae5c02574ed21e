// One full replanning of the RMP planner (mode step, back-projection, N
// integration points). Run:
//   build/bench_planner --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>

#include "rmpcatch/planner/planner.hpp"

namespace {

using rmpcatch::CameraIntrinsics;
using rmpcatch::CarrierState;
using rmpcatch::Detection;
using rmpcatch::Quat;
using rmpcatch::Trajectory;
using rmpcatch::Vec3;
using namespace rmpcatch::planner;

// A tilted, moving carrier following a target about 9 m away, 500 px off
// centre (follow mode, both leaves active; the thesis summation).
void BM_Replan(benchmark::State& state) {
  PlannerParams params;
  params.num_points = static_cast<int>(state.range(0));
  params.target_speed_mps = 2.0;
  Planner planner{params, CameraIntrinsics{}};
  planner.setTerrain([](double x, double y) { return 0.05 * x + 0.02 * y; });

  CarrierState s;
  s.p_world = Vec3(0.0, 0.0, 10.0);
  s.v_world = Vec3(1.5, -0.5, 0.3);
  s.q_world_body = Quat(Eigen::AngleAxisd(0.4, Vec3::UnitZ()) * Eigen::AngleAxisd(0.1, Vec3::UnitY()) *
                        Eigen::AngleAxisd(-0.05, Vec3::UnitX()));
  Detection det;
  det.u_px = 500.0;
  det.v_px = -250.0;
  det.d_m = 9.0;
  det.valid = true;

  Trajectory traj;
  PlanReport report;
  planner.replan(s, det, 0.0, traj, &report);  // sizes the output once
  for (auto _ : state) {
    planner.setMode(Mode::kFollow);
    benchmark::DoNotOptimize(planner.replan(s, det, 0.0, traj, &report));
    benchmark::ClobberMemory();
  }
  if (report.mode != Mode::kFollow) state.SkipWithError("benchmark state left follow mode");
  state.counters["points"] = static_cast<double>(params.num_points);
  state.counters["ns_per_point"] = benchmark::Counter(
      static_cast<double>(params.num_points),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Replan)->Arg(100)->Arg(200)->Arg(400)->Arg(800)->Unit(benchmark::kMicrosecond);

// The same with the standard RMP sum (eq. 3.1 + 3.2 at the root).
void BM_ReplanMetricSum(benchmark::State& state) {
  PlannerParams params;
  params.num_points = static_cast<int>(state.range(0));
  for (ModeParams& m : params.modes) m.summation = Summation::kMetricWeighted;
  Planner planner{params, CameraIntrinsics{}};
  CarrierState s;
  s.p_world = Vec3(0.0, 0.0, 10.0);
  s.v_world = Vec3(1.5, -0.5, 0.3);
  Detection det;
  det.u_px = 500.0;
  det.v_px = -250.0;
  det.d_m = 9.0;
  det.valid = true;
  Trajectory traj;
  planner.replan(s, det, 0.0, traj);
  for (auto _ : state) {
    planner.setMode(Mode::kFollow);
    benchmark::DoNotOptimize(planner.replan(s, det, 0.0, traj));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ReplanMetricSum)->Arg(200)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
