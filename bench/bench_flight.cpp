// Cost of the closed loop next to bare physics (issue 2's goal: a 20 s flight's
// stepping loop costs at most 1.3x the bare mj_step calls for the same steps).
//   build/bench_flight --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <chrono>

#include "rmpcatch/experiments/flight.hpp"
#include "rmpcatch/sim/world.hpp"

using namespace rmpcatch;
using namespace rmpcatch::experiments;

namespace {

ScenarioParams scenario(const std::string& name, const std::vector<std::string>& sets) {
  return loadScenario(std::string(RMPCATCH_SOURCE_DIR) + "/config/scenarios/" + name + ".yaml", sets);
}

// 20 s (10 000 steps) of bare mj_step on the same model, rotors at hover
// thrust straight into ctrl so the carrier stays airborne (no contacts).
double bareSteps(sim::World& world) {
  world.reset(Vec3(0, 0, 10), 0.0, Vec3(0, 0, 20));
  const double hover = world.vehicle().mass_kg * world.vehicle().gravity_mps2 / 6.0;
  for (int i = 0; i < world.model()->nu; ++i) world.mutableData()->ctrl[i] = hover;
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < 10000; ++k) mj_step(world.model(), world.mutableData());
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void BM_BareMjStep20s(benchmark::State& st) {
  sim::World world(sim::WorldParams{});
  for (auto _ : st) benchmark::DoNotOptimize(bareSteps(world));
  st.counters["steps_per_s"] = benchmark::Counter(10000.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_BareMjStep20s)->Unit(benchmark::kMillisecond);

// The whole loop of a 20 s flight: physics + motor lag + controller (+ target,
// logging metrics); `loop_ms` excludes model loading.
void flight(benchmark::State& st, const std::string& name, const std::vector<std::string>& sets) {
  const ScenarioParams s = scenario(name, sets);
  sim::World bare(sim::WorldParams{});
  double loop_s = 0, total_s = 0, bare_s = 0;
  for (auto _ : st) {
    const FlightMetrics m = runFlight(s);
    loop_s += m.loop_wall_time_s;
    total_s += m.wall_time_s;
    benchmark::DoNotOptimize(m.plan_error_1s_m);
    // Interleaved with the flight, so machine load affects both alike.
    st.PauseTiming();
    bare_s += bareSteps(bare);
    st.ResumeTiming();
  }
  const double n = static_cast<double>(st.iterations());
  st.counters["loop_ms"] = 1e3 * loop_s / n;
  st.counters["bare_ms"] = 1e3 * bare_s / n;
  st.counters["loop_over_bare"] = loop_s / bare_s;
  st.counters["real_time_factor"] = 20.0 * n / total_s;
}

void BM_HoverFlight20s(benchmark::State& st) {
  flight(st, "hover", {"scenario.duration_s=20"});
}
BENCHMARK(BM_HoverFlight20s)->Unit(benchmark::kMillisecond);

void BM_WaypointFlight20s(benchmark::State& st) {
  flight(st, "waypoints", {"scenario.duration_s=20"});
}
BENCHMARK(BM_WaypointFlight20s)->Unit(benchmark::kMillisecond);

// The full pipeline with the analytic detector and the planner at 10 Hz.
void BM_FollowFlightAnalytic20s(benchmark::State& st) {
  flight(st, "follow_linear_2ms", {"detector.kind=analytic"});
}
BENCHMARK(BM_FollowFlightAnalytic20s)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
