// Camera-frame cost: a bare render + read-back versus a full rendered detection
// (render, segmentation, moments) at 640x480 and 2048x1536; plus the full scene
// (sky, ground) as the camera video draws it, ROI detection and the analytic detector.
// Run: build/bench_render --benchmark_min_time=2 [--backend=osmesa|egl|auto]
// (render.backend; one backend per process, so each backend is its own run:
// scripts/bench_render_backends.sh alternates them and prints the ratios).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <ctime>
#include <memory>

#include "rmpcatch/common/camera_model.hpp"
#include "rmpcatch/render/detector.hpp"
#include "rmpcatch/render/small_picture.hpp"

using namespace rmpcatch;
using namespace rmpcatch::render;

namespace {

Backend g_backend = Backend::kOsmesa;  // --backend=

struct Fixture {
  std::unique_ptr<sim::World> world;
  std::unique_ptr<Renderer> renderer;
  KinematicsMirror mirror;
  const mjData* pose = nullptr;  ///< the world's pose in data of its render model
  Fixture() {
    sim::WorldParams p;
    p.camera_fovy_deg = fovyDeg(CameraIntrinsics{});
    p.offscreen_width_px = 2048;
    p.offscreen_height_px = 1536;
    world = std::make_unique<sim::World>(p);
    renderer = std::make_unique<Renderer>(world->renderModel(), g_backend);
    // A typical follow pose: 6 m below and a little aside, small tilt.
    world->reset(Vec3(0, 0, 10), 0.3, Vec3(1.0, 0.5, 16.0));
    mjData* d = world->mutableData();
    const int adr = world->model()->jnt_qposadr[world->model()->body_jntadr[world->carrierBodyId()]];
    const Quat q = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ())) * Quat(Eigen::AngleAxisd(0.1, Vec3::UnitX()));
    d->qpos[adr + 3] = q.w();
    d->qpos[adr + 4] = q.x();
    d->qpos[adr + 5] = q.y();
    d->qpos[adr + 6] = q.z();
    mj_forward(world->model(), d);
    pose = mirror.update(*world);
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_BareRenderReadback(benchmark::State& st) {
  Fixture& f = fixture();
  const int w = static_cast<int>(st.range(0)), h = static_cast<int>(st.range(1));
  Image img;
  const mjvCamera cam = fixedCamera(f.world->upCameraId());
  for (auto _ : st) {
    f.renderer->render(f.pose, cam, w, h, RenderOptions::targetOnly(), &img);
    benchmark::DoNotOptimize(img.rgb.data());
  }
  st.counters["fps"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}

void BM_FullSceneRenderReadback(benchmark::State& st) {
  Fixture& f = fixture();
  const int w = static_cast<int>(st.range(0)), h = static_cast<int>(st.range(1));
  Image img;
  const mjvCamera cam = fixedCamera(f.world->upCameraId());
  for (auto _ : st) {
    f.renderer->render(f.pose, cam, w, h, RenderOptions::full(), &img);
    benchmark::DoNotOptimize(img.rgb.data());
  }
  st.counters["fps"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}

void detectAt(benchmark::State& st, bool roi) {
  Fixture& f = fixture();
  RenderedDetectorParams p;
  p.width_px = static_cast<int>(st.range(0));
  p.height_px = static_cast<int>(st.range(1));
  p.roi = roi;
  RenderedDetector det(*f.renderer, p);
  det.detect(*f.world, 0.0);  // binds and calibrates outside the timing
  int valid = 0;
  for (auto _ : st) valid += det.detect(*f.world, 0.0).valid;
  if (valid != static_cast<int>(st.iterations())) st.SkipWithError("detection invalid");
  st.counters["fps"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}

// Where a detection's time goes: mjv_updateScene, drawing (mjr_render until
// glFinish: clear + rasterisation), read-back, and the rest (pose mirror,
// segmentation, moments, estimate), per frame. Arguments: width, height, roi.
void BM_DetectionBreakdown(benchmark::State& st) {
  Fixture& f = fixture();
  RenderedDetectorParams p;
  p.width_px = static_cast<int>(st.range(0));
  p.height_px = static_cast<int>(st.range(1));
  p.roi = st.range(2) != 0;
  RenderedDetector det(*f.renderer, p);
  det.detect(*f.world, 0.0);
  RenderProfile& prof = f.renderer->profile();
  prof = RenderProfile{};
  prof.enabled = true;
  int valid = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : st) valid += det.detect(*f.world, 0.0).valid;
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const RenderProfile got = prof;
  prof = RenderProfile{};
  if (valid != static_cast<int>(st.iterations())) st.SkipWithError("detection invalid");
  const double n = static_cast<double>(st.iterations());
  st.counters["scene_ms"] = 1e3 * got.scene_s / n;
  st.counters["draw_ms"] = 1e3 * got.draw_s / n;
  st.counters["readback_ms"] = 1e3 * got.readback_s / n;
  st.counters["rest_ms"] = 1e3 * (total - got.scene_s - got.draw_s - got.readback_s) / n;
  st.counters["renders"] = static_cast<double>(got.frames) / n;
  st.counters["kpx_read"] = 1e-3 * static_cast<double>(got.pixels) / n;
}

// What a window render's cost is made of (process CPU per render, so llvmpipe's
// raster threads count): arg 0, a 64x64 window in the bottom-left corner (a
// 256x256 one-channel buffer; the target, near the centre, lies outside it: its
// triangles are transformed and culled, none rasterised); arg 1, the window
// around the target's blob (+2 px; the buffer reaches just past it: the
// target's triangles are rasterised); arg 2, a 64x64 window in the top-right
// corner (the buffer is the whole 2048x1536 image: full clear, target rasterised).
double processCpu() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void BM_WindowRenderComposition(benchmark::State& st) {
  Fixture& f = fixture();
  const int W = 2048, H = 1536;
  const mjvCamera cam = fixedCamera(f.world->upCameraId());
  Image img;
  f.renderer->render(f.pose, cam, W, H, RenderOptions::targetOnly(), &img);
  perception::BlobDetector blobs;
  const perception::Blob& b = blobs.find(img.view());
  Roi roi{0, H - 64, 64, 64};
  if (st.range(0) == 1) roi = Roi{b.col_min - 2, b.row_min - 2, b.col_max - b.col_min + 5, b.row_max - b.row_min + 5};
  if (st.range(0) == 2) roi = Roi{W - 64, 0, 64, 64};
  double cpu = 0.0;
  long fast = 0;
  for (auto _ : st) {
    const double c0 = processCpu();
    f.renderer->render(f.pose, cam, W, H, RenderOptions::targetOnly(), &img, nullptr, &roi);
    cpu += processCpu() - c0;
    fast += f.renderer->lastWindowWasFast() ? 1 : 0;
  }
  if (fast != static_cast<long>(st.iterations())) st.SkipWithError("not the one-channel window path");
  st.counters["cpu_ms"] = 1e3 * cpu / static_cast<double>(st.iterations());
}

// A small full-scene picture of the upward camera in the flight's renderer, as
// CatchEnv's image observation drew it before render::SmallPicture
// (image_observation=64: 128x128, box-filtered after; BM_ObservationPicture: now):
// arg 0 the side, arg 1 the scene: 0 whole (every geom), 1 culled
// (RenderOptions::cull, the same pixels), 2 culled without the skybox (what the
// sky costs), 3 the target alone (targetOnly: the floor of one mjr_render).
// Wall per picture, and the process CPU (llvmpipe's raster threads included).
void BM_SmallPicture(benchmark::State& st) {
  Fixture& f = fixture();
  const int n = static_cast<int>(st.range(0));
  RenderOptions o = st.range(1) == 3 ? RenderOptions::targetOnly() : RenderOptions::full();
  o.cull = st.range(1) == 1 || st.range(1) == 2;
  if (st.range(1) == 2) o.skybox = false;
  const mjvCamera cam = fixedCamera(f.world->upCameraId());
  Image img;
  f.renderer->render(f.pose, cam, n, n, o, &img);
  double cpu = 0.0;
  for (auto _ : st) {
    const double c0 = processCpu();
    f.renderer->render(f.pose, cam, n, n, o, &img);
    cpu += processCpu() - c0;
  }
  st.counters["cpu_ms"] = 1e3 * cpu / static_cast<double>(st.iterations());
  st.counters["culled"] = f.renderer->lastCulledGeoms();
}

// CatchEnv's image observation as drawn now (render::SmallPicture: its own
// small context, drawn at 2S x 2S and box-filtered, coarse tessellation 8/4/1,
// culled, the CPU sky): arg 0 the side S, arg 1 the sky (0 black, 1 the CPU
// sky), arg 2 the tessellation's slices (stacks half of it; 28: the scene's own
// 28/16/4), arg 3 the supersampling (2: as CatchEnv; 1: drawn at S x S).
// Same fixture pose and counters as BM_SmallPicture.
void BM_ObservationPicture(benchmark::State& st) {
  Fixture& f = fixture();
  SmallPictureParams p;
  p.size_px = static_cast<int>(st.range(0));
  p.sky = st.range(1) != 0;
  p.slices = static_cast<int>(st.range(2));
  p.stacks = p.slices / 2;
  p.quads = p.slices == 28 ? 4 : 1;
  p.supersample = static_cast<int>(st.range(3));
  SmallPicture pic(p, g_backend);
  std::vector<std::uint8_t> rgb;
  pic.draw(f.world->renderModel(), f.pose, f.world->upCameraId(), &rgb);
  double cpu = 0.0;
  for (auto _ : st) {
    const double c0 = processCpu();
    pic.draw(f.world->renderModel(), f.pose, f.world->upCameraId(), &rgb);
    cpu += processCpu() - c0;
  }
  st.counters["cpu_ms"] = 1e3 * cpu / static_cast<double>(st.iterations());
  st.counters["culled"] = pic.renderer()->lastCulledGeoms();
}

void BM_RenderedDetection(benchmark::State& st) { detectAt(st, false); }
void BM_RenderedDetectionRoi(benchmark::State& st) { detectAt(st, true); }

// The detector's own work on an already rendered frame: segmentation, moments,
// estimate (what the detection adds to a bare render + read-back).
void BM_SegmentAndEstimate(benchmark::State& st) {
  Fixture& f = fixture();
  const int w = static_cast<int>(st.range(0)), h = static_cast<int>(st.range(1));
  Image img;
  f.renderer->render(f.pose, fixedCamera(f.world->upCameraId()), w, h, RenderOptions::targetOnly(), &img);
  const CameraModel cam = CameraModel(CameraIntrinsics{}).scaled(w, h);
  const Mat3 R = cameraRotation(f.pose, f.world->upCameraId());
  perception::BlobDetector blobs;
  for (auto _ : st) {
    const perception::Blob& b = blobs.find(img.view());
    const auto e = perception::estimateTarget(perception::planeMoments(b, cam, R), perception::TargetShape{}, R);
    benchmark::DoNotOptimize(e);
  }
}

void BM_AnalyticDetection(benchmark::State& st) {
  Fixture& f = fixture();
  AnalyticWorldDetector det(CameraIntrinsics{}, {});
  for (auto _ : st) benchmark::DoNotOptimize(det.detect(*f.world, 0.0));
}

}  // namespace

BENCHMARK(BM_BareRenderReadback)->Args({640, 480})->Args({2048, 1536})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderedDetection)->Args({640, 480})->Args({2048, 1536})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderedDetectionRoi)->Args({640, 480})->Args({2048, 1536})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DetectionBreakdown)->Args({2048, 1536, 0})->Args({2048, 1536, 1})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_WindowRenderComposition)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FullSceneRenderReadback)->Args({640, 480})->Args({2048, 1536})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SmallPicture)->ArgsProduct({{128, 64}, {0, 1, 2, 3}})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ObservationPicture)->ArgsProduct({{64}, {0, 1}, {8, 28}, {2, 1}})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SegmentAndEstimate)->Args({640, 480})->Args({2048, 1536})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AnalyticDetection)->Unit(benchmark::kMicrosecond);

int main(int argc, char** argv) {
  // --backend=NAME is ours; everything else goes to Google Benchmark.
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--backend=", 0) == 0) {
      try {
        g_backend = backendFromName(a.substr(10));
      } catch (const RenderError& e) {
        std::fprintf(stderr, "bench_render: %s\n", e.what());
        return 2;
      }
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  try {
    benchmark::AddCustomContext("render_device", fixture().renderer->device());
  } catch (const RenderError& e) {
    std::fprintf(stderr, "bench_render: %s\n", e.what());
    return 2;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
