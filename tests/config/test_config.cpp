#include <gtest/gtest.h>

#include "util/config_error.hpp"
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "rmpcatch/campaign/campaign.hpp"
#include "rmpcatch/config/config.hpp"
#include "rmpcatch/runner/output.hpp"
#include "rmpcatch/config/scenario.hpp"

namespace fs = std::filesystem;
using namespace rmpcatch;
using namespace rmpcatch::config;
using namespace rmpcatch::runner;
using namespace rmpcatch::campaign;

namespace {
const auto& errorOf = test_util::configErrorOf;
}  // namespace

TEST(Config, DefaultsLoadIntoAValidScenario) {
  const ScenarioParams s = loadScenario(Config::defaults());
  EXPECT_EQ(s.name, "demo");
  EXPECT_EQ(s.world.timestep_s, 0.002);
  EXPECT_EQ(s.carrier_start, Vec3(0, 0, 10));
}

// The defaults are parsed once and each call hands out its own deep copy: an
// overlay on one never shows in the next, and every copy names its files.
TEST(Config, EveryDefaultsCallIsAnIndependentCopy) {
  Config a = Config::defaults();
  const std::string fresh = a.dump();
  a.overlayText("target:\n  speed_mps: 7\n", "my.yaml");
  EXPECT_EQ(loadScenario(a).target_path.speed_mps, 7.0);
  const Config b = Config::defaults();
  EXPECT_EQ(b.dump(), fresh);
  EXPECT_EQ(loadScenario(b).target_path.speed_mps, 2.0);
  EXPECT_EQ(b.root().child("target").fileOf("speed_mps"), "config/sim.yaml");
  EXPECT_EQ(a.root().child("target").fileOf("speed_mps"), "my.yaml");
}

// A derived configuration shares its base's nodes; overlays copy what they
// change. It must be the clone it stands for: the same tree (dump and the
// resolved scenario), origins and errors, and neither sees the other's overlays.
TEST(Config, ADerivedConfigurationIsTheCloneItStandsFor) {
  Config base = Config::defaults();
  base.overlayText("target:\n  speed_mps: 3\ncarrier:\n  start: [1, 2, 9]\n", "scene.yaml");
  const std::string base_dump = base.dump();
  const std::vector<std::pair<std::string, std::string>> overlays = {
      {"target:\n  path: random\n", "cell.yaml"},
      {"scenario:\n  duration_s: 4\ntarget:\n  speed_mps: 1.5\n", "axes"},
      {"controller: {rate_hz: 250}\n", "--set"},
      {"target:\n  speed_mps: 2.5\n", "later.yaml"},
  };
  Config cloned = base.clone();
  Config derived = base.derive();
  for (const auto& [text, origin] : overlays) {
    cloned.overlayText(text, origin);
    derived.overlayText(text, origin);
    EXPECT_EQ(derived.dump(), cloned.dump()) << origin;
  }
  EXPECT_EQ(yamlToJson(derived.tree()), yamlToJson(cloned.tree()));
  for (const char* key : {"speed_mps", "path", "start"}) {
    for (const char* section : {"target", "carrier"}) {
      if (!cloned.root().child(section).has(key)) continue;
      EXPECT_EQ(derived.root().child(section).fileOf(key), cloned.root().child(section).fileOf(key)) << key;
    }
  }
  EXPECT_EQ(derived.root().child("scenario").fileOf("duration_s"), "axes");
  const ScenarioParams from_clone = loadScenario(cloned);
  const ScenarioParams from_derived = loadScenario(std::move(derived));
  EXPECT_EQ(from_derived.config.resolved(), from_clone.config.resolved());
  EXPECT_EQ(from_derived.config.dump(), cloned.dump());
  EXPECT_EQ(from_derived.target_path.speed_mps, 2.5);
  EXPECT_EQ(base.dump(), base_dump);  // the base never sees a derived overlay

  // ... nor a derived one a later overlay of the base; and errors are the clone's.
  Config second = base.derive();
  base.overlayText("target:\n  speed_mps: 4\n", "base-later.yaml");
  EXPECT_EQ(second.dump(), base_dump);
  EXPECT_EQ(loadScenario(base).target_path.speed_mps, 4.0);
  for (const std::string bad : {"target:\n  sped_mps: 3\n", "target: 3\n", "scenario:\n  pilot: rmp\n",
                                "target:\n  path: linear\n  nope: 1\n"}) {
    Config c = Config::defaults().clone();
    Config d = Config::defaults().derive();
    const std::string want = errorOf([&] { c.overlayText(bad, "bad.yaml"); });
    EXPECT_NE(want.find("bad.yaml: "), std::string::npos) << want;
    EXPECT_EQ(errorOf([&] { d.overlayText(bad, "bad.yaml"); }), want);
  }
  // A map open to any key (here the empty root) takes new keys in the same way.
  Config open_in_place;
  Config open_base;
  Config open_derived = open_base.derive();
  const std::string open_error = errorOf([&] { open_in_place.overlayText("a: 1\nb: 2\n", "open.yaml"); });
  EXPECT_NE(open_error.find("open.yaml: b: unknown key (allowed here: a)"), std::string::npos) << open_error;
  EXPECT_EQ(errorOf([&] { open_derived.overlayText("a: 1\nb: 2\n", "open.yaml"); }), open_error);
}

