// Cost of the closed loop next to bare physics (issue 2's goal: a 20 s flight's
// stepping loop costs at most 1.3x the bare mj_step calls for the same steps);
// the physics model's step next to a minimal reference model and the full
// (render) model (issue 7's goal: physics / reference <= 1.25); World
// construction with and without the scene cache.
//   build/bench_flight --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <memory>
#include <stdexcept>
#include <string>

#include "rmpcatch/campaign/campaign.hpp"
#include "rmpcatch/runner/flight.hpp"
#include "rmpcatch/flight/flight.hpp"
#include "rmpcatch/flight/metrics.hpp"
#include "rmpcatch/sim/compiled_scene.hpp"
#include "rmpcatch/sim/world.hpp"

using namespace rmpcatch;
using namespace rmpcatch::config;
using namespace rmpcatch::runner;
using namespace rmpcatch::campaign;

namespace {

ScenarioParams scenario(const std::string& name, const std::vector<std::string>& sets) {
  return loadScenario(std::string(RMPCATCH_SOURCE_DIR) + "/config/scenarios/" + name + ".yaml", sets);
}

// 20 s (10 000 steps) of bare mj_step on the same model, rotors at hover
// thrust straight into ctrl so the carrier stays airborne (no contacts).
double bareSteps(sim::World& world) {
  world.reset(Vec3(0, 0, 10), 0.0, Vec3(0, 0, 20));
  const double hover = world.vehicle().mass_kg * world.vehicle().gravity_mps2 / 6.0;
  for (int i = 0; i < world.model()->nu; ++i) world.mutableData()->ctrl[i] = hover;
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < 10000; ++k) mj_step(world.model(), world.mutableData());
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void BM_BareMjStep20s(benchmark::State& st) {
  sim::World world(sim::WorldParams{});
  for (auto _ : st) benchmark::DoNotOptimize(bareSteps(world));
  st.counters["steps_per_s"] = benchmark::Counter(10000.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_BareMjStep20s)->Unit(benchmark::kMillisecond);

// The whole loop of a 20 s flight: physics + motor lag + controller (+ target,
// logging metrics); `loop_ms` excludes model loading.
void flight(benchmark::State& st, const std::string& name, const std::vector<std::string>& sets) {
  const ScenarioParams s = scenario(name, sets);
  sim::World bare(sim::WorldParams{});
  double loop_s = 0, total_s = 0, bare_s = 0;
  for (auto _ : st) {
    const FlightMetrics m = runFlight(s);
    loop_s += m.loop_wall_time_s;
    total_s += m.wall_time_s;
    benchmark::DoNotOptimize(m.plan_error_1s_m);
    // Interleaved with the flight, so machine load affects both alike.
    st.PauseTiming();
    bare_s += bareSteps(bare);
    st.ResumeTiming();
  }
  const double n = static_cast<double>(st.iterations());
  st.counters["loop_ms"] = 1e3 * loop_s / n;
  st.counters["bare_ms"] = 1e3 * bare_s / n;
  st.counters["loop_over_bare"] = loop_s / bare_s;
  st.counters["real_time_factor"] = 20.0 * n / total_s;
}

void BM_HoverFlight20s(benchmark::State& st) {
  flight(st, "hover", {"scenario.duration_s=20"});
}
BENCHMARK(BM_HoverFlight20s)->Unit(benchmark::kMillisecond);

void BM_WaypointFlight20s(benchmark::State& st) {
  flight(st, "waypoints", {"scenario.duration_s=20"});
}
BENCHMARK(BM_WaypointFlight20s)->Unit(benchmark::kMillisecond);

// The full pipeline with the analytic detector and the planner at 10 Hz.
void BM_FollowFlightAnalytic20s(benchmark::State& st) {
  flight(st, "follow_linear_2ms", {"detector.kind=analytic"});
}
BENCHMARK(BM_FollowFlightAnalytic20s)->Unit(benchmark::kMillisecond);

// Where a thesis follow flight's time goes (the 255-flight throughput goal of
// docs/PERFORMANCE.md): flight 0 of thesis_follow's random_4ms_400px cell
// (thesis planner, analytic camera, 20 s), its mj_step calls timed in the loop
// (WorldParams::time_physics), next to bare steps of the physics model in a
// tight loop. in_flight_step_us / bare_step_us: what the rest of the loop
// costs mj_step (caches, branch predictors); rest_us_per_step: the planner,
// controller, target, camera and metrics.
void BM_ThesisFollowStepShare(benchmark::State& st) {
  const Campaign camp = loadCampaign(std::string(RMPCATCH_SOURCE_DIR) + "/config/campaigns/thesis_follow.yaml");
  const int cell = camp.info.cellIndex("random_4ms_400px");
  if (cell < 0) throw std::runtime_error("thesis_follow has no cell random_4ms_400px");
  ScenarioParams s = camp.scenarios[static_cast<std::size_t>(cell)];
  s.seed = campaignFlightSeed(camp.info, cell, 0);
  s.world.time_physics = true;
  sim::World bare(sim::WorldParams{});
  double loop_s = 0, phys_s = 0, bare_s = 0;
  std::int64_t steps = 0;
  for (auto _ : st) {
    const std::unique_ptr<flight::Flight> f = makeFlight(s);
    flight::MetricsObserver metrics(false);  // as in a campaign flight
    f->attach(metrics);
    f->reset(s.seed);
    const auto t0 = std::chrono::steady_clock::now();
    f->run();
    loop_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    phys_s += f->world().physicsWallTimeS();
    steps += f->world().physicsSteps();
    st.PauseTiming();
    bare_s += bareSteps(bare);
    st.ResumeTiming();
  }
  const double n = static_cast<double>(st.iterations());
  const double bare_step_s = bare_s / (10000.0 * n);
  const double in_step_s = phys_s / static_cast<double>(steps);
  st.counters["bare_step_us"] = 1e6 * bare_step_s;
  st.counters["in_flight_step_us"] = 1e6 * in_step_s;
  st.counters["in_flight_over_bare"] = in_step_s / bare_step_s;
  st.counters["rest_us_per_step"] = 1e6 * (loop_s - phys_s) / static_cast<double>(steps);
  st.counters["loop_over_bare_physics"] = loop_s / (static_cast<double>(steps) * bare_step_s);
}
BENCHMARK(BM_ThesisFollowStepShare)->Unit(benchmark::kMillisecond);

// ---------------------------------------------------------------------------
// Physics model vs render model vs a minimal reference

// The least a hexacopter step can cost in MuJoCo: one free body with the
// carrier's inertial, its six rotor site actuators and a ground plane, under
// the flat scene's options. No geom on the body, so no collision work at all.
const char* const kReferenceMjcf = R"(
<mujoco model="reference">
  <compiler angle="degree" inertiafromgeom="false"/>
  <option timestep="0.002" gravity="0 0 -9.81" integrator="Euler"/>
  <worldbody>
    <geom name="ground" type="plane" size="200 200 0.1" contype="0" conaffinity="1"/>
    <body name="carrier" pos="0 0 10">
      <freejoint/>
      <inertial pos="0 0 0" mass="1.53" diaginertia="0.0347563 0.0458929 0.0806"/>
      <site name="rotor0" pos="0.18620 0.10750 0.03"/>
      <site name="rotor1" pos="0.00000 0.21500 0.03"/>
      <site name="rotor2" pos="-0.18620 0.10750 0.03"/>
      <site name="rotor3" pos="-0.18620 -0.10750 0.03"/>
      <site name="rotor4" pos="-0.00000 -0.21500 0.03"/>
      <site name="rotor5" pos="0.18620 -0.10750 0.03"/>
    </body>
  </worldbody>
  <actuator>
    <general site="rotor0" gear="0 0 1 0 0 -0.016" ctrllimited="true" ctrlrange="0 6"/>
    <general site="rotor1" gear="0 0 1 0 0 0.016" ctrllimited="true" ctrlrange="0 6"/>
    <general site="rotor2" gear="0 0 1 0 0 -0.016" ctrllimited="true" ctrlrange="0 6"/>
    <general site="rotor3" gear="0 0 1 0 0 0.016" ctrllimited="true" ctrlrange="0 6"/>
    <general site="rotor4" gear="0 0 1 0 0 -0.016" ctrllimited="true" ctrlrange="0 6"/>
    <general site="rotor5" gear="0 0 1 0 0 0.016" ctrllimited="true" ctrlrange="0 6"/>
  </actuator>
</mujoco>
)";

mjModel* compileString(const char* xml) {
  mjVFS vfs;  // ~2 MB of names: static storage would do too, but this runs once
  mj_defaultVFS(&vfs);
  const int n = static_cast<int>(std::strlen(xml));
  mj_makeEmptyFileVFS(&vfs, "reference.xml", n);
  std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, "reference.xml")], xml, static_cast<std::size_t>(n));
  char err[1000] = "";
  mjModel* m = mj_loadXML("reference.xml", &vfs, err, sizeof err);
  mj_deleteVFS(&vfs);
  if (!m) throw std::runtime_error(std::string("reference model: ") + err);
  return m;
}

