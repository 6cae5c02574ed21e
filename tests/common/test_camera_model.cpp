#include <gtest/gtest.h>

#include <cmath>

#include "rmpcatch/common/camera_model.hpp"

using namespace rmpcatch;

TEST(CameraModel, DefaultFovyMatchesSpec) {
  // SPEC: fovy = 2 atan(768 / 1140) for the default 2048x1536, f = 1140 px.
  EXPECT_NEAR(fovyDeg(CameraIntrinsics{}), 67.9351, 1e-4);
}

TEST(CameraModel, RejectsNonSquarePixelsAndBadSizes) {
  EXPECT_THROW(validateIntrinsics({2048, 1536, 1140.0, 1100.0}), CameraError);
  EXPECT_THROW(validateIntrinsics({0, 1536, 1140.0, 1140.0}), CameraError);
  EXPECT_THROW(validateIntrinsics({2048, 1536, -1.0, -1.0}), CameraError);
  EXPECT_NO_THROW(validateIntrinsics({640, 480, 356.25, 356.25}));
}

TEST(CameraModel, ProjectionIsThesisA12AtZeroTilt) {
  const CameraModel cam(CameraIntrinsics{});
  CarrierState s;
  s.p_world = Vec3(1.0, -2.0, 10.0);
  const double psi = 0.7;
  s.q_world_body = Quat(Eigen::AngleAxisd(psi, Vec3::UnitZ()));
  const Vec3 tm(4.0, 1.5, 16.0);
  const Eigen::Vector2d uv = cam.project(cameraFromWorld(s, tm));
  const double dz = tm.z() - s.p_world.z();
  const double dx = tm.x() - s.p_world.x(), dy = tm.y() - s.p_world.y();
  EXPECT_NEAR(uv.x(), 1140.0 / dz * (dx * std::cos(psi) + dy * std::sin(psi)), 1e-9);
  EXPECT_NEAR(uv.y(), 1140.0 / dz * (-dx * std::sin(psi) + dy * std::cos(psi)), 1e-9);
}

TEST(CameraModel, PixelCentresMapToUvAndBack) {
  const CameraModel cam(CameraIntrinsics{});
  EXPECT_EQ(cam.uvFromPixel(0, 0), Eigen::Vector2d(-1023.5, -767.5));
  EXPECT_EQ(cam.uvFromPixel(1024, 768), Eigen::Vector2d(0.5, 0.5));
  const Eigen::Vector2d uv(123.25, -400.75);
  EXPECT_TRUE(cam.uvFromPixel(cam.pixelFromUv(uv).x(), cam.pixelFromUv(uv).y()).isApprox(uv));
  EXPECT_TRUE(cam.inImage({1024.0, -768.0}));
  EXPECT_FALSE(cam.inImage({1024.1, 0.0}));
}

TEST(CameraModel, BackProjectionInvertsProjection) {
  const CameraModel cam(CameraIntrinsics{});
  const Vec3 p(1.2, -3.4, 7.5);
  const Eigen::Vector2d uv = cam.project(p);
  EXPECT_TRUE(cam.backProject(uv, p.z()).isApprox(p, 1e-12));
  EXPECT_TRUE(cam.backProjectDistance(uv, p.norm()).isApprox(p, 1e-12));
}

TEST(CameraModel, ScaledCameraKeepsFovAndRejectsOtherAspect) {
  const CameraModel cam(CameraIntrinsics{});
  const CameraModel small = cam.scaled(640, 480);
  EXPECT_NEAR(small.f(), 1140.0 * 480.0 / 1536.0, 1e-12);
  EXPECT_NEAR(fovyDeg(small.intrinsics()), fovyDeg(cam.intrinsics()), 1e-12);
  EXPECT_DOUBLE_EQ(cam.scaleTo(small), 0.3125);
  EXPECT_THROW(cam.scaled(640, 400), CameraError);
}
