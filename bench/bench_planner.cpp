// One full replanning of the RMP planner (mode step, back-projection, N
// integration points). Run:
//   build/bench_planner --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
// Instructions per replanning (this VM has no hardware counters), K replans of
// the 200-point case, no Google Benchmark around them:
//   valgrind --tool=callgrind --toggle-collect='rmpcatch::planner::Planner::replan*'
//            build/bench_planner --replans=K        (then "Collected" / K)
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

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
struct Scene {
  PlannerParams params;
  CarrierState carrier;
  Detection det;
  explicit Scene(int num_points) {
    params.num_points = num_points;
    params.target_speed_mps = 2.0;
    carrier.p_world = Vec3(0.0, 0.0, 10.0);
    carrier.v_world = Vec3(1.5, -0.5, 0.3);
    carrier.q_world_body = Quat(Eigen::AngleAxisd(0.4, Vec3::UnitZ()) *
                                Eigen::AngleAxisd(0.1, Vec3::UnitY()) *
                                Eigen::AngleAxisd(-0.05, Vec3::UnitX()));
    det.u_px = 500.0;
    det.v_px = -250.0;
    det.d_m = 9.0;
    det.valid = true;
  }
};

double slopedTerrain(double x, double y) { return 0.05 * x + 0.02 * y; }

void BM_Replan(benchmark::State& state) {
  const Scene scene(static_cast<int>(state.range(0)));
  const PlannerParams& params = scene.params;
  const CarrierState& s = scene.carrier;
  const Detection& det = scene.det;
  Planner planner{params, CameraIntrinsics{}};
  planner.setTerrain(slopedTerrain);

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

// --replans=K: run K replannings of the 200-point scene and exit (for callgrind).
int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--replans=", 10) == 0) {
      const long k = std::strtol(argv[i] + 10, nullptr, 10);
      const Scene scene(200);
      Planner planner{scene.params, CameraIntrinsics{}};
      planner.setTerrain(slopedTerrain);
      Trajectory traj;
      PlanReport report;
      double sink = 0.0;
      for (long j = 0; j < k; ++j) {
        planner.setMode(Mode::kFollow);
        planner.replan(scene.carrier, scene.det, 0.0, traj, &report);
        sink += traj.points.back().p_world.x();
      }
      std::printf("%ld replans, mode %s, checksum %.6f\n", k, modeName(report.mode), sink);
      return 0;
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
