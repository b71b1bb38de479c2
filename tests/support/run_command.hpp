#pragma once
// Running commands from tests, as a user would: exit code and the combined stdout/stderr.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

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

/// Starts the built sumonav binary with `args` in the background, stderr to `log`, stdout
/// dropped; `in_child` (optional) runs in the child before the exec (a resource limit, a signal
/// disposition). Returns its pid.
inline pid_t spawn_sumonav(const std::vector<std::string>& args, const std::string& log,
                           const std::function<void()>& in_child = {}) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv;
    std::string bin = SUMONAV_BINARY;
    argv.push_back(bin.data());
    std::vector<std::string> copy = args;
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::FILE* f = std::freopen(log.c_str(), "w", stderr);
    if (f == nullptr) ::_exit(99);
    if (std::freopen("/dev/null", "w", stdout) == nullptr) ::_exit(99);
    if (in_child) in_child();
    ::execv(bin.c_str(), argv.data());
    ::_exit(98);
  }
  return pid;
}

/// Waits for `pid`: its exit code, 128 + the signal that killed it, or -1.
inline int wait_exit(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1;
}

}  // namespace sumonav::test
