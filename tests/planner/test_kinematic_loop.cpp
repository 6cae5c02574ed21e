// The planner in a closed loop with perfect tracking (the carrier follows each
// trajectory exactly for one replan period, identity attitude, analytic
// detections): the thesis's experiment protocol without physics. Shows the
// modes, policies and trajectories work together, independent of MuJoCo.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rmpcatch/planner/planner.hpp"

namespace rmpcatch::planner {
namespace {

const CameraIntrinsics kCam;

// SPEC's start: carrier hovering at (0, 0, 10), target at distance U[5, 15] m
// and initial pixel error e (its image radius, random direction).
Vec3 startTarget(std::mt19937_64& rng, double e_lo, double e_hi) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double dist = 5.0 + 10.0 * unit(rng);
  const double e = e_lo + (e_hi - e_lo) * unit(rng);
  const double phi = 2.0 * M_PI * unit(rng);
  const Vec3 ray(e * std::cos(phi) / kCam.fx_px, e * std::sin(phi) / kCam.fy_px, 1.0);
  return Vec3(0.0, 0.0, 10.0) + dist * ray.normalized();
}

Detection detectLevel(const CarrierState& s, const Vec3& target) {
  const Vec3 pb = target - s.p_world;  // identity attitude: body = world
  Detection det;
  det.u_px = kCam.fx_px * pb.x() / pb.z();
  det.v_px = kCam.fy_px * pb.y() / pb.z();
  det.d_m = pb.norm();
  det.valid = pb.z() > 0.05 && std::fabs(det.u_px) <= kCam.width_px / 2.0 &&
              std::fabs(det.v_px) <= kCam.height_px / 2.0 && det.d_m <= 30.0;
  return det;
}

TEST(KinematicLoop, StationaryTargetIsCaughtWithin40sFromEveryStart) {
  std::mt19937_64 rng(51);
  for (int seed = 0; seed < 15; ++seed) {
    Planner planner{PlannerParams{}, kCam};
    CarrierState s;
    s.p_world = Vec3(0.0, 0.0, 10.0);
    const Vec3 target = startTarget(rng, 200.0, 600.0);
    Trajectory traj;
    double t = 0.0;
    double t_caught = -1.0;
    for (int k = 0; k < 400 && t_caught < 0.0; ++k) {
      planner.replan(s, detectLevel(s, target), t, traj);
      ASSERT_FALSE(traj.empty()) << "seed " << seed;
      for (int j = 1; j <= 10 && t_caught < 0.0; ++j) {  // SPEC catch: < 0.6 m horizontal, < 0.25 m vertical
        const Vec3 d = target - traj.sample(t + 0.01 * j).p_world;
        if (std::hypot(d.x(), d.y()) < 0.6 && std::fabs(d.z()) < 0.25) t_caught = t + 0.01 * j;
      }
      const TrajectoryPoint next = traj.sample(t + 0.1);
      s.p_world = next.p_world;
      s.v_world = next.v_world;
      t += 0.1;
    }
    EXPECT_GT(t_caught, 0.0) << "seed " << seed << " target " << target.transpose() << " carrier ended at "
                             << s.p_world.transpose() << " in " << modeName(planner.mode());
  }
}

TEST(KinematicLoop, FollowKeepsA2mpsLinearTargetInViewFor20s) {
  std::mt19937_64 rng(52);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int seed = 0; seed < 15; ++seed) {
    PlannerParams p;
    p.catching_enabled = false;  // follow experiment, as in the thesis
    p.recover_distance_enabled = false;
    p.target_speed_mps = 2.0;
    Planner planner{p, kCam};
    CarrierState s;
    s.p_world = Vec3(0.0, 0.0, 10.0);
    Vec3 target = startTarget(rng, 200.0, 600.0);
    const double phi = 2.0 * M_PI * unit(rng);
    const double theta = M_PI / 3.0 + M_PI / 3.0 * unit(rng);  // from +z, SPEC
    const Vec3 v_target = 2.0 * Vec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                                     std::cos(theta));
    Trajectory traj;
    double t = 0.0;
    double unseen_s = 0.0;
    for (int k = 0; k < 200; ++k) {
      const Detection det = detectLevel(s, target);
      unseen_s = det.valid ? 0.0 : unseen_s + 0.1;
      ASSERT_LT(unseen_s, 1.0) << "seed " << seed << ": target lost at t=" << t << " s in "
                               << modeName(planner.mode());
      planner.replan(s, det, t, traj);
      const TrajectoryPoint next = traj.sample(t + 0.1);
      s.p_world = next.p_world;
      s.v_world = next.v_world;
      target += 0.1 * v_target;
      t += 0.1;
    }
  }
}

}  // namespace
}  // namespace rmpcatch::planner
