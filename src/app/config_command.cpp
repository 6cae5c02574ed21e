// `rmpcatch config [SCENARIO] [--set K=V ...] [--seed N] [--origin]`: the
// configuration `run` would fly, resolved and typed (summary.json's `config`),
// printed without flying. docs/CONFIG.md#rmpcatch-config.
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "rmpcatch/runner/output.hpp"
#include "rmpcatch/config/scenario.hpp"

namespace rmpcatch::app {

using namespace rmpcatch::config;
using namespace rmpcatch::runner;

namespace {

struct ConfigArgs {
  std::string scenario;
  std::vector<std::string> sets;
  std::uint64_t seed = 0;
  bool seed_given = false;
  bool origin = false;
};

// One line per key: "dotted.key: VALUE  # ORIGIN" (VALUE in JSON, which YAML
// reads; a list is one value). ORIGIN: "<defaults> config/NAME.yaml", the
// scenario file or "--set" (--seed is a --set of scenario.seed); "(auto)" marks
// a value resolved from `auto`.
void printWithOrigins(const nlohmann::json& j, const std::string& path, const ScenarioParams& s,
                      const nlohmann::json& given) {
  if (j.is_object() && !j.empty()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string key = path.empty() ? it.key() : path + "." + it.key();
      const nlohmann::json sub = given.is_object() && given.contains(it.key()) ? given[it.key()] : nlohmann::json();
      printWithOrigins(it.value(), key, s, sub);
    }
    return;
  }
  std::string origin = s.config.root().fileOf(path);
  if (isDefaultOrigin(origin) && origin != "<defaults>") origin = "<defaults> " + origin;
  if (given.is_string() && given == "auto" && !(j.is_string() && j == "auto")) origin += " (auto)";
  std::printf("%s: %s  # %s\n", path.c_str(), j.dump().c_str(), origin.c_str());
}

int configCommand(const ConfigArgs& a) {
  std::vector<std::string> sets = a.sets;
  if (a.seed_given) sets.push_back("scenario.seed=" + std::to_string(a.seed));
  const ScenarioParams s = loadScenario(a.scenario, sets);
  nlohmann::json resolved = s.config.resolved();
  resolved["scenario"]["seed"] = s.seed;
  if (a.origin) {
    printWithOrigins(resolved, "", s, yamlToJson(s.config.tree()));
  } else {
    std::printf("%s\n", resolved.dump(2).c_str());
  }
  return 0;
}

}  // namespace

Command addConfigCommand(CLI::App& app) {
  auto a = std::make_shared<ConfigArgs>();
  CLI::App* c = app.add_subcommand(
      "config", "Print the resolved configuration `run` would fly (JSON, as summary.json's config), without flying");
  c->add_option("scenario", a->scenario, "Scenario YAML; omitted = the embedded default (the demo)")
      ->check(CLI::ExistingFile);
  c->add_option("--set", a->sets, "Override a key: --set target.speed_mps=4 (repeatable)")->type_name("KEY=VALUE");
  c->add_option_function<std::uint64_t>(
      "--seed", [a](std::uint64_t v) { a->seed = v; a->seed_given = true; }, "Flight seed (overrides scenario.seed)");
  c->add_flag("--origin", a->origin,
              "One line per key, 'key: value  # file' (config/*.yaml = embedded default, the scenario, --set)");
  return {c, [a] { return configCommand(*a); }};
}

}  // namespace rmpcatch::app
