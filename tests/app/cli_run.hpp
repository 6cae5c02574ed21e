#pragma once
// Runs the real `rmpcatch` binary (RMPCATCH_EXE) for the CLI tests.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace cli_test {

struct CliRun {
  int code = -1;
  std::string out;  // stdout + stderr
};

/// `rmpcatch ARGS` with no standard input; the exit code and all it printed.
inline CliRun runCli(const std::string& args) {
  const std::string cmd = std::string(RMPCATCH_EXE) + " " + args + " 2>&1 </dev/null";
  CliRun r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) r.out += buf.data();
  const int st = pclose(p);
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

}  // namespace cli_test
