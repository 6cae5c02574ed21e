// A flight over the mountain flies bit for bit alike from scene models the
// compiled-model file cache loaded (rmpcatch/sim/model_file_cache.hpp) and
// from models compiled afresh with the cache off.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "rmpcatch/runner/flight.hpp"
#include "rmpcatch/sim/compiled_scene.hpp"
#include "rmpcatch/sim/model_file_cache.hpp"

using namespace rmpcatch;
using namespace rmpcatch::config;
using namespace rmpcatch::runner;
namespace fs = std::filesystem;

namespace {

struct Flown {
  FlightMetrics metrics;
  std::size_t compilations = 0;  ///< MJCF compilations the flight made
  std::size_t hits = 0;          ///< models it loaded from the file cache
};

Flown fly(const std::string& cache) {
  setenv("RMPCATCH_MODEL_CACHE", cache.c_str(), 1);
  sim::forgetCompiledMjcf();  // nothing compiled earlier in this process helps
  const std::size_t compiled = sim::mjcfCompilations();
  const std::size_t hits = sim::modelCacheCounts().hits;
  FlightOptions o;
  o.keep_series = true;
  Flown f;
  f.metrics = runFlight(loadScenario(std::string(RMPCATCH_SOURCE_DIR) + "/config/scenarios/mountain.yaml",
                                     {"detector.kind=analytic", "scenario.duration_s=8"}),
                        o);
  f.compilations = sim::mjcfCompilations() - compiled;
  f.hits = sim::modelCacheCounts().hits - hits;
  setenv("RMPCATCH_MODEL_CACHE", "off", 1);
  return f;
}

std::string clockless(const ScenarioParams& s, const FlightMetrics& m) {
  // Everything but what the clock measures (wall times, real-time factor, compute times in µs).
  nlohmann::json j = summaryJson(s, m);
  for (auto it = j.begin(); it != j.end();) {
    const std::string& k = it.key();
    const bool clock = k.find("wall") != std::string::npos || k.find("real_time") != std::string::npos ||
                       (k.size() > 3 && k.compare(k.size() - 3, 3, "_us") == 0);
    it = clock ? j.erase(it) : std::next(it);
  }
  return j.dump();
}

}  // namespace

TEST(ModelCacheFlight, FliesBitForBitAsFromAFreshCompile) {
  const fs::path dir = fs::temp_directory_path() / ("rmpcatch_model_cache_flight_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const Flown cold = fly(dir.string());  // compiles, stores
  const Flown warm = fly(dir.string());  // loads
  const Flown off = fly("off");          // compiles, stores nothing
  fs::remove_all(dir);
  EXPECT_GE(cold.compilations, 1u);
  EXPECT_EQ(warm.compilations, 0u);
  EXPECT_GE(warm.hits, 1u);
  EXPECT_GE(off.compilations, 1u);
  EXPECT_EQ(off.hits, 0u);

  const ScenarioParams s = loadScenario(std::string(RMPCATCH_SOURCE_DIR) + "/config/scenarios/mountain.yaml", {});
  EXPECT_EQ(clockless(s, warm.metrics), clockless(s, off.metrics));
  EXPECT_EQ(clockless(s, cold.metrics), clockless(s, off.metrics));
  ASSERT_EQ(warm.metrics.series.size(), off.metrics.series.size());
  ASSERT_GT(off.metrics.series.size(), 50u);
  for (std::size_t i = 0; i < off.metrics.series.size(); ++i) {
    const auto& a = warm.metrics.series[i];
    const auto& b = off.metrics.series[i];
    EXPECT_EQ(std::memcmp(&a.distance_m, &b.distance_m, sizeof a.distance_m), 0) << "sample " << i;
    EXPECT_EQ(std::memcmp(&a.altitude_m, &b.altitude_m, sizeof a.altitude_m), 0) << "sample " << i;
    EXPECT_EQ(std::memcmp(&a.horizontal_error_m, &b.horizontal_error_m, sizeof a.horizontal_error_m), 0) << "sample " << i;
  }
}