// One model stepped hovering at 10 m: every rotor at m g / 6, straight into ctrl.
struct Hover {
  const mjModel* m;
  mjData* d;
  int body;
  Hover(const mjModel* model, const char* body_name) : m(model), d(mj_makeData(model)) {
    body = mj_name2id(m, mjOBJ_BODY, body_name);
  }
  ~Hover() { mj_deleteData(d); }
  Hover(const Hover&) = delete;
  Hover& operator=(const Hover&) = delete;
  // 10 000 steps (20 s) from rest at 10 m; returns their wall time.
  double run() {
    mj_resetData(m, d);
    d->qpos[m->jnt_qposadr[m->body_jntadr[body]] + 2] = 10.0;
    const double hover = m->body_subtreemass[body] * -m->opt.gravity[2] / 6.0;
    for (int i = 0; i < m->nu; ++i) d->ctrl[i] = hover;
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < 10000; ++k) mj_step(m, d);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
};

// Interleaved, so machine load affects the three models alike.
void BM_PhysicsVsRenderModelStep(benchmark::State& st) {
  sim::installMujocoHandlers();
  mjModel* reference = compileString(kReferenceMjcf);
  const sim::CompiledScene scene(sim::WorldParams{});
  // The physics model with the broad phase back on (its listed pairs merged
  // in): what leaving out the visual geoms alone gives.
  mjModel* broadphase = mj_copyModel(nullptr, scene.physicsModel());
  broadphase->opt.collision = mjCOL_ALL;
  Hover ref(reference, "carrier");
  Hover physics(scene.physicsModel(), "carrier");
  Hover stripped(broadphase, "carrier");
  Hover full(scene.renderModel(), "carrier");
  double ref_s = 0, physics_s = 0, stripped_s = 0, full_s = 0;
  for (auto _ : st) {
    ref_s += ref.run();
    physics_s += physics.run();
    stripped_s += stripped.run();
    full_s += full.run();
  }
  const double steps = 10000.0 * static_cast<double>(st.iterations());
  st.counters["ref_us"] = 1e6 * ref_s / steps;
  st.counters["physics_us"] = 1e6 * physics_s / steps;
  st.counters["broadphase_us"] = 1e6 * stripped_s / steps;
  st.counters["full_us"] = 1e6 * full_s / steps;
  st.counters["physics_over_ref"] = physics_s / ref_s;
  st.counters["broadphase_over_ref"] = stripped_s / ref_s;
  st.counters["full_over_ref"] = full_s / ref_s;
  st.counters["physics_geoms"] = scene.physicsModel()->ngeom;
  st.counters["full_geoms"] = scene.renderModel()->ngeom;
  mj_deleteModel(broadphase);
  mj_deleteModel(reference);
}
BENCHMARK(BM_PhysicsVsRenderModelStep)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// ---------------------------------------------------------------------------
// World construction: compiling its own models vs sharing a cached scene