TEST(Config, UnknownKeyNamesFileKeyAndAllowedKeys) {
  Config c = Config::defaults();
  const std::string e = errorOf([&] { c.overlayText("target:\n  sped_mps: 3\n", "my.yaml"); });
  EXPECT_NE(e.find("my.yaml: target.sped_mps: unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("speed_mps"), std::string::npos) << e;
}

TEST(Config, OutOfRangeNamesFileKeyAndRange) {
  Config c = Config::defaults();
  c.overlayText("target:\n  speed_mps: 45\n", "my.yaml");
  const std::string e = errorOf([&] { loadScenario(c); });
  EXPECT_EQ(e, "my.yaml: target.speed_mps: must be in [0, 20], got 45");
}

TEST(Config, WrongTypeIsRejected) {
  Config c = Config::defaults();
  c.overlayText("sim:\n  timestep_s: fast\n", "t.yaml");
  const std::string e = errorOf([&] { loadScenario(c); });
  EXPECT_NE(e.find("t.yaml: sim.timestep_s: must be a number in [1e-05, 0.01], got 'fast'"), std::string::npos) << e;
}

// Numbers read as the standard stream reads them (the loader's only way before
// its from_chars fast path), to the bit; what it rejected stays rejected. "+1.5"
// and the subnormal go the stream's way.
TEST(Config, NumbersReadAsTheStreamReadsThem) {
  for (const char* text : {"0", "-0", "1", "10", "0.1", "-0.25", ".5", "5.", "-.5", "1e-3", "1.5E+2", "2e0",
                           "0.30000000000000004", "123456789012345678", "6.02214076e23", "007.5",
                           "2.2250738585072014e-308", "1.7976931348623157e308", "+1.5", "4.9e-324"}) {
    SCOPED_TRACE(text);
    std::istringstream is(text);
    is.imbue(std::locale::classic());
    double expected = 0.0;
    is >> expected;
    ASSERT_FALSE(is.fail());
    const ConfigNode node(YAML::Load(std::string("x: ") + text), "", nullptr);
    const double got = node.getDouble("x");
    EXPECT_EQ(std::memcmp(&got, &expected, sizeof got), 0) << got << " vs " << expected;
  }
  for (const char* text : {"1.5abc", "nan", "0x10", "1e400", "-", ".", "1,5", "1e"}) {
    SCOPED_TRACE(text);
    const ConfigNode node(YAML::Load(std::string("x: '") + text + "'"), "", nullptr);
    EXPECT_THROW(node.getDouble("x"), ConfigError);
  }
}

TEST(Config, NonPositiveTimestepIsRejected) {
  Config c = Config::defaults();
  c.overlaySet("sim.timestep_s=0");
  const std::string e = errorOf([&] { loadScenario(c); });
  EXPECT_NE(e.find("sim.timestep_s: must be in [1e-05, 0.01]"), std::string::npos) << e;
  EXPECT_NE(e.find("--set"), std::string::npos) << e;
}

TEST(Config, MalformedYamlNamesLine) {
  Config c = Config::defaults();
  const std::string e = errorOf([&] { c.overlayText("target:\n  speed_mps: [1, 2\n", "bad.yaml"); });
  EXPECT_NE(e.find("bad.yaml: malformed YAML at line"), std::string::npos) << e;
}

TEST(Config, MissingFileIsAnError) {
  Config c = Config::defaults();
  const std::string e = errorOf([&] { c.overlayFile("/nonexistent/x.yaml"); });
  EXPECT_EQ(e, "/nonexistent/x.yaml: cannot open file (No such file or directory)");
}

TEST(Config, OnlyARegularFileIsAConfigFileNotADirectoryOrFifo) {
  // A directory reads as empty text (= silently the embedded defaults) and a
  // FIFO blocks until a writer comes: both must be refused, in one line, by
  // every caller of the loader (run, campaign, Python).
  const fs::path dir = fs::temp_directory_path() / ("rmpcatch_cfg_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string fifo = (dir / "fifo.yaml").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  Config c = Config::defaults();
  EXPECT_EQ(errorOf([&] { c.overlayFile(dir.string()); }), dir.string() + ": not a file (a directory)");
  EXPECT_EQ(errorOf([&] { readConfigFile(fifo); }), fifo + ": not a file (a FIFO)");
  EXPECT_EQ(errorOf([&] { loadScenario(dir.string(), {}); }), dir.string() + ": not a file (a directory)");
  EXPECT_EQ(errorOf([&] { loadCampaign(dir.string(), {}); }), dir.string() + ": not a file (a directory)");
  const std::string file = (dir / "ok.yaml").string();
  std::ofstream(file) << "target:\n  speed_mps: 3.5\n";
  EXPECT_EQ(readConfigFile(file), "target:\n  speed_mps: 3.5\n");
  fs::remove_all(dir);
}

TEST(Config, SetOverridesDottedKeyAndKeepsSiblings) {
  Config c = Config::defaults();
  c.overlaySet("target.speed_mps=4");
  c.overlaySet("carrier.start=[1, 2, 12]");
  const ScenarioParams s = loadScenario(c);
  EXPECT_EQ(s.target_path.speed_mps, 4.0);
  EXPECT_EQ(s.carrier_start, Vec3(1, 2, 12));
  EXPECT_EQ(s.target_path.kind, sim::PathKind::kLinear);  // untouched sibling
}

TEST(Config, SetRejectsUnknownKeyAndBadSyntax) {
  Config c = Config::defaults();
  EXPECT_NE(errorOf([&] { c.overlaySet("target.nope=1"); }).find("target.nope: unknown key"), std::string::npos);
  EXPECT_NE(errorOf([&] { c.overlaySet("novalue"); }).find("expected key=value"), std::string::npos);
}

TEST(Config, EnumListsAllowedValues) {
  Config c = Config::defaults();
  c.overlaySet("target.path=spiral");
  const std::string e = errorOf([&] { loadScenario(c); });
  EXPECT_NE(e.find("target.path: must be one of {stationary, linear, random, scripted, zigzag, turn, recorded, evader}, got 'spiral'"),
            std::string::npos)
      << e;
}

TEST(Config, RateMustDivideThePhysicsRate) {
  Config c = Config::defaults();
  c.overlaySet("sim.log_rate_hz=300");
  const std::string e = errorOf([&] { loadScenario(c); });
  EXPECT_NE(e.find("sim.log_rate_hz: must divide the physics rate"), std::string::npos) << e;
}

TEST(Config, EveryShippedScenarioLoads) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(RMPCATCH_SOURCE_DIR) + "/config/scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    ++n;
    try {
      loadScenario(e.path().string(), {});
    } catch (const ConfigError& err) {
      ADD_FAILURE() << err.what();
    }
  }
  EXPECT_GE(n, 2);
}

#include "rmpcatch/config/load_controller.hpp"

TEST(Config, ControllerYamlDefaultsEqualTheStructDefaults) {
  const control::ControllerParams a = loadControllerParams(Config::defaults().section("controller"));
  const control::ControllerParams b{};
  EXPECT_EQ(a.rate_hz, b.rate_hz);
  EXPECT_EQ(a.kp_xy_per_s2, b.kp_xy_per_s2);
  EXPECT_EQ(a.kp_z_per_s2, b.kp_z_per_s2);
  EXPECT_EQ(a.kv_xy_per_s, b.kv_xy_per_s);
  EXPECT_EQ(a.kv_z_per_s, b.kv_z_per_s);
  EXPECT_EQ(a.ki_xy_per_s3, b.ki_xy_per_s3);
  EXPECT_EQ(a.ki_z_per_s3, b.ki_z_per_s3);
  EXPECT_EQ(a.integral_limit_mps2, b.integral_limit_mps2);
  EXPECT_EQ(a.acceleration_feedforward, b.acceleration_feedforward);
  EXPECT_EQ(a.max_tilt_deg, b.max_tilt_deg);
  EXPECT_EQ(a.thrust_min_fraction, b.thrust_min_fraction);
  EXPECT_EQ(a.thrust_max_fraction, b.thrust_max_fraction);
  EXPECT_EQ(a.attitude_gain_per_s, b.attitude_gain_per_s);
  EXPECT_EQ(a.rate_limit_radps, b.rate_limit_radps);
  EXPECT_EQ(a.rate_gain_per_s, b.rate_gain_per_s);
}

#include "rmpcatch/config/load_perception.hpp"
#include "rmpcatch/config/load_planner.hpp"

TEST(Config, PlannerYamlDefaultsEqualTheStructDefaults) {
  const planner::PlannerParams a = loadPlannerParams(Config::defaults().section("planner"));
  const planner::PlannerParams b{};
  EXPECT_EQ(a.f_max_mps2, b.f_max_mps2);
  EXPECT_EQ(a.num_points, b.num_points);
  EXPECT_EQ(a.dt_s, b.dt_s);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(a.damping[i].beta_uv, b.damping[i].beta_uv) << i;
    EXPECT_EQ(a.damping[i].beta_d, b.damping[i].beta_d) << i;
    EXPECT_EQ(a.damping[i].beta_d2g, b.damping[i].beta_d2g) << i;
    EXPECT_EQ(a.damping[i].alpha_d2g, b.damping[i].alpha_d2g) << i;
  }
  for (std::size_t m = 0; m < planner::kModeCount; ++m) {
    const auto& x = a.modes[m];
    const auto& y = b.modes[m];
    EXPECT_EQ(x.a_u, y.a_u) << m;
    EXPECT_EQ(x.a_v, y.a_v) << m;
    EXPECT_EQ(x.a_d, y.a_d) << m;
    EXPECT_EQ(x.a_d2g, y.a_d2g) << m;
    EXPECT_EQ(x.image_z_column_scale, y.image_z_column_scale) << m;
    EXPECT_EQ(x.d_goal_m, y.d_goal_m) << m;
    EXPECT_EQ(x.image_damper, y.image_damper) << m;
    EXPECT_EQ(x.distance_damper, y.distance_damper) << m;
    EXPECT_EQ(x.beta_d_scale, y.beta_d_scale) << m;
    EXPECT_EQ(x.dampers_off_below_m, y.dampers_off_below_m) << m;
    EXPECT_EQ(x.summation, y.summation) << m;
  }
  EXPECT_EQ(a.ground_enter_altitude_m, b.ground_enter_altitude_m);
  EXPECT_EQ(a.ground_exit_altitude_m, b.ground_exit_altitude_m);
  EXPECT_EQ(a.recover_distance_enter_m, b.recover_distance_enter_m);
  EXPECT_EQ(a.recover_distance_exit_m, b.recover_distance_exit_m);
  EXPECT_EQ(a.catch_no_recover_below_m, b.catch_no_recover_below_m);
  EXPECT_EQ(a.accel_limit_mps2, b.accel_limit_mps2);
}

