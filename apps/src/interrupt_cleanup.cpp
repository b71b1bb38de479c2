#include "interrupt_cleanup.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "sumonav/core/pending_outputs.hpp"
#include "sumonav/sim/sumo_simulation.hpp"

namespace sumonav::cli {
namespace {

int g_pipe[2] = {-1, -1};

// Async-signal-safe: only the signal's number goes to the watcher thread, which does the work.
extern "C" void on_interrupt(int sig) {
  const int saved = errno;
  const unsigned char byte = static_cast<unsigned char>(sig);
  if (::write(g_pipe[1], &byte, 1) < 0) ::_exit(128 + sig);
  errno = saved;
}

void watch() {
  unsigned char byte = 0;
  for (;;) {
    const ssize_t n = ::read(g_pipe[0], &byte, 1);
    if (n == 1) break;
    if (n < 0 && errno == EINTR) continue;
    return;
  }
  const int sig = byte;
  const std::vector<std::string> removed = pending_outputs::discard_all();
  const char* name = ::sigabbrev_np(sig);
  std::string line =
      "\nsumonav: interrupted by " + (name != nullptr ? "SIG" + std::string(name) : "signal " + std::to_string(sig));
  bool any = false;
  for (const std::string& p : removed) {
    // SUMO's logs are not what the user asked for; the outputs are.
    if (p.find("/sumonav-") != std::string::npos && p.find(".log") != std::string::npos) continue;
    line += (any ? ", " : ": removed the unfinished ") + p;
    any = true;
  }
  line += any ? "\n" : "; nothing was written\n";
  std::cerr << line << std::flush;
  ::_exit(128 + sig);
}

extern "C" void on_abort(int) {
  // The clean-up allocates; after an abort in a broken heap it could hang, which the alarm
  // ends (SIGALRM's default action terminates). A register held by the aborting thread is
  // left alone.
  ::alarm(5);
  pending_outputs::discard_all_if_free();
  if (sim::SumoSimulation::inside_sumo()) {
    static const char kLine[] =
        "sumonav: error: SUMO aborted (SIGABRT) on this input; its own message is above. Nothing was written.\n";
    [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, kLine, sizeof kLine - 1);
    // During SUMO's load stderr runs through a thread that passes it on; it gets a moment.
    const timespec pause{0, 200'000'000};
    ::nanosleep(&pause, nullptr);
    ::_exit(2);
  }
  ::signal(SIGABRT, SIG_DFL);
  ::raise(SIGABRT);
}

}  // namespace

void install_sumo_abort_cleanup() {
  struct sigaction sa {};
  sa.sa_handler = on_abort;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGABRT, &sa, nullptr);
}

void install_interrupt_cleanup() {
  if (::pipe2(g_pipe, O_CLOEXEC) != 0) return;  // without it, the default handlers stay
  std::thread(watch).detach();
  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  sa.sa_flags = SA_RESTART;
  sigemptyset(&sa.sa_mask);
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(sig, &sa, nullptr);
}

}  // namespace sumonav::cli
