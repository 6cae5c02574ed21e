// The learned pilot (pilot.kind: learned; docs/PILOTS.md "learned"): its
// policy file read and checked (format, shapes, the trainer's recorded
// actions), its configuration errors as one line naming the file and the key,
// and its flights deterministic. tests/python/test_learned.py checks it
// against the env (the same observation and action, bit for bit) and torch.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "flight/flight_helpers.hpp"
#include "rmpcatch/config/scenario.hpp"
#include "rmpcatch/flight/learned_pilot.hpp"
#include "rmpcatch/runner/flight.hpp"
#include "util/config_error.hpp"

namespace fs = std::filesystem;
using namespace rmpcatch;
using nlohmann::json;

namespace {

const std::string kPolicy = std::string(RMPCATCH_SOURCE_DIR) + "/data/policies/catch_linear_2ms.json";
const std::string kLinear = std::string(RMPCATCH_SOURCE_DIR) + "/config/scenarios/catch_linear_2ms.yaml";

/// A valid policy document: 25 -> 2 (tanh) -> 3, with one recorded check.
json tinyPolicy() {
  json w0 = json::array(), w1 = json::array();
  for (int r = 0; r < 2; ++r) {
    json row = json::array();
    for (int c = 0; c < 25; ++c) row.push_back(0.01 * (r + 1) * (c % 5 - 2));
    w0.push_back(row);
  }
  for (int r = 0; r < 3; ++r) w1.push_back(json::array({0.5 * (r - 1), 0.25}));
  json doc = {{"format", flight::kLearnedPolicyFormat},
              {"action", "acceleration"},
              {"normalize_actions", true},
              {"action_rate_hz", 10.0},
              {"input_offset", std::vector<double>(25, 0.0)},
              {"input_scale", std::vector<double>(25, 1.0)},
              {"layers", json::array({{{"weight", w0}, {"bias", {0.1, -0.1}}, {"activation", "tanh"}},
                                      {{"weight", w1}, {"bias", {0.0, 0.1, -0.2}}, {"activation", "none"}}})}};
  // The check by hand: h = tanh(W0 x + b0), y = W1 h + b1 for x = 1, 2, ..., 25.
  flight::PolicyObservation x{};
  for (int i = 0; i < 25; ++i) x[static_cast<std::size_t>(i)] = i + 1.0;
  double h[2];
  for (int r = 0; r < 2; ++r) {
    double s = doc["layers"][0]["bias"][r].get<double>();
    for (int c = 0; c < 25; ++c) s += w0[r][c].get<double>() * x[static_cast<std::size_t>(c)];
    h[r] = std::tanh(s);
  }
  const double b1[3] = {0.0, 0.1, -0.2};
  json a = json::array();
  for (int r = 0; r < 3; ++r) a.push_back(w1[r][0].get<double>() * h[0] + w1[r][1].get<double>() * h[1] + b1[r]);
  doc["checks"] = json::array({{{"observation", std::vector<double>(x.begin(), x.end())}, {"action", a}}});
  return doc;
}

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("rmpcatch_learned_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = path / name;
    std::ofstream(p) << text;
    return p.string();
  }
};

std::string loadError(const std::vector<std::string>& sets) {
  return test_util::configErrorOf([&] { config::loadScenario(kLinear, sets); });
}

std::string learnedWith(const std::string& file, std::vector<std::string> more = {}) {
  std::vector<std::string> sets = {"pilot.kind=learned", "pilot.learned.weights=" + file, "detector.kind=analytic"};
  sets.insert(sets.end(), more.begin(), more.end());
  return loadError(sets);
}

}  // namespace

// The committed policy: the weights reproduce the trainer's (torch's) actions
// on the observations recorded in training, to float64 rounding.
TEST(LearnedPilot, TheCommittedPolicyReproducesTheTrainersActions) {
  const flight::LearnedPolicy p = flight::readLearnedPolicy(kPolicy);
  EXPECT_EQ(p.action_rate_hz, 10.0);
  ASSERT_GE(p.checks.size(), 8u);
  for (const auto& [obs, action] : p.checks) {
    const Eigen::Vector3d got = p.act(obs);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], action[k], 1e-9);
  }
}

TEST(LearnedPilot, ATinyPolicyGivesTheActionComputedByHand) {
  TempDir dir;
  const flight::LearnedPolicy p = flight::readLearnedPolicy(dir.write("tiny.json", tinyPolicy().dump()));
  ASSERT_EQ(p.checks.size(), 1u);
  const Eigen::Vector3d got = p.act(p.checks[0].first);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], p.checks[0].second[k], 1e-12);
  EXPECT_EQ(learnedWith(dir.write("tiny2.json", tinyPolicy().dump())), "");  // loads as a scenario's pilot
}