TEST(Config, TargetSpeedPicksTheDampingColumnUnlessSetExplicitly) {
  Config c = Config::defaults();
  c.overlaySet("target.speed_mps=4");
  EXPECT_EQ(loadScenario(c).planner.target_speed_mps, 4.0);
  c.overlaySet("target.path=stationary");
  EXPECT_EQ(loadScenario(c).planner.target_speed_mps, 0.0);
  c.overlaySet("planner.target_speed_mps=2");
  EXPECT_EQ(loadScenario(c).planner.target_speed_mps, 2.0);
}

TEST(Config, CatchingSwitchIsThePlannerKey) {
  Config c = Config::defaults();
  EXPECT_TRUE(loadScenario(c).catch_enabled);
  c.overlaySet("planner.switches.catching_enabled=false");
  const ScenarioParams s = loadScenario(c);
  EXPECT_FALSE(s.catch_enabled);
  EXPECT_FALSE(s.planner.catching_enabled);
}

TEST(Config, PerceptionDefaultsGiveTheSpecCamera) {
  const flight::PerceptionParams p = loadPerception(Config::defaults().root(), false);
  EXPECT_EQ(p.intrinsics.width_px, 2048);
  EXPECT_EQ(p.intrinsics.height_px, 1536);
  EXPECT_EQ(p.intrinsics.fx_px, 1140.0);
  EXPECT_NEAR(p.fovyDeg(), 2 * std::atan(768.0 / 1140.0) * 180 / M_PI, 1e-12);
  EXPECT_EQ(p.timing.rate_hz, 30.0);
  EXPECT_TRUE(p.noise.enabled);
  EXPECT_EQ(p.noise.std_px, 3.0);
  EXPECT_EQ(p.noise.correlation_time_s, 0.5);
}

TEST(Config, GimbalKeysLoadInDegreesAndAreChecked) {
  const flight::PerceptionParams d = loadPerception(Config::defaults().root(), false);
  EXPECT_FALSE(d.gimbal.enabled);  // the fixed upward camera by default
  Config c = Config::defaults();
  c.overlaySet("camera.gimbal.enabled=true");
  c.overlaySet("camera.gimbal.max_angle_deg=60");
  c.overlaySet("camera.gimbal.rate_dps=180");
  const flight::PerceptionParams p = loadPerception(c.root(), false);
  EXPECT_TRUE(p.gimbal.enabled);
  EXPECT_NEAR(p.gimbal.max_angle_rad, M_PI / 3.0, 1e-15);
  EXPECT_NEAR(p.gimbal.rate_rad_s, M_PI, 1e-15);
  Config bad = Config::defaults();
  bad.overlaySet("camera.gimbal.max_angle_deg=95");
  EXPECT_EQ(errorOf([&] { loadScenario(bad); }), "--set: camera.gimbal.max_angle_deg: must be in (0, 90], got 95");
  bad = Config::defaults();
  bad.overlaySet("camera.gimbal.rate_dps=0");
  EXPECT_EQ(errorOf([&] { loadScenario(bad); }).rfind("--set: camera.gimbal.rate_dps: must be in (0, 3600]", 0), 0u);
}

TEST(Config, NonSquarePixelsAreRejected) {
  Config c = Config::defaults();
  c.overlaySet("camera.fy_px=1000");
  const std::string e = errorOf([&] { loadScenario(c); });
  EXPECT_NE(e.find("camera.fy_px"), std::string::npos) << e;
}

TEST(Config, WaypointErrorNamesTheScenarioFileAndTheEntry) {
  Config c = Config::defaults();
  c.overlayText("carrier:\n  waypoints: [[0, 0, 10], [1, 2, nope]]\n", "scn.yaml");
  const std::string e = errorOf([&] { loadScenario(c); });
  EXPECT_EQ(e.rfind("scn.yaml: carrier.waypoints[1][2]: must be a number", 0), 0u) << e;
  Config d = Config::defaults();
  d.overlayText("carrier:\n  waypoints: [[0, 0, 10], 5]\n", "scn.yaml");
  const std::string e2 = errorOf([&] { loadScenario(d); });
  EXPECT_EQ(e2.rfind("scn.yaml: carrier.waypoints[1]: must be [x, y, z]", 0), 0u) << e2;
}

TEST(Config, ListEntryErrorsNameTheFileTheListCameFrom) {
  Config c = Config::defaults();
  c.overlayText("carrier:\n  start: [0, 0, 1e9]\n", "scn.yaml");
  const std::string e = errorOf([&] { loadScenario(c); });
  EXPECT_EQ(e.rfind("scn.yaml: carrier.start[2]: must be in [-10000, 10000]", 0), 0u) << e;
}

TEST(Config, UnknownKeyInAListEntryIsRejectedByTheSharedCheck) {
  Config c = Config::defaults();
  c.overlayText("target:\n  path: scripted\n  waypoints: [{position: [0, 0, 12], speed: 2}]\n", "scn.yaml");
  const std::string e = errorOf([&] { loadScenario(c); });
  EXPECT_NE(e.find("target.waypoints[0].speed: unknown key (allowed here: position, speed_mps)"), std::string::npos) << e;
}

TEST(Config, ControllerRangesAreTheOnesValidateChecks) {
  // One statement of each range (control::limits): the loader's error prints it,
  // and validate() rejects the same value set from code.
  Config c = Config::defaults();
  c.overlayText("controller:\n  thrust:\n    max_tilt_deg: 90\n", "scn.yaml");
  const std::string e = errorOf([&] { loadScenario(c); });
  EXPECT_NE(e.find("controller.thrust.max_tilt_deg: must be in " + control::limits::kMaxTilt.str()), std::string::npos)
      << e;
  control::ControllerParams p;
  p.max_tilt_deg = 90.0;
  EXPECT_THROW(control::validate(p), std::invalid_argument);
  p.max_tilt_deg = 89.0;
  EXPECT_NO_THROW(control::validate(p));
}

TEST(Config, ParseYamlNamesOriginLineAndColumn) {
  const std::string e = errorOf([] { parseYaml("a: [1, 2\nb: 3\n", "x.yaml"); });
  EXPECT_EQ(e.rfind("x.yaml: malformed YAML at line", 0), 0u) << e;
  EXPECT_NE(e.find("column"), std::string::npos) << e;
}

TEST(Config, AMovedKeySaysWhereItWent) {
  Config c = Config::defaults();
  const std::string e = errorOf([&] { c.overlayText("scenario:\n  pilot: planner\n", "old.yaml"); });
  EXPECT_EQ(e, "old.yaml: scenario.pilot: moved to pilot.kind (planner is now rmp; waypoints, hover unchanged)");
}

TEST(Config, PilotKindIsOneOfTheRegisteredPilots) {
  Config c = Config::defaults();
  c.overlayText("pilot:\n  kind: autopilot\n", "p.yaml");
  const std::string e = errorOf([&] { loadScenario(c); });
  EXPECT_EQ(e, "p.yaml: pilot.kind: must be one of {rmp, interceptor, waypoints, hover, pursuit, pn, learned, ambush, python}, got 'autopilot'");
}

TEST(Config, PilotPythonIsAnImportPathGivenWithKindPythonOnly) {
  EXPECT_EQ(loadScenario("", {}).pilot.python, "");
  const ScenarioParams s = loadScenario("", {"pilot.kind=python", "pilot.python=my_pilots.chase:Chase.Inner"});
  EXPECT_EQ(s.pilot.kind, "python");
  EXPECT_EQ(s.pilot.python, "my_pilots.chase:Chase.Inner");
  EXPECT_EQ(errorOf([] { loadScenario("", {"pilot.kind=python"}); }),
            "--set: pilot.kind: python needs pilot.python, the pilot's import path module:Class (e.g. my_pilots:Chase)");
  EXPECT_EQ(errorOf([] { loadScenario("", {"pilot.python=a:B"}); }),
            "--set: pilot.python: set only with pilot.kind python (pilot.kind is rmp)");
  for (const char* bad : {"mod", "'mod:'", ":Cls", "a:b:c", "1mod:C", "mod:C()", "a..b:C", "mod.:C", "mod:C-x", "m od:C"}) {
    const std::string e = errorOf([bad] { loadScenario("", {"pilot.kind=python", std::string("pilot.python=") + bad}); });
    std::string text = bad;
    if (text.front() == '\'') text = text.substr(1, text.size() - 2);  // YAML quotes
    EXPECT_NE(e.find("pilot.python: '" + text + "' is not an import path module:Class"), std::string::npos) << e;
  }
}