sim::WorldParams sceneParams(bool mountain) {
  sim::WorldParams p;
  if (mountain) {
    p.scene = "mountain";
    p.terrain.type = "hill";
  }
  return p;
}

// Compiles its own scene: physics + render model (two MJCF compilations).
void BM_WorldConstructOwn(benchmark::State& st) {
  const sim::WorldParams p = sceneParams(st.range(0) != 0);
  for (auto _ : st) {
    sim::World w(p);
    benchmark::DoNotOptimize(w.data());
  }
}
BENCHMARK(BM_WorldConstructOwn)->Arg(0)->Arg(1)->ArgName("mountain")->Unit(benchmark::kMillisecond);

// One full model for physics and pictures, as before the split (one compilation).
void BM_WorldConstructSingleModel(benchmark::State& st) {
  sim::WorldParams p = sceneParams(st.range(0) != 0);
  p.separate_render_model = false;
  for (auto _ : st) {
    sim::World w(p);
    benchmark::DoNotOptimize(w.data());
  }
}
BENCHMARK(BM_WorldConstructSingleModel)->Arg(0)->Arg(1)->ArgName("mountain")->Unit(benchmark::kMillisecond);

// From a warm cache: mj_makeData and the initial reset only.
void BM_WorldConstructCached(benchmark::State& st) {
  const sim::WorldParams p = sceneParams(st.range(0) != 0);
  sim::SceneCache cache;
  cache.get(p);
  for (auto _ : st) {
    sim::World w(p, cache);
    benchmark::DoNotOptimize(w.data());
  }
  st.counters["compilations"] = static_cast<double>(cache.compilations());
}
BENCHMARK(BM_WorldConstructCached)->Arg(0)->Arg(1)->ArgName("mountain")->Unit(benchmark::kMicrosecond);

}  // namespace

