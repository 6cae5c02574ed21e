// Cost of the tracking controller next to a physics step (issue 2 goal: the
// whole loop within 1.3 x bare mj_step).
#include <benchmark/benchmark.h>

#include <cmath>

#include "rmpcatch/control/firefly.hpp"
#include "rmpcatch/control/tracking_controller.hpp"

namespace {

using namespace rmpcatch;

Trajectory planLike(double t_start_s) {
  Trajectory tr;
  tr.t_start_s = t_start_s;
  tr.dt_s = 0.01;
  tr.points.resize(200);
  for (std::size_t i = 0; i < tr.points.size(); ++i) {
    const double t = t_start_s + 0.01 * static_cast<double>(i);
    tr.points[i].p_world = Vec3(5 * std::cos(0.8 * t), 5 * std::sin(0.8 * t), 10);
    tr.points[i].v_world = Vec3(-4 * std::sin(0.8 * t), 4 * std::cos(0.8 * t), 0);
    tr.points[i].a_world = Vec3(-3.2 * std::cos(0.8 * t), -3.2 * std::sin(0.8 * t), 0);
  }
  return tr;
}

void BM_ControllerUpdate(benchmark::State& bs) {
  control::TrackingController ctrl(control::ControllerParams{}, control::fireflyVehicle());
  ctrl.setTrajectory(planLike(0.0));
  CarrierState s;
  s.p_world = Vec3(5.1, 0.1, 9.9);
  s.v_world = Vec3(0.2, 3.9, 0.1);
  s.q_world_body = Quat(Eigen::AngleAxisd(0.2, Vec3(1, 2, 0).normalized()));
  s.omega_body = Vec3(0.1, -0.2, 0.05);
  double t = 0.0;
  for (auto _ : bs) {
    const control::ControlOutput& out = ctrl.update(s, t);
    benchmark::DoNotOptimize(out.rotor_thrust_n.data());
    t += 0.002;
    if (t > 1.9) t = 0.0;
  }
}
BENCHMARK(BM_ControllerUpdate);

void BM_AllocationSaturated(benchmark::State& bs) {
  const control::RotorAllocator alloc(control::fireflyVehicle());
  control::Wrench demand;
  demand << 20.0, 4.0, -3.0, 0.5;
  for (auto _ : bs) {
    benchmark::DoNotOptimize(demand.data());
    const control::AllocationResult r = alloc.allocate(demand);
    benchmark::DoNotOptimize(r.thrust_n.data());
  }
}
BENCHMARK(BM_AllocationSaturated);

void BM_SetTrajectory200Points(benchmark::State& bs) {
  control::TrackingController ctrl(control::ControllerParams{}, control::fireflyVehicle());
  const Trajectory tr = planLike(0.0);
  for (auto _ : bs) {
    ctrl.setTrajectory(tr);
    benchmark::DoNotOptimize(ctrl.trajectory().points.data());
  }
}
BENCHMARK(BM_SetTrajectory200Points);

}  // namespace

BENCHMARK_MAIN();