TEST(Config, CatchRuleDragAndBorderBlobsFollowTheWorldNeverThePilot) {
  using Rule = flight::OutcomeParams::CatchRule;
  const ScenarioParams def = loadScenario("", {});
  EXPECT_EQ(def.outcome.catch_rule, Rule::kNet);  // the field world, the default
  EXPECT_TRUE(def.world.aero.enabled);
  EXPECT_FALSE(def.wind.enabled());
  const ScenarioParams thesis = loadScenario("", {"world.profile=thesis"});
  EXPECT_EQ(thesis.outcome.catch_rule, Rule::kBox);  // the SPEC's
  EXPECT_FALSE(thesis.world.aero.enabled);
  // The thesis planner alone does not choose the world: it flies the field world.
  const ScenarioParams planner_only = loadScenario("", {"planner.profile=thesis"});
  EXPECT_EQ(planner_only.outcome.catch_rule, Rule::kNet);
  EXPECT_TRUE(planner_only.world.aero.enabled);
  EXPECT_TRUE(planner_only.perception.rendered.drop_border_blobs);
  const ScenarioParams mixed =
      loadScenario("", {"world.profile=thesis", "outcome.catch_rule=net", "vehicle.aerodynamics=on"});
  EXPECT_EQ(mixed.outcome.catch_rule, Rule::kNet);
  EXPECT_TRUE(mixed.world.aero.enabled);
  EXPECT_FALSE(loadScenario("", {"vehicle.aerodynamics=off"}).world.aero.enabled);
  EXPECT_EQ(loadScenario("", {"outcome.catch_rule=box"}).outcome.catch_rule, Rule::kBox);
  // Border-cut blobs: dropped in the field world, measured in the thesis's.
  EXPECT_TRUE(def.perception.rendered.drop_border_blobs);
  EXPECT_FALSE(thesis.perception.rendered.drop_border_blobs);
  EXPECT_TRUE(loadScenario("", {"world.profile=thesis", "detector.border_blobs=drop"}).perception.rendered.drop_border_blobs);
  EXPECT_EQ(errorOf([] { loadScenario("", {"world.profile=moon"}); }),
            "--set: world.profile: must be one of {field, thesis}, got 'moon'");
  EXPECT_FALSE(loadScenario("", {"detector.border_blobs=keep"}).perception.rendered.drop_border_blobs);
  EXPECT_EQ(errorOf([] { loadScenario("", {"detector.border_blobs=cut"}); }),
            "--set: detector.border_blobs: must be one of {auto, keep, drop}, got 'cut'");
}

TEST(Config, WindKeysLoadAndAreChecked) {
  const ScenarioParams s = loadScenario(
      "", {"wind.mean_mps=[3, 0, 0]", "wind.turbulence.enabled=true",
           "wind.gusts=[{start_s: 2, duration_s: 1.5, peak_mps: [0, 4, 0]}]"});
  EXPECT_EQ(s.wind.mean_mps, Vec3(3, 0, 0));
  EXPECT_TRUE(s.wind.turbulence.enabled);
  ASSERT_EQ(s.wind.gusts.size(), 1u);
  EXPECT_EQ(s.wind.gusts[0].peak_mps, Vec3(0, 4, 0));
  EXPECT_EQ(s.wind.gusts[0].duration_s, 1.5);
  std::string e = errorOf([] { loadScenario("", {"wind.mean_mps=[80, 0, 0]"}); });
  EXPECT_NE(e.find("wind.mean_mps"), std::string::npos) << e;
  EXPECT_NE(e.find("[-50, 50]"), std::string::npos) << e;
  e = errorOf([] { loadScenario("", {"wind.gusts=[{start_s: 2, length_s: 1}]"}); });
  EXPECT_NE(e.find("length_s"), std::string::npos) << e;
  e = errorOf([] { loadScenario("", {"outcome.catch_rule=bag"}); });
  EXPECT_NE(e.find("outcome.catch_rule"), std::string::npos) << e;
  EXPECT_NE(e.find("net"), std::string::npos) << e;
  e = errorOf([] { loadScenario("", {"outcome.capture_speed_max_mps=0"}); });
  EXPECT_NE(e.find("outcome.capture_speed_max_mps"), std::string::npos) << e;
}

TEST(Config, RandomizationKeys) {
  const ScenarioParams s = loadScenario("", {"randomize.enabled=true", "detector.kind=analytic",
                                             "randomize.mass_fraction=0.2"});
  EXPECT_TRUE(s.randomize.enabled);
  EXPECT_EQ(s.randomize.mass_fraction, 0.2);
  // The rendered detector (the default) tilts its camera too.
  EXPECT_EQ(errorOf([] { loadScenario("", {"randomize.enabled=true"}); }), "");
  std::string e = errorOf([] { loadScenario("", {"randomize.mass_fraction=0.7"}); });
  EXPECT_NE(e.find("randomize.mass_fraction"), std::string::npos) << e;
  EXPECT_NE(e.find("[0, 0.5]"), std::string::npos) << e;
}

namespace {
// A --set that must fail with one line naming the --set, its key and what the key may be.
struct BadSet {
  const char* set;
  const char* key;
  const char* allowed;
};
void expectOneLineErrors(const std::vector<BadSet>& bad) {
  for (const BadSet& b : bad) {
    const std::string e = errorOf([&] { loadScenario("", {b.set}); });
    EXPECT_NE(e.find("--set"), std::string::npos) << b.set << " -> " << e;
    EXPECT_NE(e.find(b.key), std::string::npos) << b.set << " -> " << e;
    EXPECT_NE(e.find(b.allowed), std::string::npos) << b.set << " -> " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << "one line: " << e;
  }
}
}  // namespace

TEST(Config, RotorFailureKeysLoadAndAreChecked) {
  const ScenarioParams none = loadScenario(Config::defaults());
  EXPECT_TRUE(none.rotor_failures.empty());
  EXPECT_EQ(none.rotor_failure_detect_delay_s, 0.0);
  const ScenarioParams s = loadScenario(
      "", {"vehicle.rotor_failures=[{rotor: 4, at_s: 2.5, efficiency: 0.5}, {rotor: 1, at_s: 7, efficiency: 0}]",
           "vehicle.rotor_failure_detect_delay_s=0.05"});
  ASSERT_EQ(s.rotor_failures.size(), 2u);
  EXPECT_EQ(s.rotor_failures[0].rotor, 4);
  EXPECT_EQ(s.rotor_failures[0].at_s, 2.5);
  EXPECT_EQ(s.rotor_failures[0].efficiency, 0.5);
  EXPECT_EQ(s.rotor_failures[1].rotor, 1);
  EXPECT_EQ(s.rotor_failures[1].efficiency, 0.0);
  EXPECT_EQ(s.rotor_failure_detect_delay_s, 0.05);

  expectOneLineErrors({
      {"vehicle.rotor_failures=[{rotor: 6, at_s: 1, efficiency: 0}]", "vehicle.rotor_failures[0].rotor", "[0, 5], got 6"},
      {"vehicle.rotor_failures=[{rotor: -1, at_s: 1, efficiency: 0}]", "vehicle.rotor_failures[0].rotor", "[0, 5]"},
      {"vehicle.rotor_failures=[{rotor: 0, at_s: 1, efficiency: 1}]", "vehicle.rotor_failures[0].efficiency",
       "[0, 1), got 1"},
      {"vehicle.rotor_failures=[{rotor: 0, at_s: 1, efficiency: -0.2}]", "vehicle.rotor_failures[0].efficiency",
       "[0, 1)"},
      {"vehicle.rotor_failures=[{rotor: 0, at_s: -1, efficiency: 0}]", "vehicle.rotor_failures[0].at_s",
       "[0, 3600], got -1"},
      {"vehicle.rotor_failures=[{rotor: 0, at_s: 1, efficiency: 0}, {rotor: 2, at_s: 1, efficency: 0}]",
       "vehicle.rotor_failures[1].efficency", "unknown key"},
      {"vehicle.rotor_failure_detect_delay_s=20", "vehicle.rotor_failure_detect_delay_s", "[0, 10], got 20"},
  });
}

