#pragma once
// Subcommands beyond `run`, each registered on the CLI11 app by a function that
// returns what main() needs to dispatch: the subcommand and how to run it.
#include <CLI/CLI.hpp>

#include <functional>
#include <vector>

namespace rmpcatch::app {

struct Command {
  CLI::App* sub = nullptr;
  std::function<int()> run;  ///< exit code; throws ConfigError (→ 2) / std::exception (→ 1)
};

/// `campaign`, `merge` and `report` (src/app/campaign_commands.cpp).
std::vector<Command> addCampaignCommands(CLI::App& app);

/// `config`: the resolved configuration, printed without flying (src/app/config_command.cpp).
Command addConfigCommand(CLI::App& app);

}  // namespace rmpcatch::app