// A thesis_catch cell's flight (linear 2 m/s, seed 2020, 40 s limit) with the
// rendered detector at the nominal 2048x1536, windows (arg 1, the default) or
// full frames (arg 0). One worker's renderer is kept across iterations as in a
// campaign (made and calibrated before the timing). Per camera frame: wall and
// process CPU (all threads: llvmpipe rasterises in its own), and per render the
// stages of render::RenderProfile (glFinish after drawing).
double processCpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void BM_RenderedCatchFlight(benchmark::State& st) {
  const bool roi = st.range(0) != 0;
  const ScenarioParams s = scenario("catch_stationary", {"scenario.duration_s=40", "detector.kind=rendered",
                                                         "target.path=linear", "target.speed_mps=2.0",
                                                         "planner.switches.catching_enabled=true",
                                                         std::string("detector.roi=") + (roi ? "true" : "false")});
  flight::FlightParams params = s;
  params.world = flight::cameraWorld(s, false);
  flight::FlightResources res;
  {
    flight::Flight warm(params, &res);
    warm.reset(2020);
    for (int k = 0; k < 50; ++k) warm.step();  // context made, first frames drawn
  }
  render::RenderProfile& prof = res.renderer->profile();
  prof = render::RenderProfile{};
  prof.enabled = true;
  double frames = 0, wall = 0, cpu = 0;
  for (auto _ : st) {
    const double c0 = processCpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
    flight::Flight f(params, &res);  // a new detector: binds and calibrates (8 renders)
    f.reset(2020);
    f.run();
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu += processCpuSeconds() - c0;
    frames += static_cast<double>(f.cameraFrames());
  }
  const render::RenderProfile got = prof;
  prof = render::RenderProfile{};
  const double renders = static_cast<double>(std::max(1L, got.frames));
  st.counters["frames"] = frames / static_cast<double>(st.iterations());
  st.counters["wall_ms_per_frame"] = 1e3 * wall / frames;
  st.counters["cpu_ms_per_frame"] = 1e3 * cpu / frames;
  st.counters["renders_per_frame"] = static_cast<double>(got.frames) / frames;
  st.counters["window_renders"] = static_cast<double>(got.fast_frames) / renders;
  st.counters["draw_ms"] = 1e3 * got.draw_s / renders;
  st.counters["readback_ms"] = 1e3 * got.readback_s / renders;
  st.counters["kpx_read"] = 1e-3 * static_cast<double>(got.pixels) / renders;
}
BENCHMARK(BM_RenderedCatchFlight)->Arg(1)->Arg(0)->ArgName("roi")->Unit(benchmark::kMillisecond)->Iterations(2);

// Net physics (issue 24 goal: a step with the net active costs <= 2x a step
// without it). `plain`: the field world's World as a catching flight has it
// (the net rule's target disc, listed contact pairs), hovering, no contact.
// `net`: net physics on, the 1 kg target resting in the pocket (its motors
// cut) after a 0.5 s settle, so every step solves its contacts. Both step
// the World (motor lag + mj_step) 2000 times per round, alternately, so that
// machine load affects both alike; the ratio is of one run, in thread CPU time.
// Thread CPU time: on a loaded machine wall time also counts other processes' turns.
double threadCpuS() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double timedSteps(sim::World& w, int n) {
  const double t0 = threadCpuS();
  for (int k = 0; k < n; ++k) w.step();
  return threadCpuS() - t0;
}

void BM_NetPhysicsStep(benchmark::State& st) {
  sim::WorldParams plain_p;
  plain_p.target_collision = true;
  plain_p.aero.enabled = true;
  sim::WorldParams net_p = plain_p;
  net_p.target_collision = false;
  net_p.net_physics.enabled = true;
  sim::World plain(plain_p), net(net_p);
  auto start = [](sim::World& w, bool in_net) {
    w.reset(Vec3(0, 0, 10), 0.0, Vec3(0, 0, in_net ? 10.3 : 20.0));
    if (!in_net && w.netPhysics()) w.setTargetBehaviour(sim::TargetBehaviour::kFly);  // holds at 20 m
    w.setHoverThrust();
    if (in_net) {
      w.setTargetBehaviour(sim::TargetBehaviour::kCut);
      for (int k = 0; k < 250; ++k) w.step();  // falls into the pocket and settles
    }
  };
  double plain_s = 0, net_s = 0;
  int contacts = 0;
  constexpr int kSteps = 2000;
  for (auto _ : st) {
    st.PauseTiming();
    start(plain, false);
    start(net, st.range(0) == 1);
    st.ResumeTiming();
    plain_s += timedSteps(plain, kSteps);
    net_s += timedSteps(net, kSteps);
    contacts = net.targetNetContact().contacts;
    if (st.range(0) == 1 && !net.targetNetContact().net) st.SkipWithError("the target is not in the net");
  }
  const double n = static_cast<double>(st.iterations()) * kSteps;
  st.counters["plain_us_per_step"] = 1e6 * plain_s / n;
  st.counters["net_us_per_step"] = 1e6 * net_s / n;
  st.counters["net_over_plain"] = net_s / plain_s;
  st.counters["net_contacts"] = contacts;
}
BENCHMARK(BM_NetPhysicsStep)->Arg(1)->Arg(0)->ArgName("in_net")->Unit(benchmark::kMillisecond)->MinTime(2.0);

BENCHMARK_MAIN();
