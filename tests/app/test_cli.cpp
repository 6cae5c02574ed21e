// CLI-level tests: run the real `rmpcatch` binary and check exit codes, the
// one-line error messages and that nothing half-written is left behind.
#include <gtest/gtest.h>

#include "app/cli_run.hpp"
#include "sim/small_stack_scene.hpp"
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

using cli_test::CliRun;
CliRun rmpcatch(const std::string& args) { return cli_test::runCli(args); }

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rmpcatch_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  static std::string read(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  static int lines(const std::string& s) {
    int n = 0;
    for (char c : s) n += c == '\n';
    return n;
  }
  fs::path dir_;
};

const std::string kHover = std::string(RMPCATCH_SOURCE_DIR) + "/config/scenarios/hover.yaml";

}  // namespace

TEST_F(Cli, HelpOnEverySubcommand) {
  EXPECT_EQ(rmpcatch("--help").code, 0);
  const CliRun r = rmpcatch("run --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("--set"), std::string::npos);
}

TEST_F(Cli, MissingScenarioFileExits2) {
  const CliRun r = rmpcatch("run /nonexistent/file.yaml --out " + (dir_ / "o").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("/nonexistent/file.yaml"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "o" / "summary.json"));
}

TEST_F(Cli, MalformedYamlExits2WithOneLine) {
  const std::string f = write("bad.yaml", "scenario:\n  duration_s: [1,\n");
  const CliRun r = rmpcatch("run " + f + " --out " + (dir_ / "o").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("bad.yaml: malformed YAML at line"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "o"));
}

TEST_F(Cli, UnknownKeyExits2) {
  const std::string f = write("unk.yaml", "scenario:\n  durashun_s: 3\n");
  const CliRun r = rmpcatch("run " + f + " --out " + (dir_ / "o").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("unk.yaml: scenario.durashun_s: unknown key"), std::string::npos) << r.out;
}

TEST_F(Cli, WrongTypeExits2) {
  const std::string f = write("type.yaml", "planner:\n  switches:\n    catching_enabled: maybe\n");
  const CliRun r = rmpcatch("run " + f + " --out " + (dir_ / "o").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("type.yaml: planner.switches.catching_enabled: must be true or false, got 'maybe'"), std::string::npos)
      << r.out;
}

TEST_F(Cli, OutOfRangeExits2NamingRange) {
  const CliRun r = rmpcatch("run " + kHover + " --set sim.timestep_s=-0.001 --out " + (dir_ / "o").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("sim.timestep_s: must be in [1e-05, 0.01], got -0.001"), std::string::npos) << r.out;
}

TEST_F(Cli, ThrustLimitBelowTheAirframesWeightExits2NamingFileKeyAndRange) {
  const std::string scn = write("weak.yaml", "controller:\n  thrust:\n    max_fraction: 0.3\n");
  const CliRun r = rmpcatch("run " + scn + " --out " + (dir_ / "o").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("weak.yaml: controller.thrust.max_fraction: must be above the hover fraction 0.41"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "o" / "summary.json"));
}

TEST_F(Cli, MjcfErrorExits2WithoutPrompt) {
  const std::string bad = write("bad.xml", "<mujoco><worldbody><geom type=\"sphere\" size=\"-1\"/></wrongtag></mujoco>");
  const CliRun r = rmpcatch("run " + kHover + " --set scene.model_file=" + bad + " --out " + (dir_ / "o").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("bad.xml: MJCF error"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("Press Enter"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "o" / "summary.json"));
}

TEST_F(Cli, MujocoErrorMidFlightExits1WithOneLineAndLeavesNoFolder) {
  const std::string scene = test_util::writeSmallStackScene(dir_ / "models");
  const std::string out = (dir_ / "o").string();
  const CliRun r = rmpcatch("run " + kHover + " --set scene.model_file=" + scene +
                            " --set vehicle.motors_off_at_s=0.5 --out " + out);
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("rmpcatch: MuJoCo error: Stack overflow"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("Press Enter"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out)) << "a flight MuJoCo stopped left a folder behind";
}

TEST_F(Cli, HoverWritesSummaryAndLog) {
  const CliRun r = rmpcatch("run " + kHover + " --out " + (dir_ / "o").string());
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string summary = read(dir_ / "o" / "summary.json");
  EXPECT_NE(summary.find("\"outcome\": \"followed\""), std::string::npos) << summary;
  for (const char* key : {"sim_time_s", "wall_time_s", "real_time_factor", "min_ground_clearance_m",
                          "tracking", "seed", "config"}) {
    EXPECT_NE(summary.find(std::string("\"") + key + "\""), std::string::npos) << key;
  }
  // 10 s at 100 Hz plus the header.
  EXPECT_EQ(lines(read(dir_ / "o" / "log.csv")), 1001);
}

TEST_F(Cli, ExistingResultsAreNotOverwritten) {
  const std::string out = (dir_ / "o").string();
  ASSERT_EQ(rmpcatch("run " + kHover + " --set scenario.duration_s=0.5 --out " + out).code, 0);
  const std::string before = read(dir_ / "o" / "summary.json");
  const CliRun r = rmpcatch("run " + kHover + " --set scenario.duration_s=0.7 --out " + out);
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("already holds a flight"), std::string::npos) << r.out;
  EXPECT_EQ(read(dir_ / "o" / "summary.json"), before);
  EXPECT_EQ(rmpcatch("run " + kHover + " --set scenario.duration_s=0.7 --force --out " + out).code, 0);
}

TEST_F(Cli, MotorsOffFromTenMetresCrashes) {
  const CliRun r = rmpcatch("run " + kHover + " --set vehicle.motors_off_at_s=0 --out " + (dir_ / "o").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(read(dir_ / "o" / "summary.json").find("\"outcome\": \"crashed\""), std::string::npos);
}

TEST_F(Cli, RotorFailureIsRecordedInTheSummaryOnlyWhenConfigured) {
  const CliRun r = rmpcatch("run " + kHover + " --set scenario.duration_s=3" +
                            " --set 'vehicle.rotor_failures=[{rotor: 2, at_s: 1, efficiency: 0}]' --out " +
                            (dir_ / "o").string());
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string summary = read(dir_ / "o" / "summary.json");
  EXPECT_NE(summary.find("\"outcome\": \"followed\""), std::string::npos) << summary;
  for (const char* key : {"rotor_failures", "detected_s", "altitude_loss_m", "max_tilt_deg", "max_yaw_rate_radps"}) {
    EXPECT_NE(summary.find(std::string("\"") + key + "\""), std::string::npos) << key;
  }
  ASSERT_EQ(rmpcatch("run " + kHover + " --set scenario.duration_s=0.5 --out " + (dir_ / "p").string()).code, 0);
  EXPECT_EQ(read(dir_ / "p" / "summary.json").find("\"altitude_loss_m\""), std::string::npos);
}

TEST_F(Cli, UnflyableRotorFailuresAreAOneLineErrorNamingTheKey) {
  const CliRun r = rmpcatch("run " + kHover +
                            " --set 'vehicle.rotor_failures=[{rotor: 4, at_s: 1, efficiency: 0},"
                            " {rotor: 5, at_s: 1, efficiency: 0}]' --out " + (dir_ / "o").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("--set: vehicle.rotor_failures: must leave a rotor set the controller can fly"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "o" / "summary.json"));
}

TEST_F(Cli, MissingFfmpegIsAClearErrorAndTheFlightResultIsStillWritten) {
  const std::string out = (dir_ / "o").string();
  ::setenv("RMPCATCH_FFMPEG", "/nonexistent/ffmpeg", 1);  // the encoder comes from the environment, never a scenario
  const CliRun r = rmpcatch("run " + std::string(RMPCATCH_SOURCE_DIR) +
                            "/config/scenarios/catch_stationary.yaml --video --set detector.kind=analytic"
                            " --set scenario.duration_s=0.5 --out " + out);
  ::unsetenv("RMPCATCH_FFMPEG");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("ffmpeg"), std::string::npos) << r.out;
  const std::string summary = read(dir_ / "o" / "summary.json");
  EXPECT_NE(summary.find("\"outcome\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"video_error\""), std::string::npos) << summary;
  EXPECT_FALSE(fs::exists(dir_ / "o" / "camera.mp4")) << "a failed video is not kept";
}

TEST_F(Cli, AScenarioNameTooLongForAFolderExits2BeforeFlying) {
  const CliRun r = rmpcatch("run " + kHover + " --set scenario.name=" + std::string(300, 'a'));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("--set: scenario.name: must be 1 to 100 letters, digits, . _ + - (not . or ..), got 'aaaa"),
            std::string::npos)
      << r.out;
}

