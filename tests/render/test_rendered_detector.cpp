#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "rmpcatch/common/rng.hpp"
#include "rmpcatch/render/detector.hpp"
#include "render_fixture.hpp"

using namespace rmpcatch;
using namespace rmpcatch::render;

namespace {

struct Pose {
  Quat q;
  Vec3 target;
  double d_m;
};

// Tilt up to 25° in a random direction, yaw in [-180°, 180°), target at 3–25 m
// somewhere in the inner 90 % of the nominal image.
std::vector<Pose> randomPoses(int n, std::uint64_t seed, const Vec3& carrier) {
  Rng rng(seed);
  const perception::CameraModel cam(CameraIntrinsics{});
  std::vector<Pose> out;
  for (int i = 0; i < n; ++i) {
    const double tilt = rng.uniform(0.0, 25.0) * M_PI / 180.0;
    const double dir = rng.uniform(-M_PI, M_PI);
    const double yaw = rng.uniform(-M_PI, M_PI);
    const Quat q = Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ())) *
                   Quat(Eigen::AngleAxisd(tilt, Vec3(std::cos(dir), std::sin(dir), 0.0)));
    const double d = 3.0 + 22.0 * i / (n - 1);
    const Eigen::Vector2d uv(rng.uniform(-0.45, 0.45) * cam.width(), rng.uniform(-0.45, 0.45) * cam.height());
    const Vec3 p_cam = cam.backProjectDistance(uv, d);
    out.push_back({q, carrier + q * p_cam, d});
  }
  return out;
}

}  // namespace

// Issue 4: rendered vs analytic, noise off, >= 20 poses (tilt <= 25°, yaw <= 180°,
// 3–25 m): |Δu|, |Δv| <= 1 px at 2048x1536; distance within 5 % up to 15 m.
TEST(RenderedDetector, MatchesAnalyticWithinOnePixelAtNominalResolution) {
  sim::World w(test::worldParams());
  Renderer& r = test::sharedRenderer(w.model());
  RenderedDetector rendered(r, RenderedDetectorParams{});
  AnalyticWorldDetector analytic(CameraIntrinsics{}, {});
  const Vec3 carrier(0.0, 0.0, 10.0);
  double max_du = 0, max_dv = 0, max_rel_d = 0;
  for (const Pose& p : randomPoses(24, 2024, carrier)) {
    test::setPose(w, carrier, p.q, p.target);
    const Detection a = analytic.detect(w, 0.0);
    const Detection b = rendered.detect(w, 0.0);
    ASSERT_TRUE(a.valid);
    ASSERT_TRUE(b.valid) << "at " << p.d_m << " m";
    const double du = b.u_px - a.u_px, dv = b.v_px - a.v_px, rel = (b.d_m - a.d_m) / a.d_m;
    std::printf("  d %5.1f m  u %7.1f v %7.1f  du %+6.3f dv %+6.3f  dd %+6.2f %%\n", a.d_m, a.u_px, a.v_px, du, dv,
                100 * rel);
    EXPECT_LE(std::fabs(du), 1.0) << "d " << a.d_m << " u " << a.u_px << " v " << a.v_px;
    EXPECT_LE(std::fabs(dv), 1.0) << "d " << a.d_m << " u " << a.u_px << " v " << a.v_px;
    if (a.d_m <= 15.0) {
      EXPECT_LE(std::fabs(rel), 0.05) << "d " << a.d_m;
    }
    max_du = std::max(max_du, std::fabs(du));
    max_dv = std::max(max_dv, std::fabs(dv));
    if (a.d_m <= 15.0) max_rel_d = std::max(max_rel_d, std::fabs(rel));
  }
  const auto& s = rendered.shape();
  std::printf("shape: polar %.4g m^4, area %.4g m^2, centroid height %.4f m, oblique gain %.3f\n",
              s.polar_moment_m4, s.area_m2, s.centroid_height_m, s.oblique_moment_gain);
  std::printf("max |du| %.3f px, max |dv| %.3f px, max |dd|/d (<= 15 m) %.2f %%\n", max_du, max_dv, 100 * max_rel_d);
}