TEST(Config, DecoyKeys) {
  EXPECT_EQ(loadScenario("", {"decoys.count=3", "detector.kind=analytic"}).decoys.count, 3);
  EXPECT_EQ(loadScenario("", {"decoys.count=3"}).decoys.count, 3);  // the rendered detector, by default
  std::string e = errorOf([] { loadScenario("", {"decoys.count=13", "detector.kind=analytic"}); });
  EXPECT_NE(e.find("[0, 12]"), std::string::npos) << e;
  e = errorOf([] { loadScenario("", {"decoys.distance_min_m=9", "decoys.distance_max_m=3"}); });
  EXPECT_NE(e.find("decoys.distance_max_m"), std::string::npos) << e;
  const auto d = loadScenario("", {"decoys.designation_std_m=2", "decoys.designation_period_s=1"}).decoys;
  EXPECT_EQ(d.designation_std_m, 2.0);
  EXPECT_EQ(d.designation_period_s, 1.0);
  e = errorOf([] { loadScenario("", {"decoys.designation_std_m=-1"}); });
  EXPECT_NE(e.find("decoys.designation_std_m"), std::string::npos) << e;
  EXPECT_NE(e.find("[0, 100]"), std::string::npos) << e;
  e = errorOf([] { loadScenario("", {"decoys.designation_accel_std_mps2=60"}); });
  EXPECT_NE(e.find("decoys.designation_accel_std_mps2"), std::string::npos) << e;
}

TEST(Config, DecoyKindsAreDataTheEmbeddedOnesAreTheCodesDefaults) {
  const auto kinds = loadScenario("", {}).decoys.kinds;
  const auto code = sim::defaultDecoyKinds();
  ASSERT_EQ(kinds.size(), code.size());
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    EXPECT_EQ(kinds[i].look, code[i].look) << i;
    EXPECT_EQ(kinds[i].path, code[i].path) << i;
    EXPECT_EQ(kinds[i].speed_mps, code[i].speed_mps) << i;
    EXPECT_EQ(kinds[i].random_dphi_rad, code[i].random_dphi_rad) << i;  // bit for bit: the same flights
  }
  const auto two = loadScenario("", {"decoys.kinds=[{look: drone, path: zigzag, speed_mps: 3}, "
                                     "{look: bird, path: random, speed_mps: 6, random_dphi_deg: 10}]"})
                       .decoys.kinds;
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0].look, sim::DecoyLook::kDrone);
  EXPECT_EQ(two[0].path, sim::PathKind::kZigzag);
  EXPECT_LT(two[0].random_dphi_rad, 0.0);  // absent: the target's
  EXPECT_NEAR(two[1].random_dphi_rad, 10.0 * M_PI / 180.0, 1e-15);
}

TEST(Config, BadDecoyKindsAreOneLineErrorsNamingKeyAndAllowedValues) {
  expectOneLineErrors({
      {"decoys.kinds=[{look: kite, path: linear, speed_mps: 2}]", "decoys.kinds[0].look", "bird"},
      {"decoys.kinds=[{look: bird, path: scripted, speed_mps: 2}]", "decoys.kinds[0].path", "stationary"},
      {"decoys.kinds=[{look: bird, path: linear, speed_mps: 2}, {look: bird, path: linear, speed_mps: 25}]",
       "decoys.kinds[1].speed_mps", "[0, 20], got 25"},
      {"decoys.kinds=[{look: bird, path: random, speed_mps: 2, random_dphi_deg: 200}]",
       "decoys.kinds[0].random_dphi_deg", "[0, 180]"},
      {"decoys.kinds=[{look: bird, path: linear, speed_mps: 2, colour: red}]", "colour", ""},
      {"decoys.kinds=[{look: bird, path: linear}]", "decoys.kinds[0].speed_mps", ""},
  });
  const std::string e = errorOf([] { loadScenario("", {"decoys.count=2", "decoys.kinds=[]"}); });
  EXPECT_NE(e.find("decoys.kinds"), std::string::npos) << e;
  EXPECT_NE(e.find("at least one"), std::string::npos) << e;
  EXPECT_NO_THROW(loadScenario("", {"decoys.kinds=[]"}));  // no decoys, no kinds needed
}

TEST(Config, EstimatorKeysDefaultToTheEstimatorsOwnDefaultsAndAreChecked) {
  const estimation::EstimatorParams d;  // the C++ defaults
  const estimation::EstimatorParams p = loadScenario("", {}).estimator;
  ASSERT_EQ(p.models.size(), d.models.size());
  for (std::size_t i = 0; i < d.models.size(); ++i) {
    EXPECT_EQ(p.models[i].kind, d.models[i].kind);
    EXPECT_EQ(p.models[i].process_noise_psd, d.models[i].process_noise_psd);
    EXPECT_EQ(p.models[i].mean_sojourn_s, d.models[i].mean_sojourn_s);
    EXPECT_EQ(p.models[i].initial_probability, d.models[i].initial_probability);
  }
  EXPECT_EQ(p.cv_acceleration_std_m_s2, d.cv_acceleration_std_m_s2);
  EXPECT_EQ(p.init_velocity_std_m_s, d.init_velocity_std_m_s);
  EXPECT_EQ(p.init_acceleration_std_m_s2, d.init_acceleration_std_m_s2);
  EXPECT_EQ(p.gate_probability, d.gate_probability);
  EXPECT_EQ(p.gate_extra_std_m, d.gate_extra_std_m);
  EXPECT_EQ(p.reinit_after_rejections, d.reinit_after_rejections);
  EXPECT_EQ(p.history_s, d.history_s);
  EXPECT_EQ(p.lost_after_s, d.lost_after_s);
  EXPECT_EQ(p.lost_position_std_m, d.lost_position_std_m);
  EXPECT_EQ(p.noise.white_std_px, d.noise.white_std_px);
  EXPECT_EQ(p.noise.white_depth_fraction, d.noise.white_depth_fraction);

  const auto one = loadScenario(
      "", {"estimator.models=[{kind: constant_acceleration, process_noise_psd: 2, mean_sojourn_s: 3, initial_probability: 1}]",
           "estimator.gate_probability=0.99"}).estimator;
  ASSERT_EQ(one.models.size(), 1u);
  EXPECT_EQ(one.models[0].kind, estimation::MotionModelKind::kConstantAcceleration);
  EXPECT_EQ(one.models[0].process_noise_psd, 2.0);
  EXPECT_EQ(one.gate_probability, 0.99);

  std::string e = errorOf([] { loadScenario("", {"estimator.models=[]"}); });
  EXPECT_NE(e.find("estimator.models"), std::string::npos) << e;
  e = errorOf([] {
    loadScenario("", {"estimator.models=[{kind: cv, process_noise_psd: 1, mean_sojourn_s: 1, initial_probability: 1}]"});
  });
  EXPECT_NE(e.find("estimator.models[0].kind"), std::string::npos) << e;
  e = errorOf([] { loadScenario("", {"estimator.gate_probability=1"}); });
  EXPECT_NE(e.find("(0, 1)"), std::string::npos) << e;
  e = errorOf([] {
    loadScenario("", {"estimator.models=[{kind: constant_velocity, process_noise_psd: 1, mean_sojourn_s: 1, "
                      "initial_probability: 0}]"});
  });
  EXPECT_NE(e.find("initial_probability"), std::string::npos) << e;
}

