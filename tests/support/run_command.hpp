#pragma once
// Running commands from tests, as a user would: exit code and the combined stdout/stderr.

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace sumonav::test {

struct CommandResult {
  int code;            ///< exit code, -1 when the command did not exit normally
  std::string output;  ///< stdout and stderr
};

/// Runs `cmd` through the shell with stderr merged into stdout.
inline CommandResult shell(const std::string& cmd) {
  std::FILE* pipe = ::popen((cmd + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return {-1, "popen failed"};
  std::string out;
  char buf[4096];
  std::size_t got = 0;
  while ((got = std::fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, got);
  const int status = ::pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

/// Runs the built sumonav binary (SUMONAV_BINARY) with `args`; `env` (e.g. "PATH=/x") is
/// prepended to its environment.
inline CommandResult sumonav(const std::string& args, const std::string& env = "") {
  return shell((env.empty() ? "" : "env " + env + " ") + std::string(SUMONAV_BINARY) + " " + args);
}

}  // namespace sumonav::test
