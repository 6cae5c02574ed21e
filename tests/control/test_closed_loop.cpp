// Closed-loop flights of the tracking controller against the independent
// rigid-body plant with motor lag (rigid_body_plant.hpp). The same three
// requirements (issue 2) are repeated in MuJoCo by the sim tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "control/closed_loop.hpp"

namespace rmpcatch::control_test {
namespace {

using control::ControllerParams;
using control::ControlOutput;
using control::TrackingController;

constexpr double kRadToDeg = 180.0 / M_PI;
const Vec3 kHover(0.0, 0.0, 10.0);

TEST(ClosedLoop, HoverAt10mStaysWithin2cmAndHalfDegreeForTenSecondsFromMotorsOff) {
  const ControllerParams params;
  TrackingController ctrl(params, control::fireflyVehicle());
  RigidBodyPlant plant(fireflyPlant());
  startAt(plant, kHover, 0.0);  // rotors still spinning up at t = 0
  ctrl.setTrajectory(holdTrajectory(kHover, 0.0));

  double max_err_m = 0.0;
  double max_tilt_deg = 0.0;
  fly(ctrl, plant, 10.0, [](double) {},
      [&](double, const CarrierState& s, const ControlOutput&) {
        max_err_m = std::max(max_err_m, (s.p_world - kHover).norm());
        max_tilt_deg = std::max(max_tilt_deg, plant.tiltRad() * kRadToDeg);
      });
  const double hover_n = ctrl.hoverRotorThrust();
  const auto& f = plant.rotorThrust();
  const double worst_rotor_rel = std::abs(*std::max_element(f.begin(), f.end(), [&](double a, double b) {
    return std::abs(a - hover_n) < std::abs(b - hover_n);
  }) - hover_n) / hover_n;
  EXPECT_LT(max_err_m, 0.02) << "max position error " << max_err_m << " m";
  EXPECT_LT(max_tilt_deg, 0.5) << "max tilt " << max_tilt_deg << " deg";
  EXPECT_LT(worst_rotor_rel, 0.01) << "rotor thrust off m g / 6 by " << 100 * worst_rotor_rel << " %";
  std::printf("[ hover ] max error %.4f m, max tilt %.4f deg, rotors off m g / 6 by %.2e\n", max_err_m,
              max_tilt_deg, worst_rotor_rel);
}

TEST(ClosedLoop, HoverRecoversFromHalfMetreOffsetAnd15DegreeTiltWithin4s) {
  TrackingController ctrl(ControllerParams{}, control::fireflyVehicle());
  RigidBodyPlant plant(fireflyPlant());
  startAt(plant, kHover + Vec3(0.3, -0.3, 0.3), ctrl.hoverRotorThrust());
  plant.state().q_world_body = Quat(Eigen::AngleAxisd(15.0 / kRadToDeg, Vec3(1, 1, 0).normalized()));
  plant.state().omega_body = Vec3(0.5, -0.5, 1.0);
  ctrl.setTrajectory(holdTrajectory(kHover, 0.5));

  double err_after_4s_m = 0.0;
  double yaw_err_after_4s_rad = 0.0;
  fly(ctrl, plant, 6.0, [](double) {}, [&](double t, const CarrierState& s, const ControlOutput&) {
    if (t < 4.0) return;
    err_after_4s_m = std::max(err_after_4s_m, (s.p_world - kHover).norm());
    const Mat3 r = s.q_world_body.toRotationMatrix();
    yaw_err_after_4s_rad =
        std::max(yaw_err_after_4s_rad, std::abs(std::remainder(std::atan2(r(1, 0), r(0, 0)) - 0.5, 2 * M_PI)));
  });
  EXPECT_LT(err_after_4s_m, 0.02) << "position error after 4 s " << err_after_4s_m << " m";
  EXPECT_LT(yaw_err_after_4s_rad, 0.01) << "yaw error after 4 s " << yaw_err_after_4s_rad << " rad";
}

TEST(ClosedLoop, FiveMetreHorizontalStepSettlesWithin10cmIn3sWithOvershootBelow10Percent) {
  TrackingController ctrl(ControllerParams{}, control::fireflyVehicle());
  RigidBodyPlant plant(fireflyPlant());
  startAt(plant, kHover, ctrl.hoverRotorThrust());
  const Vec3 goal = kHover + Vec3(5.0, 0.0, 0.0);
  ctrl.setTrajectory(holdTrajectory(goal, 0.0));

  double last_outside_s = 0.0;
  double max_x_m = 0.0;
  double max_alt_dev_m = 0.0;
  fly(ctrl, plant, 6.0, [](double) {}, [&](double t, const CarrierState& s, const ControlOutput&) {
    if ((s.p_world - goal).norm() >= 0.10) last_outside_s = t;
    max_x_m = std::max(max_x_m, s.p_world.x());
    max_alt_dev_m = std::max(max_alt_dev_m, std::abs(s.p_world.z() - goal.z()));
  });
  const double overshoot = (max_x_m - 5.0) / 5.0;
  EXPECT_LT(last_outside_s, 3.0) << "settled (< 10 cm) only at " << last_outside_s << " s";
  EXPECT_LT(overshoot, 0.10) << "overshoot " << 100 * overshoot << " %";
  EXPECT_LT(max_alt_dev_m, 0.5) << "altitude deviation during the step " << max_alt_dev_m << " m";
  std::printf("[ step ] settled at %.3f s, overshoot %.2f %%, max altitude deviation %.3f m\n",
              last_outside_s, 100 * overshoot, max_alt_dev_m);
}

// The planner's way: every 0.1 s a fresh 2 s trajectory of 200 points.
TEST(ClosedLoop, CircleRadius5mAt4mpsWithFeedForwardHasRmsErrorBelow15cm) {
  TrackingController ctrl(ControllerParams{}, control::fireflyVehicle());
  RigidBodyPlant plant(fireflyPlant());
  const Vec3 centre = kHover;
  const double radius_m = 5.0;
  const double speed_mps = 4.0;
  const Trajectory first = circleTrajectory(centre, radius_m, speed_mps, 0.0, 2.0);
  startAt(plant, first.points.front().p_world, ctrl.hoverRotorThrust());
  plant.state().v_world = first.points.front().v_world;

  const double lap_s = 2.0 * M_PI * radius_m / speed_mps;
  double sum_sq = 0.0;
  double max_err_m = 0.0;
  long n = 0;
  long next_replan = 0;
  fly(ctrl, plant, 2.0 * lap_s,
      [&](double t) {
        if (std::lround(t / 0.002) >= next_replan) {
          ctrl.setTrajectory(circleTrajectory(centre, radius_m, speed_mps, t, 1.99));
          next_replan += 50;
        }
      },
      [&](double t, const CarrierState& s, const ControlOutput&) {
        const Trajectory exact = circleTrajectory(centre, radius_m, speed_mps, t, 0.0);
        const double e = (s.p_world - exact.points.front().p_world).norm();
        sum_sq += e * e;
        max_err_m = std::max(max_err_m, e);
        ++n;
      });
  const double rms_m = std::sqrt(sum_sq / static_cast<double>(n));
  EXPECT_LT(rms_m, 0.15) << "RMS position error " << rms_m << " m (max " << max_err_m << " m)";
  std::printf("[ circle ] RMS %.4f m, max %.4f m over %.1f s\n", rms_m, max_err_m, 2.0 * lap_s);
}

TEST(ClosedLoop, CircleWithoutFeedForwardIsWorseThanWith) {
  auto rms = [](bool feedforward) {
    ControllerParams params;
    params.acceleration_feedforward = feedforward;
    TrackingController ctrl(params, control::fireflyVehicle());
    RigidBodyPlant plant(fireflyPlant());
    const Trajectory tr = circleTrajectory(kHover, 5.0, 4.0, 0.0, 8.0);
    startAt(plant, tr.points.front().p_world, ctrl.hoverRotorThrust());
    plant.state().v_world = tr.points.front().v_world;
    ctrl.setTrajectory(tr);
    double sum_sq = 0.0;
    long n = 0;
    fly(ctrl, plant, 7.8, [](double) {}, [&](double t, const CarrierState& s, const ControlOutput&) {
      sum_sq += (s.p_world - tr.sample(t).p_world).squaredNorm();
      ++n;
    });
    return std::sqrt(sum_sq / static_cast<double>(n));
  };
  const double with_ff = rms(true);
  const double without_ff = rms(false);
  EXPECT_LT(2.0 * with_ff, without_ff) << "RMS with feed-forward " << with_ff << " m, without "
                                       << without_ff << " m";
}

TEST(ClosedLoop, VerticalIntegralRemovesHoverOffsetOfA10PercentHeavierCarrier) {
  PlantParams heavy = fireflyPlant();
  heavy.vehicle.mass_kg *= 1.10;  // the controller still believes the nominal mass
  auto final_z_error = [&](double ki_z) {
    ControllerParams params;
    params.ki_z_per_s3 = ki_z;
    TrackingController ctrl(params, control::fireflyVehicle());
    RigidBodyPlant plant(heavy);
    startAt(plant, kHover, ctrl.hoverRotorThrust());
    ctrl.setTrajectory(holdTrajectory(kHover, 0.0));
    fly(ctrl, plant, 15.0, [](double) {}, [](double, const CarrierState&, const ControlOutput&) {});
    return plant.state().p_world.z() - kHover.z();
  };
  const double without_m = final_z_error(0.0);
  const double with_m = final_z_error(ControllerParams{}.ki_z_per_s3);
  EXPECT_LT(without_m, -0.05) << "without integral the heavier carrier should sag; z error " << without_m;
  EXPECT_LT(std::abs(with_m), 0.02) << "with integral z error " << with_m << " m";
}

// Braking a climb while tilting (the interceptor's abort below a target that
// turned, docs/CONTROLLER.md "Collective raise"): climbing at 1.5 m/s, the
// reference switches to -6.7 m/s² vertically and 3 m/s² sideways. With the
// raise allowed, the roll/pitch torque of the tilt lifts the collective far
// above the small thrust the brake asks for (the low-side rotors would fall
// below zero), and the carrier keeps climbing; with it forbidden, the
// collective stays low and the tilt is slower.
TEST(ClosedLoop, BrakingAClimbWhileTiltingStopsSoonerWithTheCollectiveRaiseForbidden) {
  struct Result {
    double rise_m, peak_vz, tilt_deg_at_0p2s;
  };
  auto brake = [&](ControllerParams::CollectiveRaise raise) {
    ControllerParams params;
    params.collective_raise = raise;
    TrackingController ctrl(params, control::fireflyVehicle());
    RigidBodyPlant plant(fireflyPlant());
    startAt(plant, kHover, ctrl.hoverRotorThrust());
    const Vec3 v0(0.0, 0.0, 1.5), a(3.0, 0.0, -6.7);
    plant.state().v_world = v0;
    // Climbing at v0 until t = 0.3 s, then the brake from wherever the climb is.
    auto ramp = [](const Vec3& p, const Vec3& v, const Vec3& acc, double t0) {
      Trajectory tr;
      tr.t_start_s = t0;
      tr.dt_s = 0.01;
      tr.points.resize(201);
      for (int i = 0; i <= 200; ++i) {
        const double tau = 0.01 * i;
        TrajectoryPoint& pt = tr.points[static_cast<std::size_t>(i)];
        pt.p_world = p + v * tau + 0.5 * tau * tau * acc;
        pt.v_world = v + tau * acc;
        pt.a_world = acc;
        pt.yaw_rad = 0.0;
      }
      return tr;
    };
    ctrl.setTrajectory(ramp(kHover, v0, Vec3::Zero(), 0.0));
    const double t_brake = 0.3;
    bool braking = false;
    double z_brake = 0.0;
    Result r{0.0, 0.0, 0.0};
    fly(
        ctrl, plant, 1.0,
        [&](double t) {
          if (!braking && t >= t_brake - 1e-9) {
            ctrl.setTrajectory(ramp(plant.state().p_world, plant.state().v_world, a, t));
            z_brake = plant.state().p_world.z();
            braking = true;
          }
        },
        [&](double t, const CarrierState& s, const ControlOutput&) {
          if (!braking) return;
          r.rise_m = std::max(r.rise_m, s.p_world.z() - z_brake);
          r.peak_vz = std::max(r.peak_vz, s.v_world.z());
          if (std::abs(t - (t_brake + 0.2)) < 1e-9) {
            const Vec3 zb = s.q_world_body * Vec3::UnitZ();
            r.tilt_deg_at_0p2s = std::acos(std::clamp(zb.z(), -1.0, 1.0)) * kRadToDeg;
          }
        });
    return r;
  };
  const Result allow = brake(ControllerParams::CollectiveRaise::kAllow);
  const Result forbid = brake(ControllerParams::CollectiveRaise::kForbid);
  // Measured: rise 0.46 m vs 0.19 m, peak climb 1.68 vs 1.50 m/s, tilt after 0.2 s 33° vs 9°.
  EXPECT_LT(forbid.rise_m, 0.6 * allow.rise_m) << "allow " << allow.rise_m << " m, forbid " << forbid.rise_m << " m";
  EXPECT_GT(allow.peak_vz, 1.6) << "the raised collective keeps accelerating the climb";
  EXPECT_LT(forbid.peak_vz, 1.55) << "held collective: the climb only slows";
  EXPECT_LT(forbid.tilt_deg_at_0p2s, allow.tilt_deg_at_0p2s) << "the price: a slower tilt";
}

}  // namespace
}  // namespace rmpcatch::control_test