// Bad input: one line naming the scenario file, the key and the policy file.
TEST(LearnedPilot, BadPolicyFilesAreOneLineErrorsNamingFileAndKey) {
  TempDir dir;
  const std::string prefix = "--set: pilot.learned.weights: ";
  EXPECT_EQ(loadError({"pilot.kind=learned"}),  // the key's own default: "<defaults>"
            "<defaults>: pilot.learned.weights: must name a policy file with pilot.kind learned (e.g. "
            "data/policies/catch_linear_2ms.json)");
  const std::string missing = (dir.path / "nope.json").string();
  EXPECT_EQ(learnedWith(missing), prefix + "file not found (tried " + missing + ")");

  auto expectError = [&](const std::string& name, const json& doc, const std::string& message) {
    const std::string file = dir.write(name, doc.dump());
    EXPECT_EQ(learnedWith(file), prefix + file + ": " + message) << name;
  };
  json d = tinyPolicy();
  d["layers"][1]["weight"][2] = json::array({1.0, 2.0, 3.0});
  expectError("rows.json", d, "layers[1].weight[2]: must hold 2 numbers (the layer's inputs), got 3");
  d = tinyPolicy();
  d["layers"][0]["weight"][0].erase(24);
  expectError("cols.json", d, "layers[0].weight[0]: must hold 25 numbers (the layer's inputs), got 24");
  d = tinyPolicy();
  d["layers"][1]["bias"] = {0.0, 0.1};
  expectError("bias.json", d, "layers[1].bias: must hold 3 numbers, got 2");
  d = tinyPolicy();
  d["input_scale"] = std::vector<double>(24, 1.0);
  expectError("scale.json", d, "input_scale: must hold 25 numbers, got 24");
  d = tinyPolicy();
  d["layers"].erase(1);
  d.erase("checks");
  expectError("outputs.json", d, "layers[0]: must have 3 outputs (the action ax, ay, az), got 2");
  d = tinyPolicy();
  d["format"] = "other";
  expectError("format.json", d, std::string("format: must be ") + flight::kLearnedPolicyFormat + ", got other");
  d = tinyPolicy();
  d["action"] = "body_rate";
  expectError("action.json", d, "action: must be acceleration (the env's action the pilot flies), got body_rate");
  d = tinyPolicy();
  d["layers"][0]["activation"] = "relu";
  expectError("act.json", d, "layers[0].activation: must be tanh or none, got \"relu\"");
  d = tinyPolicy();
  d.erase("layers");
  expectError("nolayers.json", d, "layers: missing key");
  d = tinyPolicy();
  d["layers"][1]["bias"][0] = 0.5;  // the recorded check no longer holds
  const std::string e = learnedWith(dir.write("check.json", d.dump()));
  EXPECT_EQ(e.rfind(prefix + (dir.path / "check.json").string() + ": checks[0].action: the weights give ", 0), 0u) << e;
  const std::string text = dir.write("text.json", "{not json");
  const std::string j = learnedWith(text);
  EXPECT_EQ(j.rfind(prefix + text + ": (document): not JSON: ", 0), 0u) << j;
  EXPECT_EQ(j.find('\n'), std::string::npos) << j;
}

// The file is read only when the learned pilot flies: another pilot's
// scenario with a weights path that does not exist loads.
TEST(LearnedPilot, TheWeightsAreReadOnlyWhenTheLearnedPilotFlies) {
  EXPECT_EQ(loadError({"pilot.kind=interceptor", "pilot.learned.weights=/nonexistent/policy.json"}), "");
}

// The policy's action rate is the flight's pilot rate: another is a one-line error on sim.planner_rate_hz.
TEST(LearnedPilot, ThePilotRateMustBeThePolicysActionRate) {
  const config::ScenarioParams s = config::loadScenario(
      kLinear, {"pilot.kind=learned", "pilot.learned.weights=" + kPolicy, "detector.kind=analytic", "sim.planner_rate_hz=50"});
  const std::string e = test_util::configErrorOf([&] { runner::makeFlight(s, false, nullptr, nullptr); });
  EXPECT_EQ(e, "--set: sim.planner_rate_hz: must be 10 Hz with pilot.kind learned (the action rate the policy " +
                   fs::path(kPolicy).lexically_normal().string() + " was trained at), got 50");
}

// The same seed flies the same flight bit for bit (the run's own determinism;
// tests/python/test_learned.py: `rmpcatch run` twice gives the same log.csv).
TEST(LearnedPilot, AFlightIsDeterministic) {
  const config::ScenarioParams s =
      config::loadScenario(kLinear, {"pilot.kind=learned", "pilot.learned.weights=" + kPolicy, "detector.kind=analytic"});
  CarrierState end[2];
  flight::Outcome outcome[2];
  for (int k = 0; k < 2; ++k) {
    auto f = runner::makeFlight(s, false, nullptr, nullptr);
    flight_test::fly(*f, 1234);
    end[k] = f->world().carrierState();
    outcome[k] = f->outcome();
  }
  EXPECT_EQ(outcome[0], outcome[1]);
  EXPECT_EQ(end[0].p_world, end[1].p_world);
  EXPECT_EQ(end[0].v_world, end[1].v_world);
}
