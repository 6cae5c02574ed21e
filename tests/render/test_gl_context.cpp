// render.backend (issue 27 item 2): the two GL context implementations, one
// backend per process, and the frames each draws. Each TEST runs in its own
// process (gtest_discover_tests); the frame comparison forks before any
// context exists, so the child draws with OSMesa and the parent with EGL.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "render_fixture.hpp"
#include "rmpcatch/render/detector.hpp"
#include "rmpcatch/render/gl_context.hpp"

using namespace rmpcatch;
using namespace rmpcatch::render;

namespace {

// The frames compared: the mountain scene whole (sky, textured ground, height
// field, carrier, target) with depth, the detector's target-only picture and a
// window of it, at two poses.
std::vector<std::uint8_t> drawFrames(Backend b, std::string* device) {
  sim::World w(test::worldParams("mountain"));
  Renderer r(w.renderModel(), b);
  *device = r.device();
  std::vector<std::uint8_t> out;
  KinematicsMirror mirror;
  const std::pair<Vec3, Vec3> poses[] = {{Vec3(0, 0, 10), Vec3(1.0, 0.6, 14)}, {Vec3(2, -1, 12), Vec3(3.5, -0.2, 19)}};
  for (const auto& [carrier, target] : poses) {
    test::setPose(w, carrier, Quat(Eigen::AngleAxisd(0.3, Vec3::UnitX())), target);
    const mjData* d = mirror.update(w);
    Image rgb;
    DepthImage depth;
    r.render(d, fixedCamera(w.upCameraId()), 640, 480, RenderOptions::full(), &rgb, &depth);
    out.insert(out.end(), rgb.rgb.begin(), rgb.rgb.end());
    const auto* z = reinterpret_cast<const std::uint8_t*>(depth.z_m.data());
    out.insert(out.end(), z, z + sizeof(float) * depth.z_m.size());
    r.render(d, fixedCamera(w.upCameraId()), 2048, 1536, RenderOptions::targetOnly(), &rgb);
    out.insert(out.end(), rgb.rgb.begin(), rgb.rgb.end());
    const Roi roi{900, 500, 256, 256};
    r.render(d, fixedCamera(w.upCameraId()), 2048, 1536, RenderOptions::targetOnly(), &rgb, nullptr, &roi);
    out.insert(out.end(), rgb.rgb.begin(), rgb.rgb.end());
  }
  return out;
}

bool readAll(int fd, void* p, std::size_t n) {
  auto* b = static_cast<std::uint8_t*>(p);
  while (n) {
    const ssize_t k = ::read(fd, b, n);
    if (k <= 0) return false;
    b += k, n -= static_cast<std::size_t>(k);
  }
  return true;
}

void writeAll(int fd, const void* p, std::size_t n) {
  const auto* b = static_cast<const std::uint8_t*>(p);
  while (n) {
    const ssize_t k = ::write(fd, b, n);
    if (k <= 0) std::_Exit(3);
    b += k, n -= static_cast<std::size_t>(k);
  }
}

}  // namespace