// --- rules across keys name the key the user set (issue 21) -----------------

TEST(Config, CrossKeyErrorNamesTheTimestepTheUserSetNotTheDefaultRate) {
  Config c = Config::defaults();
  c.overlayText("sim:\n  timestep_s: 0.004\n", "my.yaml");  // 250 Hz: the default 100 Hz log rate does not divide it
  const std::string e = errorOf([&] { loadScenario(c); });
  EXPECT_EQ(e.rfind("my.yaml: sim.timestep_s: sim.log_rate_hz must divide the physics rate 250 Hz", 0), 0u) << e;
}

TEST(Config, CrossKeyErrorNamesTheFocalLengthTheUserSet) {
  Config c = Config::defaults();
  c.overlayText("camera:\n  fx_px: 1000\n", "my.yaml");
  const std::string e = errorOf([&] { loadScenario(c); });
  EXPECT_EQ(e.rfind("my.yaml: camera.fx_px: camera.fy_px ", 0), 0u) << e;
  EXPECT_NE(e.find("must equal fy"), std::string::npos) << e;
}

TEST(Config, CrossKeyErrorNamesBothKeysWithTheirFilesWhenTheUserSetBoth) {
  Config c = Config::defaults();
  c.overlayText("decoys:\n  distance_min_m: 9\n", "my.yaml");
  c.overlaySet("decoys.distance_max_m=3");
  const std::string e = errorOf([&] { loadScenario(c); });
  EXPECT_EQ(e, "--set: decoys.distance_max_m and my.yaml: decoys.distance_min_m: decoys.distance_max_m must be >= "
               "decoys.distance_min_m (9), got 3");
}

// Every "max >= min" rule goes through requireAtLeast (config.hpp); its texts
// are those the hand-built messages gave before it (2026-12-24, ee7cc5a).
TEST(Config, AtLeastRulesKeepTheirMessages) {
  const std::pair<std::vector<std::string>, std::string> cases[] = {
      {{"cue.false_targets.distance_min_m=50", "cue.false_targets.distance_max_m=10"},
       "--set: cue.false_targets.distance_max_m and --set: cue.false_targets.distance_min_m: "
       "cue.false_targets.distance_max_m must be >= cue.false_targets.distance_min_m (50), got 10"},
      {{"target.distance_min_m=20", "target.distance_max_m=10"},
       "--set: target.distance_max_m and --set: target.distance_min_m: target.distance_max_m must be >= "
       "target.distance_min_m (20), got 10"},
      {{"target.phi_min_deg=50", "target.phi_max_deg=10"},
       "--set: target.phi_max_deg and --set: target.phi_min_deg: target.phi_max_deg must be >= target.phi_min_deg"},
      {{"target.theta_min_deg=50", "target.theta_max_deg=10"},
       "--set: target.theta_max_deg and --set: target.theta_min_deg: target.theta_max_deg must be >= "
       "target.theta_min_deg"},
      {{"decoys.distance_min_m=50", "decoys.distance_max_m=10"},
       "--set: decoys.distance_max_m and --set: decoys.distance_min_m: decoys.distance_max_m must be >= "
       "decoys.distance_min_m (50), got 10"},
      {{"target.path=evader", "target.speed_mps=8", "target.evader.speed_max_mps=4"},
       "--set: target.evader.speed_max_mps and --set: target.speed_mps: target.evader.speed_max_mps must be >= "
       "target.speed_mps (8, the evader's cruise speed), got 4"},
      {{"planner.interceptor.final_enter_radius_m=3", "planner.interceptor.final_exit_radius_m=2.5"},
       "--set: planner.interceptor.final_exit_radius_m and --set: planner.interceptor.final_enter_radius_m: "
       "planner.interceptor.final_exit_radius_m must be >= final_enter_radius_m (3), got 2.5"},
      {{"planner.interceptor.final_commit_radius_m=1", "planner.interceptor.final_abort_radius_m=0.5"},
       "--set: planner.interceptor.final_abort_radius_m and --set: planner.interceptor.final_commit_radius_m: "
       "planner.interceptor.final_abort_radius_m must be >= final_commit_radius_m (1), got 0.5"},
  };
  for (const auto& [sets, message] : cases) EXPECT_EQ(errorOf([&] { loadScenario("", sets); }), message);
  // Equal bounds are allowed.
  EXPECT_EQ(errorOf([] { loadScenario("", {"target.distance_min_m=10", "target.distance_max_m=10"}); }), "");
}

TEST(Config, CrossKeyErrorWithADefaultPartnerNamesOnlyTheUsersKey) {
  Config c = Config::defaults();
  c.overlayText("controller:\n  thrust:\n    min_fraction: 0.99\n", "my.yaml");  // above the default max_fraction
  const std::string e = errorOf([&] { loadScenario(c); });
  EXPECT_EQ(e.rfind("my.yaml: controller.thrust.min_fraction: controller.thrust.max_fraction must be in (0.99, 1]", 0), 0u)
      << e;
  c = Config::defaults();
  c.overlayText("planner:\n  switches:\n    recover_distance_enter_m: 0.5\n", "my.yaml");
  const std::string e2 = errorOf([&] { loadScenario(c); });
  EXPECT_EQ(e2.rfind("my.yaml: planner.switches.recover_distance_enter_m: planner.switches.recover_distance_exit_m ", 0), 0u)
      << e2;
}

TEST(Config, CrossKeyErrorWithNothingSetByTheUserNamesTheFirstKeyInItsDefaultFile) {
  Config c = Config::defaults();
  c.overlayText("sim:\n  planner_rate_hz: 30\n", "config/sim.yaml");  // as if the default were 30 Hz
  const std::string e = errorOf([&] { loadScenario(c); });
  EXPECT_EQ(e, "config/sim.yaml: sim.planner_rate_hz: must divide the physics rate 500 Hz (1/sim.timestep_s), got 30");
}

// --- physical bounds (issue 21) ---------------------------------------------

TEST(Config, TimestepHasAPhysicalLowerBoundOf10Microseconds) {
  Config c = Config::defaults();
  c.overlaySet("sim.timestep_s=1e-12");  // ~10^12 silent steps before
  EXPECT_EQ(errorOf([&] { loadScenario(c); }), "--set: sim.timestep_s: must be in [1e-05, 0.01], got 1e-12");
  c = Config::defaults();
  c.overlaySet("sim.timestep_s=1e-5");
  EXPECT_EQ(loadScenario(c).world.timestep_s, 1e-5);  // the bound itself is valid
}

TEST(Config, TinyValuesAreRejectedByTheirOwnRangeWithCompactNumbers) {
  for (const char* key : {"sim.timestep_s", "sim.planner_rate_hz", "sim.log_rate_hz", "controller.rate_hz",
                          "camera.rate_hz", "video.fps"}) {
    Config c = Config::defaults();
    c.overlaySet(std::string(key) + "=1e-300");
    const std::string e = errorOf([&] { loadScenario(c); });
    EXPECT_EQ(e.rfind(std::string("--set: ") + key + ": must be in [", 0), 0u) << e;
    EXPECT_LT(e.size(), 120u) << e;
  }
}

// --- YAML limits, duplicate keys, one document (issue 21) --------------------

TEST(ConfigYaml, ADuplicateKeyIsRefusedNamingTheLineTheKeyAndTheFirstLine) {
  Config c = Config::defaults();
  const std::string e =
      errorOf([&] { c.overlayText("target:\n  speed_mps: 3\n  path: linear\n  speed_mps: 4\n", "my.yaml"); });
  EXPECT_EQ(e, "my.yaml: line 4: target.speed_mps: duplicate key (first at line 2)");
  // Inside a list entry, and in flow style.
  EXPECT_EQ(errorOf([] { parseYaml("a:\n  - {x: 1, y: 2}\n  - {x: 1, x: 2}\n", "f.yaml"); }),
            "f.yaml: line 3: a[1].x: duplicate key (first at line 3)");
  // The same key in two different maps is fine.
  EXPECT_NO_THROW(parseYaml("a: {x: 1}\nb: {x: 1}\n", "f.yaml"));
}

