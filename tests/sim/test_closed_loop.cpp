// The tracking controller flying the MuJoCo hexacopter (physics + motor lag):
// the closed-loop checks of the core issue, against physical sense.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "rmpcatch/control/tracking_controller.hpp"
#include "rmpcatch/sim/world.hpp"

using namespace rmpcatch;

namespace {

struct Loop {
  sim::World world{sim::WorldParams{}};
  control::TrackingController ctrl{control::ControllerParams{}, world.vehicle()};
  control::ControlOutput out;

  explicit Loop(const Vec3& start) {
    world.reset(start, 0.0, Vec3(0, 0, 40));
    world.setHoverThrust();
  }
  // One 2 ms step: control update, then physics.
  void step() {
    out = ctrl.update(world.carrierState(), world.time());
    sim::RotorArray cmd;
    for (int i = 0; i < 6; ++i) cmd[i] = out.rotor_thrust_n[i];
    world.setRotorCommands(cmd);
    world.step();
  }
};

double tiltDeg(const Quat& q) { return std::acos(std::clamp((q * Vec3::UnitZ()).z(), -1.0, 1.0)) * 180 / M_PI; }

}  // namespace

TEST(ClosedLoopMujoco, HoverHoldsPositionLevelWithThrustMgOverSix) {
  Loop loop(Vec3(0, 0, 10));
  loop.ctrl.setTrajectory(holdTrajectory(Vec3(0, 0, 10), 0.0));
  double max_err = 0, max_tilt = 0;
  for (int k = 0; k < 5000; ++k) {
    loop.step();
    const CarrierState s = loop.world.carrierState();
    max_err = std::max(max_err, (s.p_world - Vec3(0, 0, 10)).norm());
    max_tilt = std::max(max_tilt, tiltDeg(s.q_world_body));
  }
  const double mg6 = loop.world.vehicle().mass_kg * loop.world.vehicle().gravity_mps2 / 6.0;
  std::printf("[ metric ] hover: max error %.4f m, max tilt %.4f deg, rotor0 %.5f N (mg/6 %.5f)\n", max_err, max_tilt,
              loop.world.rotorThrusts()[0], mg6);
  EXPECT_LT(max_err, 0.02) << "max position error " << max_err << " m";
  EXPECT_LT(max_tilt, 0.5) << "max tilt " << max_tilt << " deg";
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(loop.world.rotorThrusts()[i], mg6, 0.01 * mg6) << "rotor " << i;
  }
}

TEST(ClosedLoopMujoco, FiveMetreStepSettlesWithinThreeSecondsWithSmallOvershoot) {
  Loop loop(Vec3(0, 0, 10));
  loop.ctrl.setTrajectory(holdTrajectory(Vec3(5, 0, 10), 0.0));
  double max_x = 0, settle_t = -1;
  for (int k = 0; k < 3000; ++k) {  // 6 s
    loop.step();
    const CarrierState s = loop.world.carrierState();
    max_x = std::max(max_x, s.p_world.x());
    const double err = (s.p_world - Vec3(5, 0, 10)).norm();
    if (err >= 0.10) settle_t = -1;
    else if (settle_t < 0) settle_t = loop.world.time();
  }
  const double overshoot = (max_x - 5.0) / 5.0;
  std::printf("[ metric ] step: settled at %.3f s, overshoot %.2f %%\n", settle_t, overshoot * 100);
  EXPECT_GE(settle_t, 0.0) << "never settled";
  EXPECT_LT(settle_t, 3.0) << "settled at " << settle_t << " s";
  EXPECT_LT(overshoot, 0.10) << "overshoot " << overshoot * 100 << " %";
}

TEST(ClosedLoopMujoco, CircleAtFourMetresPerSecondWithFeedForward) {
  const double r = 5.0, v = 4.0, w = v / r;
  // The reference as the planner sends it: a new 2 s, 200-point piece every 0.1 s.
  auto piece = [&](double t0) {
    Trajectory tr;
    tr.t_start_s = t0;
    tr.dt_s = 0.01;
    for (int i = 0; i < 200; ++i) {
      const double t = t0 + 0.01 * i, a = w * t;
      TrajectoryPoint p;
      p.p_world = Vec3(r * std::cos(a), r * std::sin(a), 10);
      p.v_world = Vec3(-v * std::sin(a), v * std::cos(a), 0);
      p.a_world = Vec3(-v * w * std::cos(a), -v * w * std::sin(a), 0);
      tr.points.push_back(p);
    }
    return tr;
  };
  Loop loop(Vec3(r, 0, 10));
  // Start on the circle already moving (a 2 s run-in is excluded from the error).
  double sq = 0;
  int n = 0;
  for (int k = 0; k < 10000; ++k) {  // 20 s: four laps
    if (k % 50 == 0) loop.ctrl.setTrajectory(piece(loop.world.time()));
    loop.step();
    if (loop.world.time() > 4.0) {
      sq += (loop.world.carrierState().p_world - loop.out.reference.p_world).squaredNorm();
      ++n;
    }
  }
  const double rms = std::sqrt(sq / n);
  std::printf("[ metric ] circle r=5 m at 4 m/s: RMS %.4f m\n", rms);
  EXPECT_LT(rms, 0.15) << "RMS " << rms << " m";
}
