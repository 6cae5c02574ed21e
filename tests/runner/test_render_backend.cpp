// render.backend in a flight (issue 27 item 2): summary.json records the
// backend that drew (none when the flight drew nothing), and a bad value is a
// one-line error naming the key. Each TEST is its own process
// (gtest_discover_tests): one render backend per process.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "rmpcatch/render/gl_context.hpp"
#include "rmpcatch/runner/flight.hpp"

using namespace rmpcatch;
using namespace rmpcatch::config;
using namespace rmpcatch::runner;
namespace fs = std::filesystem;

namespace {

ScenarioParams scenario(const std::vector<std::string>& sets) {
  return loadScenario(std::string(RMPCATCH_SOURCE_DIR) + "/config/scenarios/catch_linear_2ms.yaml", sets);
}

nlohmann::json flySummary(const std::vector<std::string>& sets, const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() / ("rmpcatch_backend_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  FlightOptions o;
  o.out_dir = dir.string();
  o.write_log = false;
  const FlightMetrics m = runFlight(scenario(sets), o);
  std::ifstream in(dir / "summary.json");
  nlohmann::json j = nlohmann::json::parse(in);
  fs::remove_all(dir);
  EXPECT_EQ(j["render"]["backend"], m.render_backend);
  return j;
}

// Whether a library whose file name starts with `prefix` is mapped into this process.
bool mapped(const std::string& prefix) {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line)) {
    const auto slash = line.rfind('/');
    if (slash != std::string::npos && line.compare(slash + 1, prefix.size(), prefix) == 0) return true;
  }
  return false;
}

const std::vector<std::string> kRendered = {"detector.kind=rendered", "scenario.duration_s=0.5"};

std::vector<std::string> with(std::vector<std::string> v, const std::string& s) {
  v.push_back(s);
  return v;
}

}  // namespace

TEST(RenderBackend, SummaryRecordsOsmesa) {
  EXPECT_FALSE(mapped("libOSMesa")) << "loaded before anything rendered";
  const nlohmann::json j = flySummary(with(kRendered, "render.backend=osmesa"), "osmesa");
  EXPECT_EQ(j["render"]["backend"], "osmesa");
  EXPECT_NE(j["render"]["device"].get<std::string>().find("OSMesa"), std::string::npos) << j["render"];
  EXPECT_EQ(j["config"]["render"]["backend"], "osmesa");
  EXPECT_TRUE(mapped("libOSMesa"));  // opened by the first OSMesa context
}

TEST(RenderBackend, SummaryRecordsEgl) {
  std::string why;
  if (!render::eglAvailable(&why)) GTEST_SKIP() << "no EGL context can be made here: " << why;
  const nlohmann::json j = flySummary(with(kRendered, "render.backend=egl"), "egl");
  EXPECT_EQ(j["render"]["backend"], "egl");
  EXPECT_NE(j["render"]["device"].get<std::string>().find("EGL"), std::string::npos) << j["render"];
  EXPECT_EQ(render::processBackend(), render::Backend::kEgl);
}

TEST(RenderBackend, SummaryRecordsWhatAutoChose) {
  const nlohmann::json j = flySummary(with(kRendered, "render.backend=auto"), "auto");
  EXPECT_EQ(j["render"]["backend"], render::eglAvailable() ? "egl" : "osmesa") << j["render"];
  EXPECT_EQ(j["render"]["backend"], render::backendName(render::processBackend()));
  EXPECT_EQ(j["config"]["render"]["backend"], j["render"]["backend"]);  // auto resolved, as every auto in `config`
  EXPECT_EQ(j["config_given"]["render"]["backend"], "auto");
}

TEST(RenderBackend, AFlightThatDrawsNothingRecordsNone) {
  const nlohmann::json j = flySummary({"detector.kind=analytic", "scenario.duration_s=0.5"}, "none");
  EXPECT_EQ(j["render"]["backend"], "none");
  EXPECT_FALSE(j["render"].contains("device"));
  EXPECT_EQ(render::processBackend(), render::Backend::kAuto);  // no context was made
}

// The GL libraries are opened when something renders, never linked: a process
// that only flies analytic flights (a campaign's parent and workers) never maps
// libOSMesa, its LLVM or libEGL.
TEST(RenderBackend, AnAnalyticFlightMapsNoGlLibrary) {
  for (const char* lib : {"libOSMesa", "libLLVM", "libEGL", "libGL"}) EXPECT_FALSE(mapped(lib)) << lib << " at start";
  flySummary({"detector.kind=analytic", "scenario.duration_s=0.5"}, "nogl");
  for (const char* lib : {"libOSMesa", "libLLVM", "libEGL", "libGL"}) EXPECT_FALSE(mapped(lib)) << lib << " after the flight";
  EXPECT_TRUE(mapped("libmujoco"));  // the test reads the maps it means to
}

TEST(RenderBackend, ABadValueIsAOneLineErrorNamingTheKey) {
  try {
    (void)scenario({"render.backend=vulkan"});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("render.backend"), std::string::npos) << what;
    EXPECT_NE(what.find("osmesa, egl, auto"), std::string::npos) << what;
    EXPECT_NE(what.find("vulkan"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST(RenderBackend, ASecondBackendInOneProcessIsAOneLineFlightError) {
  (void)flySummary(with(kRendered, "render.backend=osmesa"), "first");
  std::string what;
  try {
    const nlohmann::json j = flySummary(with(kRendered, "render.backend=egl"), "second");
    what = j.value("error", "");
    EXPECT_EQ(j["outcome"], "error");
  } catch (const std::exception& e) {
    what = e.what();
  }
  EXPECT_NE(what.find("render.backend: egl requested, but this process already renders with osmesa"), std::string::npos)
      << what;
  EXPECT_EQ(what.find('\n'), std::string::npos) << what;
}