TEST(ConfigYaml, ASecondYamlDocumentIsRefused) {
  Config c = Config::defaults();
  const std::string e =
      errorOf([&] { c.overlayText("target:\n  speed_mps: 3\n---\ntarget:\n  speed_mps: 4\n", "my.yaml"); });
  EXPECT_EQ(e, "my.yaml: line 3: a second YAML document ('---') is not allowed");
  EXPECT_NO_THROW(parseYaml("---\na: 1\n...\n", "f.yaml"));  // one explicit document is fine
  EXPECT_TRUE(parseYaml("# only a comment\n", "f.yaml").IsNull());
}

TEST(ConfigYaml, AListLongerThanTheEntryLimitIsRefusedNamingItsKey) {
  std::string text = "target:\n  waypoints: [";
  for (std::size_t i = 0; i <= kMaxYamlEntries; ++i) text += "1, ";
  text += "1]\n";
  Config c = Config::defaults();
  EXPECT_EQ(errorOf([&] { c.overlayText(text, "my.yaml"); }),
            "my.yaml: line 2: target.waypoints: more than 10000 entries in one list");
}

TEST(ConfigYaml, AMapWithMoreKeysThanTheEntryLimitIsRefused) {
  std::string text = "target:\n";
  for (std::size_t i = 0; i <= kMaxYamlEntries; ++i) text += "  k" + std::to_string(i) + ": 1\n";
  EXPECT_EQ(errorOf([&] { parseYaml(text, "my.yaml"); }), "my.yaml: line 10002: target: more than 10000 entries in one map");
}

TEST(ConfigYaml, MoreNodesThanTheLimitAreRefusedEvenWhenEachListIsShort) {
  std::string text = "a:\n";
  for (int l = 0; l < 20; ++l) {
    text += "  - [";
    for (int i = 0; i < 6000; ++i) text += "1,";
    text += "1]\n";
  }
  const std::string e = errorOf([&] { parseYaml(text, "my.yaml"); });
  EXPECT_NE(e.find("my.yaml: line 18: a[16][3964]: more than 100000 YAML nodes in one input"), std::string::npos) << e;
}

TEST(ConfigYaml, AnAliasCountsAsTheNodesItStandsFor) {
  // "Billion laughs": 7 levels of 10 aliases each are 10^7 nodes once expanded (the
  // overlay clones the tree), in 300 bytes of text.
  std::string text = "l0: &l0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  for (int l = 1; l <= 7; ++l) {
    const std::string prev = "*l" + std::to_string(l - 1);
    text += "l" + std::to_string(l) + ": &l" + std::to_string(l) + " [";
    for (int i = 0; i < 10; ++i) text += prev + (i < 9 ? ", " : "]\n");
  }
  const std::string e = errorOf([&] { parseYaml(text, "my.yaml"); });
  EXPECT_NE(e.find("more than 100000 YAML nodes"), std::string::npos) << e;
  EXPECT_NO_THROW(parseYaml("a: &x [1, 2]\nb: *x\n", "f.yaml"));  // a small alias is fine
}

TEST(ConfigYaml, NestingDeeperThanTheLimitIsRefused) {
  const std::string text = "a: " + std::string(40, '[') + std::string(40, ']') + "\n";
  EXPECT_EQ(errorOf([&] { parseYaml(text, "my.yaml"); }), "my.yaml: line 1: a[0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0]: nested deeper than 32 levels");
}

TEST(ConfigYaml, InputLargerThan16MiBIsRefusedBeforeParsing) {
  const std::string text = "# " + std::string(kMaxYamlBytes, 'x') + "\n";
  EXPECT_EQ(errorOf([&] { parseYaml(text, "big.yaml"); }),
            "big.yaml: " + std::to_string(text.size()) + " bytes of YAML; at most 16777216 (16 MiB) allowed");
}

TEST(ConfigYaml, SetValuesGoThroughTheSameLimits) {
  std::string list = "[";
  for (std::size_t i = 0; i <= kMaxYamlEntries; ++i) list += "[1,2,3],";
  list += "[1,2,3]]";
  Config c = Config::defaults();
  EXPECT_EQ(errorOf([&] { c.overlaySet("carrier.waypoints=" + list); }),
            "--set: line 1: carrier.waypoints: more than 10000 entries in one list");
  EXPECT_EQ(errorOf([&] { c.overlaySet("carrier.start={x: 1, x: 2}"); }),
            "--set: line 1: carrier.start.x: duplicate key (first at line 1)");
}

// --- scenario.name (issue 21) ------------------------------------------------

TEST(ConfigName, ScenarioNameIsOneTo100LettersDigitsDotUnderscorePlusMinus) {
  auto nameError = [](const std::string& yaml_value) {
    Config c = Config::defaults();
    c.overlayText("scenario:\n  name: " + yaml_value + "\n", "my.yaml");
    return errorOf([&] { loadScenario(c); });
  };
  const std::string prefix = "my.yaml: scenario.name: must be 1 to 100 letters, digits, . _ + - (not . or ..), got ";
  EXPECT_EQ(nameError(std::string(300, 'a')), prefix + "'" + std::string(40, 'a') + "'... (300 characters)");
  EXPECT_EQ(nameError("\"a\\0b\""), prefix + "'a\\x00b'");  // a NUL cut the folder name short
  EXPECT_EQ(nameError("'..'"), prefix + "'..'");
  EXPECT_EQ(nameError("'.'"), prefix + "'.'");
  EXPECT_EQ(nameError("a/b"), prefix + "'a/b'");
  EXPECT_EQ(nameError("''"), prefix + "''");
  EXPECT_EQ(nameError("x_1.2+3-4"), "");
  EXPECT_EQ(nameError(std::string(100, 'b')), "");
}

TEST(ConfigName, CampaignAndCellNamesFollowTheSameRule) {
  EXPECT_TRUE(isValidName("lin2_decoys3_interceptor"));
  EXPECT_FALSE(isValidName(std::string(101, 'c')));
  EXPECT_FALSE(isValidName(".."));
  EXPECT_FALSE(isValidName(std::string("a\0b", 3)));
}

// --- the resolved, typed record (issue 21) -------------------------------------

namespace {
// Dotted paths of every leaf of a JSON document ("a.b[2]").
void leaves(const nlohmann::json& j, const std::string& path, std::vector<std::string>& out) {
  if (j.is_object() && !j.empty()) {
    for (auto it = j.begin(); it != j.end(); ++it) leaves(it.value(), path.empty() ? it.key() : path + "." + it.key(), out);
  } else {
    out.push_back(path);
  }
}
const nlohmann::json* at(const nlohmann::json& j, const std::string& dotted) {
  const nlohmann::json* cur = &j;
  std::size_t start = 0;
  while (true) {
    const auto dot = dotted.find('.', start);
    const std::string part = dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!cur->is_object() || !cur->contains(part)) return nullptr;
    cur = &(*cur)[part];
    if (dot == std::string::npos) return cur;
    start = dot + 1;
  }
}
bool hasAuto(const nlohmann::json& j) {
  if (j.is_string()) return j == "auto";
  if (!j.is_structured()) return false;  // (a number iterates as itself)
  for (const auto& x : j) {
    if (hasAuto(x)) return true;
  }
  return false;
}
}  // namespace

TEST(ConfigResolved, TheResolvedRecordHasEveryKeyOfTheTreeAndNoAuto) {
  for (const char* profile : {"thesis", "interceptor"}) {
    Config c = Config::defaults();
    c.overlaySet(std::string("planner.profile=") + profile);
    c.overlaySet(std::string("world.profile=") + (std::string(profile) == "thesis" ? "thesis" : "field"));
    const ScenarioParams s = loadScenario(c);
    std::vector<std::string> keys;
    leaves(yamlToJson(s.config.tree()), "", keys);
    ASSERT_GT(keys.size(), 250u);
    for (const std::string& k : keys) EXPECT_NE(at(s.config.resolved(), k), nullptr) << k << " (" << profile << ")";
    EXPECT_FALSE(hasAuto(s.config.resolved())) << s.config.resolved().dump();
    EXPECT_TRUE(hasAuto(yamlToJson(s.config.tree())));  // as given, the defaults say auto
  }
}