TEST(GlContext, BackendNamesRoundTripAndABadOneIsOneLine) {
  for (const std::string& n : backendNames()) EXPECT_EQ(backendName(backendFromName(n)), n);
  try {
    backendFromName("vulkan");
    FAIL() << "no error";
  } catch (const RenderError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("render.backend"), std::string::npos) << what;
    EXPECT_NE(what.find("osmesa, egl, auto"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST(GlContext, OsmesaFirstThenEglIsRefusedInTheSameProcess) {
  sim::World w(test::worldParams());
  Renderer a(w.renderModel(), Backend::kOsmesa);
  EXPECT_EQ(a.backend(), Backend::kOsmesa);
  EXPECT_NE(a.device().find("OSMesa"), std::string::npos) << a.device();
  EXPECT_EQ(processBackend(), Backend::kOsmesa);
  Renderer b(w.renderModel(), Backend::kAuto);  // auto follows the process
  EXPECT_EQ(b.backend(), Backend::kOsmesa);
  try {
    Renderer c(w.renderModel(), Backend::kEgl);
    FAIL() << "a second backend in one process";
  } catch (const RenderError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("render.backend: egl requested, but this process already renders with osmesa"), std::string::npos)
        << what;
    EXPECT_EQ(what.find('\n'), std::string::npos);
  }
}

TEST(GlContext, EglDrawsAndThenOsmesaIsRefused) {
  std::string why;
  if (!eglAvailable(&why)) GTEST_SKIP() << "no EGL context can be made here: " << why;
  sim::World w(test::worldParams());
  Renderer r(w.renderModel(), Backend::kEgl);
  EXPECT_EQ(r.backend(), Backend::kEgl);
  EXPECT_NE(r.device().find("EGL"), std::string::npos) << r.device();
  test::setPose(w, Vec3(0, 0, 10), Quat::Identity(), Vec3(0, 0, 15));
  Image rgb;
  DepthImage depth;
  KinematicsMirror mirror;
  r.render(mirror.update(w), fixedCamera(w.upCameraId()), 640, 480, RenderOptions::targetOnly(), &rgb, &depth);
  const std::uint8_t* c = &rgb.rgb[static_cast<std::size_t>(3 * (240 * 640 + 320))];
  EXPECT_EQ(c[0], 255);
  EXPECT_EQ(c[1], 0);
  EXPECT_EQ(c[2], 255);
  EXPECT_NEAR(depth.z_m[static_cast<std::size_t>(240 * 640 + 320)], 5.0 - 0.025, 0.01);
  EXPECT_THROW(Renderer(w.renderModel(), Backend::kOsmesa), RenderError);
}

TEST(GlContext, AutoTakesEglWhenItCanBeMade) {
  sim::World w(test::worldParams());
  Renderer r(w.renderModel(), Backend::kAuto);
  EXPECT_EQ(r.backend(), eglAvailable() ? Backend::kEgl : Backend::kOsmesa) << r.device();
}

TEST(GlContext, EglAndOsmesaDrawTheSameFrames) {
  std::string why;
  if (!eglAvailable(&why)) GTEST_SKIP() << "no EGL context can be made here: " << why;
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {  // no context in this process yet: OSMesa
    ::close(fds[0]);
    std::string device;
    const std::vector<std::uint8_t> f = drawFrames(Backend::kOsmesa, &device);
    const std::uint64_t n = f.size();
    writeAll(fds[1], &n, sizeof n);
    writeAll(fds[1], f.data(), f.size());
    std::_Exit(0);
  }
  ::close(fds[1]);
  std::string device;
  const std::vector<std::uint8_t> egl = drawFrames(Backend::kEgl, &device);
  std::uint64_t n = 0;
  ASSERT_TRUE(readAll(fds[0], &n, sizeof n));
  std::vector<std::uint8_t> osmesa(n);
  ASSERT_TRUE(readAll(fds[0], osmesa.data(), n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  ASSERT_EQ(osmesa.size(), egl.size());
  // Pictures, not blanks: most bytes of the full scene (sky, ground, depth) are not 0.
  const auto lit = std::count_if(egl.begin(), egl.end(), [](std::uint8_t v) { return v != 0; });
  EXPECT_GT(lit, static_cast<long>(n / 10));
  std::size_t differing = 0;
  int max_diff = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (osmesa[i] != egl[i]) {
      ++differing;
      max_diff = std::max(max_diff, std::abs(int(osmesa[i]) - int(egl[i])));
    }
  }
  // Both are Mesa's llvmpipe here: the same rasteriser, the same bytes. A GPU's
  // EGL device rasterises differently: this test then reports the difference.
  if (device.find("llvmpipe") != std::string::npos) {
    EXPECT_EQ(differing, 0u) << "of " << n << " bytes (max difference " << max_diff << ") with " << device;
  } else {
    RecordProperty("differing_bytes", static_cast<int>(differing));
    std::printf("EGL device %s: %zu of %zu bytes differ from OSMesa (max %d)\n", device.c_str(), differing,
                static_cast<std::size_t>(n), max_diff);
  }
}
