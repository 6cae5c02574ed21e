#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
  CLI::App app{"rmpcatch: physics-in-the-loop simulator of an RMP drone-catching drone"};
  app.require_subcommand(1);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