TEST_F(Cli, SummaryConfigIsTheResolvedTypedConfigurationAndConfigGivenTheTreeAsWritten) {
  const CliRun r = rmpcatch("run " + kHover + " --set scenario.duration_s=0.2 --set odometry.noise=yes" +
                            " --seed 18446744073709551615 --out " + (dir_ / "o").string());
  ASSERT_EQ(r.code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(read(dir_ / "o" / "summary.json"));
  const nlohmann::json& c = j["config"];
  const nlohmann::json& g = j["config_given"];
  EXPECT_EQ(g["vehicle"]["aerodynamics"], "auto");
  EXPECT_TRUE(c["vehicle"]["aerodynamics"] == "on" || c["vehicle"]["aerodynamics"] == "off") << c["vehicle"];
  EXPECT_EQ(g["outcome"]["catch_rule"], "auto");
  EXPECT_EQ(c["outcome"]["catch_rule"], "box");  // hover flies without the camera: no net rule
  EXPECT_EQ(c["odometry"]["noise"], true);
  EXPECT_EQ(g["odometry"]["noise"], "yes");
  for (const nlohmann::json* seed : {&c["scenario"]["seed"], &g["scenario"]["seed"], &j["seed"]}) {
    EXPECT_TRUE(seed->is_number_unsigned()) << seed->dump();
    EXPECT_EQ(seed->dump(), "18446744073709551615");
  }
}

TEST_F(Cli, ConfigPrintsWhatRunWouldFlyWithoutFlying) {
  const std::string args = kHover + " --set target.speed_mps=3 --set odometry.noise=yes --seed 18446744073709551615";
  const CliRun c = rmpcatch("config " + args);
  ASSERT_EQ(c.code, 0) << c.out;
  const nlohmann::json j = nlohmann::json::parse(c.out);
  EXPECT_EQ(j["target"]["speed_mps"], 3.0);
  EXPECT_EQ(j["odometry"]["noise"], true);
  EXPECT_EQ(j["scenario"]["seed"].dump(), "18446744073709551615");
  EXPECT_EQ(j["outcome"]["catch_rule"], "box");
  EXPECT_EQ(c.out.find("\"auto\""), std::string::npos) << c.out;
  // The very configuration the flight records.
  const CliRun r = rmpcatch("run " + args + " --set scenario.duration_s=0.2 --out " + (dir_ / "o").string());
  ASSERT_EQ(r.code, 0) << r.out;
  nlohmann::json flown = nlohmann::json::parse(read(dir_ / "o" / "summary.json"))["config"];
  flown["scenario"]["duration_s"] = j["scenario"]["duration_s"];  // the one key set differently
  EXPECT_EQ(flown, j);
}

TEST_F(Cli, ConfigOriginNamesTheFileEachValueCameFrom) {
  const CliRun c = rmpcatch("config " + kHover + " --set target.speed_mps=3 --origin");
  ASSERT_EQ(c.code, 0) << c.out;
  for (const std::string& line : {"scenario.name: \"hover\"  # " + kHover, std::string("target.speed_mps: 3.0  # --set"),
                                  std::string("sim.timestep_s: 0.002  # <defaults> config/sim.yaml"),
                                  std::string("outcome.catch_rule: \"box\"  # <defaults> config/sim.yaml (auto)")}) {
    EXPECT_NE(c.out.find("\n" + line + "\n"), std::string::npos) << line << "\n" << c.out;
  }
}

TEST_F(Cli, ConfigWithBadInputExits2WithTheOneLineError) {
  const CliRun c = rmpcatch("config " + kHover + " --set sim.timestep_s=1e-12");
  EXPECT_EQ(c.code, 2) << c.out;
  EXPECT_EQ(c.out, "rmpcatch: --set: sim.timestep_s: must be in [1e-05, 0.01], got 1e-12\n");
}

TEST_F(Cli, ADuplicateKeyOrASecondDocumentInAScenarioExits2NamingTheLine) {
  const std::string dup = write("dup.yaml", "scenario:\n  duration_s: 1\ntarget:\n  speed_mps: 1\n  speed_mps: 3\n");
  CliRun r = rmpcatch("run " + dup + " --out " + (dir_ / "o").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(r.out, "rmpcatch: " + dup + ": line 5: target.speed_mps: duplicate key (first at line 4)\n");
  const std::string two = write("two.yaml", "scenario:\n  duration_s: 1\n---\nscenario:\n  duration_s: 2\n");
  r = rmpcatch("run " + two + " --out " + (dir_ / "o").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(r.out, "rmpcatch: " + two + ": line 3: a second YAML document ('---') is not allowed\n");
  EXPECT_FALSE(fs::exists(dir_ / "o"));
}
