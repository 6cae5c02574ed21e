// Fuzz-style robustness: 100 000 random (state, detection, mode, parameter)
// inputs → no NaN/Inf anywhere in the trajectory and accelerations within the
// configured limit.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planner/planner_test_util.hpp"
#include "rmpcatch/planner/planner.hpp"

namespace rmpcatch::planner {
namespace {

TEST(Fuzz, HundredThousandRandomReplanningsAreFiniteAndWithinTheAccelerationLimit) {
  constexpr int kCases = 100000;
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> pos(-30.0, 30.0);
  std::uniform_real_distribution<double> alt(-3.0, 40.0);
  std::normal_distribution<double> vel(0.0, 4.0);
  std::uniform_real_distribution<double> pix(-1500.0, 1500.0);
  std::uniform_int_distribution<int> mode(0, static_cast<int>(kModeCount) - 1);
  const double speeds[] = {0.0, 2.0, 4.0};
  const CameraIntrinsics cam;

  // A few parameter variants, each with its own planner (built outside the loop).
  // Only the base variant integrates the full 200 points, to keep the suite
  // fast (also under the sanitizers); the others start the same way.
  PlannerParams base;
  PlannerParams metric = base;
  for (ModeParams& m : metric.modes) m.summation = Summation::kMetricWeighted;
  metric.num_points = 50;
  PlannerParams follow_only = base;
  follow_only.catching_enabled = false;
  follow_only.recover_distance_enabled = false;
  follow_only.num_points = 50;
  PlannerParams short_horizon = base;
  short_horizon.num_points = 20;
  const PlannerParams* variants[] = {&base, &metric, &follow_only, &short_horizon};

  int planned = 0;
  int worst_guards = 0;
  double worst_accel = 0.0;
  Trajectory traj;
  for (int i = 0; i < kCases; ++i) {
    PlannerParams p = *variants[i % 4];
    p.target_speed_mps = speeds[(i / 4) % 3];
    Planner planner{p, cam};
    const double ground = pos(rng) * 0.1;
    planner.setFlatGround(ground);
    planner.setMode(static_cast<Mode>(mode(rng)));

    CarrierState s = testing::carrierAt(Vec3(pos(rng), pos(rng), ground + alt(rng)),
                                        testing::randomAttitude(rng, unit(rng) < 0.1 ? 3.0 : 0.8),
                                        Vec3(vel(rng), vel(rng), vel(rng)));
    Detection det;
    det.valid = unit(rng) > 0.05;
    const double r = unit(rng);
    det.u_px = r < 0.02 ? 1e6 * pix(rng) : pix(rng);
    det.v_px = r > 0.98 ? 1e6 * pix(rng) : pix(rng) * 0.75;
    const double dr = unit(rng);
    det.d_m = dr < 0.05 ? std::pow(10.0, -12.0 * unit(rng)) : 40.0 * unit(rng);

    PlanReport rep;
    const PlanStatus st = planner.replan(s, det, 0.0, traj, &rep);
    if (st != PlanStatus::kPlanned) continue;
    ++planned;
    worst_guards = std::max(worst_guards, rep.nonfinite_guards);
    for (std::size_t k = 0; k < traj.points.size(); ++k) {
      const TrajectoryPoint& tp = traj.points[k];
      const bool finite = tp.p_world.allFinite() && tp.v_world.allFinite() &&
                          tp.a_world.allFinite() && std::isfinite(tp.yaw_rad);
      ASSERT_TRUE(finite) << "case " << i << " point " << k << " mode " << modeName(rep.mode)
                          << " p=" << s.p_world.transpose() << " v=" << s.v_world.transpose()
                          << " det=(" << det.u_px << ", " << det.v_px << ", " << det.d_m << ")";
      const double a = tp.a_world.norm();
      worst_accel = std::max(worst_accel, a);
      ASSERT_LE(a, p.accel_limit_mps2 * (1.0 + 1e-12))
          << "case " << i << " point " << k << " mode " << modeName(rep.mode) << " |a|=" << a;
    }
    ASSERT_TRUE(rep.first.a_distance_world.allFinite() && rep.first.a_image_world.allFinite() &&
                rep.first.a_ground_world.allFinite() && rep.uv_zero_tilt_px.allFinite())
        << "case " << i;
  }
  EXPECT_EQ(worst_guards, 0) << "a non-finite acceleration was produced (and zeroed)";
  EXPECT_GT(planned, kCases * 9 / 10);
  RecordProperty("worst_accel_mps2", std::to_string(worst_accel));
}

TEST(Fuzz, WithoutTheLimitEachLeafStaysWithinFmaxPlusDamping) {
  // The thesis's sum has magnitude ≤ max |fᵢQ|; the distance and ground leaves
  // are bounded by f_max + β|ṗ|. Checked on in-image targets so the image
  // leaf's z-velocity coupling (large only near Δz → 0) stays moderate.
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> off(-4.0, 4.0);
  std::uniform_real_distribution<double> up(3.0, 20.0);
  std::normal_distribution<double> vel(0.0, 3.0);
  std::uniform_int_distribution<int> mode(0, static_cast<int>(kModeCount) - 1);
  PlannerParams p;
  p.accel_limit_mps2 = 0.0;
  const Planner planner{p, CameraIntrinsics{}};
  const double beta_max = 5.0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 pos(0, 0, 10);
    const Vec3 v(vel(rng), vel(rng), vel(rng));
    const Vec3 target(off(rng), off(rng), 10.0 + up(rng));
    AccelerationBreakdown b;
    const Mode m = static_cast<Mode>(mode(rng));
    const Vec3 a = planner.acceleration(m, pos, v, true, target, 0.0, 0.0, &b);
    const double bound = p.f_max_mps2 + beta_max * v.norm();
    ASSERT_LE(b.a_distance_world.norm(), bound + 1e-9) << i;
    ASSERT_LE(b.a_ground_world.norm(), bound + 1e-9) << i;
    const double leaf_max = std::max({b.a_distance_world.norm(), b.a_image_world.norm(),
                                      b.a_ground_world.norm()});
    ASSERT_LE(a.norm(), leaf_max + 1e-9) << modeName(m) << " case " << i;
  }
}

}  // namespace
}  // namespace rmpcatch::planner