TEST(ConfigResolved, EachAutoIsReplacedByWhatTheFlightUses) {
  auto resolved = [](const std::vector<std::string>& sets) { return loadScenario("", sets).config.resolved(); };
  const nlohmann::json t = resolved({"planner.profile=thesis", "world.profile=thesis"});
  EXPECT_EQ(t["outcome"]["catch_rule"], "box");
  EXPECT_EQ(t["vehicle"]["aerodynamics"], "off");
  EXPECT_EQ(t["detector"]["border_blobs"], "keep");
  EXPECT_EQ(t["controller"]["allocation"]["collective_raise"], "allow");
  EXPECT_EQ(t["estimator"]["run"], "off");  // the thesis planner flies on detections
  const nlohmann::json i = resolved({"planner.profile=interceptor"});
  EXPECT_EQ(i["outcome"]["catch_rule"], "net");
  EXPECT_EQ(i["vehicle"]["aerodynamics"], "on");
  EXPECT_EQ(i["detector"]["border_blobs"], "drop");
  EXPECT_EQ(i["controller"]["allocation"]["collective_raise"], "forbid");
  EXPECT_EQ(i["estimator"]["run"], "on");
  // A pilot without the camera: no net rule (the target is intangible), no estimator.
  const nlohmann::json h = resolved({"planner.profile=interceptor", "pilot.kind=hover"});
  EXPECT_EQ(h["outcome"]["catch_rule"], "box");
  EXPECT_EQ(h["estimator"]["run"], "off");
  EXPECT_EQ(h["controller"]["allocation"]["collective_raise"], "allow");
  // What the user set explicitly is recorded as set.
  EXPECT_EQ(t["world"]["profile"], "thesis");
  EXPECT_EQ(i["world"]["profile"], "field");
  EXPECT_EQ(resolved({"controller.allocation.collective_raise=forbid", "planner.profile=thesis"})["controller"]
                    ["allocation"]["collective_raise"],
            "forbid");
  // A derived value is recorded as used: the damping column follows the target speed.
  EXPECT_EQ(resolved({"target.speed_mps=3"})["planner"]["target_speed_mps"], 3.0);
}

TEST(ConfigResolved, ValuesAreStoredInTheirDeclaredTypeNotTheirSpelling) {
  const ScenarioParams s = loadScenario("", {"odometry.noise=yes", "target.speed_mps=\"0.5\"", "decoys.count=2.0"});
  const nlohmann::json& r = s.config.resolved();
  EXPECT_TRUE(r["odometry"]["noise"].is_boolean() && r["odometry"]["noise"].get<bool>());
  EXPECT_TRUE(r["target"]["speed_mps"].is_number_float());
  EXPECT_EQ(r["target"]["speed_mps"], 0.5);
  EXPECT_TRUE(r["decoys"]["count"].is_number_integer());
  EXPECT_EQ(r["decoys"]["count"], 2);
  EXPECT_TRUE(r["carrier"]["start"].is_array() && r["carrier"]["start"][2].is_number_float());
  const nlohmann::json given = yamlToJson(s.config.tree());
  EXPECT_EQ(given["odometry"]["noise"], "yes");  // as written
  EXPECT_EQ(given["target"]["speed_mps"], "0.5");
}

TEST(ConfigResolved, SeedsAbove2To63AreExactIntegersInBothRecords) {
  const ScenarioParams s = loadScenario("", {"scenario.seed=18446744073709551615"});
  EXPECT_EQ(s.seed, 18446744073709551615ull);
  const nlohmann::json& r = s.config.resolved()["scenario"]["seed"];
  EXPECT_TRUE(r.is_number_unsigned());
  EXPECT_EQ(r.get<std::uint64_t>(), 18446744073709551615ull);
  const nlohmann::json g = yamlToJson(s.config.tree())["scenario"]["seed"];
  EXPECT_TRUE(g.is_number_unsigned()) << g.dump();
  EXPECT_EQ(g.dump(), "18446744073709551615");
}

TEST(Config, InterceptorRulesAcrossKeysAreConfigErrorsNamingTheKeyTheUserSet) {
  // planner::validate's rules used to surface at flight time, without a file,
  // naming the partner key (exit 1).
  EXPECT_EQ(errorOf([] { loadScenario("", {"planner.interceptor.capture_speed_mps=0.05"}); }),
            "--set: planner.interceptor.capture_speed_mps: planner.interceptor.capture_speed_margin_mps must be below "
            "capture_speed_mps (0.05), got 0.1");
  EXPECT_EQ(errorOf([] { loadScenario("", {"planner.interceptor.final_view_slow=1.5"}); }),
            "--set: planner.interceptor.final_view_slow: planner.interceptor.final_view_open must be 0 (off) or in "
            "(final_view_slow, 2] = (1.5, 2], got 1.2");
  EXPECT_EQ(errorOf([] { loadScenario("", {"planner.interceptor.final_commit_radius_m=0.5"}); }),
            "--set: planner.interceptor.final_commit_radius_m: planner.interceptor.final_abort_radius_m must be >= "
            "final_commit_radius_m (0.5), got 0.3");
}

TEST(Config, ChaseFramingAndReplayKeysDefaultToTheStructsAndAreRangeChecked) {
  const flight::PerceptionParams p = loadPerception(Config::defaults().root(), false);
  const render::ChaseFramingParams d;  // the framing's own defaults: the keys change no video
  EXPECT_EQ(p.video.chase_framing.min_fill, d.min_fill);
  EXPECT_EQ(p.video.chase_framing.closest_distance_m, d.closest_distance_m);
  EXPECT_EQ(p.video.chase_framing.box_ndc, d.box_ndc);
  EXPECT_EQ(p.video.chase_framing.aim_box_ndc, d.aim_box_ndc);
  EXPECT_EQ(p.video.chase_framing.body_radius_m, d.body_radius_m);
  EXPECT_EQ(p.video.chase_framing.time_constant_s, d.time_constant_s);
  EXPECT_EQ(p.video.chase_framing.closing_time_constant_s, d.closing_time_constant_s);
  EXPECT_EQ(p.video.chase_framing.min_side_angle_deg, d.min_side_angle_deg);
  const render::VideoParams v;
  EXPECT_EQ(p.video.chase_trail_s, v.chase_trail_s);
  EXPECT_EQ(p.video.chase_inset_fraction, v.chase_inset_fraction);
  EXPECT_EQ(p.video.chase_telemetry, v.chase_telemetry);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"video:\n  chase_inset_fraction: 0.7\n", "my.yaml: video.chase_inset_fraction: must be in [0, 0.5], got 0.7"},
      {"video:\n  chase_framing:\n    box_ndc: 0.5\n",
       "my.yaml: video.chase_framing.box_ndc: video.chase_framing.aim_box_ndc must be at most box_ndc (0.5), got 0.72"},
      {"replay:\n  frustum_depth_m: 0\n", "my.yaml: replay.frustum_depth_m: must be in (0, 100], got 0"},
      {"replay:\n  hidden_layers: [plan, nets]\n",
       "my.yaml: replay.hidden_layers: unknown layer 'nets' (allowed: trails, estimate, frustum, plan, covariance, "
       "decoys, terrain)"},
  };
  for (const auto& [text, want] : cases) {
    Config c = Config::defaults();
    c.overlayText(text, "my.yaml");
    EXPECT_EQ(errorOf([&] { loadScenario(c); }), want);
  }
  Config ok = Config::defaults();
  ok.overlayText("replay:\n  hidden_layers: [plan, frustum]\n", "my.yaml");
  EXPECT_NO_THROW(loadScenario(ok));
}
