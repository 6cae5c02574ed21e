// Algorithm 1 `transform` (back-projection with the real attitude), the
// zero-tilt projection, yaw extraction, and the task-map Jacobians evaluated
// at back-projected targets for tilted carriers.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planner/planner_test_util.hpp"
#include "rmpcatch/planner/planner.hpp"

namespace rmpcatch::planner {
namespace {

using testing::attitude;
using testing::carrierAt;
using testing::detect;
using testing::randomAttitude;

TEST(YawOf, RecoversYawOfZyxAttitudesWithTilt) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> yaw(-M_PI + 1e-3, M_PI - 1e-3);
  std::uniform_real_distribution<double> tilt(-1.2, 1.2);
  for (int i = 0; i < 1000; ++i) {
    const double psi = yaw(rng);
    const double got = yawOf(attitude(psi, tilt(rng), tilt(rng)));
    ASSERT_NEAR(std::remainder(got - psi, 2.0 * M_PI), 0.0, 1e-9) << "psi=" << psi << " got=" << got;
  }
}

TEST(YawOf, IsFiniteWhenTheBodyXAxisIsVertical) {
  EXPECT_TRUE(std::isfinite(yawOf(attitude(0.3, M_PI / 2.0, 0.0))));
}

TEST(BackProjection, RecoversTheTargetFromATiltedCameraDetection) {
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> pos(-20.0, 20.0);
  std::uniform_real_distribution<double> up(1.0, 20.0);
  const CameraIntrinsics cam;
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const CarrierState s = carrierAt(Vec3(pos(rng), pos(rng), up(rng)), randomAttitude(rng, 0.6));
    const Vec3 target = s.p_world + Vec3(pos(rng), pos(rng), up(rng));
    const Detection det = detect(s, target, cam);
    if (!det.valid) continue;
    const Vec3 back = backProjectTarget(s, det, cam);
    ASSERT_LT((back - target).norm(), 1e-9 * (1.0 + det.d_m))
        << "state " << i << " target " << target.transpose() << " back " << back.transpose();
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(BackProjection, ZeroTiltDetectionEqualsTheZeroTiltProjection) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> pos(-10.0, 10.0);
  std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
  std::uniform_real_distribution<double> up(1.0, 20.0);
  const CameraIntrinsics cam;
  for (int i = 0; i < 1000; ++i) {
    const double psi = yaw(rng);
    const CarrierState s = carrierAt(Vec3(pos(rng), pos(rng), 10.0), attitude(psi, 0.0, 0.0));
    const Vec3 target = s.p_world + Vec3(pos(rng), pos(rng), up(rng));
    const Detection det = detect(s, target, cam);
    bool in_front = false;
    const Eigen::Vector2d uv = projectZeroTilt(s.p_world, yawOf(s.q_world_body),
                                               backProjectTarget(s, det, cam), cam, 0.1, &in_front);
    ASSERT_TRUE(in_front);
    ASSERT_NEAR(uv.x(), det.u_px, 1e-7 * (1.0 + std::fabs(det.u_px))) << i;
    ASSERT_NEAR(uv.y(), det.v_px, 1e-7 * (1.0 + std::fabs(det.v_px))) << i;
  }
}

TEST(BackProjection, TiltedCameraSeesATargetStraightAboveOffCentre) {
  // Pitched 0.2 rad about y: the body z axis leans toward +x, so a target
  // straight above appears at negative u; zero-tilt projection puts it at 0.
  const CameraIntrinsics cam;
  const CarrierState s = carrierAt(Vec3(0.0, 0.0, 10.0), attitude(0.0, 0.2, 0.0));
  const Vec3 target(0.0, 0.0, 15.0);
  const Detection det = detect(s, target, cam);
  EXPECT_NEAR(det.u_px, -cam.fx_px * std::tan(0.2), 1e-9);
  bool in_front = false;
  const Eigen::Vector2d uv = projectZeroTilt(s.p_world, yawOf(s.q_world_body),
                                             backProjectTarget(s, det, cam), cam, 0.1, &in_front);
  EXPECT_NEAR(uv.x(), 0.0, 1e-9);
  EXPECT_NEAR(uv.y(), 0.0, 1e-9);
}

template <int M, class Map>
rmp::Jac<M, 3> centralDifference(const Map& map, const Vec3& p, double h) {
  rmp::Jac<M, 3> J;
  for (int k = 0; k < 3; ++k) {
    Vec3 dp = Vec3::Zero();
    dp(k) = h;
    J.col(k) = (map.at(p + dp).x - map.at(p - dp).x) / (2.0 * h);
  }
  return J;
}

TEST(TaskMapJacobians, MatchFiniteDifferencesAtBackProjectedTargetsOfTiltedCarriers) {
  // The planner's maps are built from a back-projected target and the yaw of a
  // tilted attitude; check both Jacobians there (≥ 1000 states).
  std::mt19937_64 rng(24);
  std::uniform_real_distribution<double> pos(-20.0, 20.0);
  std::uniform_real_distribution<double> pix(-1000.0, 1000.0);
  std::uniform_real_distribution<double> dist(1.0, 30.0);
  const CameraIntrinsics cam;
  int checked = 0;
  double worst = 0.0;
  for (int i = 0; i < 3000 && checked < 1500; ++i) {
    const CarrierState s = carrierAt(Vec3(pos(rng), pos(rng), 10.0 + pos(rng)), randomAttitude(rng, 0.7));
    Detection det;
    det.u_px = pix(rng);
    det.v_px = pix(rng);
    det.d_m = dist(rng);
    det.valid = true;
    const Vec3 target = backProjectTarget(s, det, cam);
    if (target.z() - s.p_world.z() < 0.5) continue;  // image map exact (unclamped) region
    const rmp::ImageMap img =
        rmp::ImageMap::make(target, yawOf(s.q_world_body), cam.fx_px, cam.fy_px, 0.1);
    const rmp::DistanceMap dm{target};
    const double h = 1e-6 * det.d_m;
    const rmp::Jac<2, 3> Ji = img.at(s.p_world).J;
    const rmp::Jac<2, 3> Ji_fd = centralDifference<2>(img, s.p_world, h);
    const double ei = (Ji - Ji_fd).norm() / Ji.norm();
    const rmp::Jac<1, 3> Jd = dm.at(s.p_world).J;
    const double ed = (Jd - centralDifference<1>(dm, s.p_world, h)).norm() / Jd.norm();
    worst = std::fmax(worst, std::fmax(ei, ed));
    ASSERT_LT(ei, 1e-6) << "state " << i << "\nJ=\n" << Ji << "\nJ_fd=\n" << Ji_fd;
    ASSERT_LT(ed, 1e-6) << "state " << i;
    ++checked;
  }
  EXPECT_GE(checked, 1000);
  RecordProperty("worst_relative_error", std::to_string(worst));
}

}  // namespace
}  // namespace rmpcatch::planner
