// No heap allocation inside a replanning once the output trajectory has its
// size: a counting global operator new (this file replaces it for the whole
// test_planner binary; it only counts and forwards to malloc).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "planner/planner_test_util.hpp"
#include "rmpcatch/planner/planner.hpp"

namespace {
std::atomic<long> g_allocations{0};

void* countedAlloc(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* countedAlignedAlloc(std::size_t n, std::align_val_t al) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t a = static_cast<std::size_t>(al);
  if (void* p = std::aligned_alloc(a, ((n == 0 ? 1 : n) + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t n) { return countedAlloc(n); }
void* operator new[](std::size_t n) { return countedAlloc(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n == 0 ? 1 : n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n == 0 ? 1 : n);
}
void* operator new(std::size_t n, std::align_val_t al) { return countedAlignedAlloc(n, al); }
void* operator new[](std::size_t n, std::align_val_t al) { return countedAlignedAlloc(n, al); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace rmpcatch::planner {
namespace {

TEST(NoAllocation, CountingAllocatorSeesAVectorGrow) {
  // The counter works: a fresh trajectory's first replanning allocates.
  Planner planner{PlannerParams{}, CameraIntrinsics{}};
  const CarrierState s = testing::carrierAt(Vec3(0, 0, 10));
  const Detection det = testing::detect(s, Vec3(1, 0, 16), CameraIntrinsics{});
  Trajectory traj;
  const long before = g_allocations.load();
  planner.replan(s, det, 0.0, traj);
  EXPECT_GT(g_allocations.load(), before);
}

TEST(NoAllocation, ReplanningAllocatesNothingOnceTheTrajectoryHasItsSize) {
  Planner planner{PlannerParams{}, CameraIntrinsics{}};
  const double hill_x = 20.0;
  planner.setTerrain([hill_x](double x, double y) { return x > hill_x ? 0.1 * y : 0.0; });
  const CameraIntrinsics cam;
  Trajectory traj;
  PlanReport rep;
  const CarrierState s0 = testing::carrierAt(Vec3(0, 0, 10));
  planner.replan(s0, testing::detect(s0, Vec3(1, 0, 16), cam), 0.0, traj, &rep);  // sizes traj

  // Every mode, with and without the report, with a missing detection and a
  // ground-only plan.
  struct Case { Vec3 carrier; Vec3 target; bool valid; Mode mode; };
  const Case cases[] = {
      {Vec3(0, 0, 10), Vec3(1, 0, 16), true, Mode::kFollow},
      {Vec3(0, 0, 10), Vec3(0.1, 0, 16), true, Mode::kCatch},
      {Vec3(0, 0, 10), Vec3(6, 0, 13), true, Mode::kRecover},
      {Vec3(0, 0, 1.5), Vec3(1, 0, 8), true, Mode::kPreventGroundCrash},
      {Vec3(0, 0, 10), Vec3(2, 0, 30), true, Mode::kRecoverDistance},
      {Vec3(0, 0, 10), Vec3(1, 0, 16), false, Mode::kFollow},
      {Vec3(0, 0, 1.0), Vec3(1, 0, 16), false, Mode::kFollow},
  };
  long allocations = 0;
  int planned = 0;
  for (int round = 0; round < 20; ++round) {
    for (const Case& c : cases) {
      planner.setMode(c.mode);
      const CarrierState s = testing::carrierAt(c.carrier, testing::attitude(0.3, 0.1, -0.1), Vec3(1, 0, 0));
      Detection det = testing::detect(s, c.target, cam);
      det.valid = det.valid && c.valid;
      const long before = g_allocations.load();
      const PlanStatus st = planner.replan(s, det, 0.1 * round, traj, (round % 2) ? &rep : nullptr);
      allocations += g_allocations.load() - before;
      planned += st == PlanStatus::kPlanned;
    }
  }
  EXPECT_EQ(allocations, 0) << "heap allocations inside replan()";
  EXPECT_GT(planned, 100);
}

}  // namespace
}  // namespace rmpcatch::planner
