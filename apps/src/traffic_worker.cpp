#include "traffic_worker.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string_view>

#include "cli_support.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/scenarios/scenario.hpp"
#include "sumonav/sim/traffic_recording.hpp"
#include "sumonav/study/traffic_input.hpp"

extern char** environ;

namespace sumonav::cli {

int run_traffic_worker(const std::vector<std::string>& args) {
  // A worker whose study died (kill -9) must not go on writing into the study's
  // folder.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() == 1) return 1;
  cxxopts::Options o("sumonav _traffic-worker", "internal: one traffic seed's SUMO run, recorded");
  // clang-format off
  o.add_options()
    ("input", "scenario", cxxopts::value<std::string>())
    ("seed", "study seed", cxxopts::value<std::string>())
    ("traffic-seed", "SUMO seed", cxxopts::value<std::string>())
    ("vehicles", "equipped vehicles", cxxopts::value<std::string>())
    ("out", "recording", cxxopts::value<std::string>());
  // clang-format on
  o.parse_positional({"input"});
  const cxxopts::ParseResult a = parse(o, args);
  const std::string cmd = "sumonav _traffic-worker";
  const std::string input = required(a, "input", cmd);
  const std::string out = required(a, "out", cmd);
  const auto seed = static_cast<std::uint64_t>(int_in_range(a, "seed", 0, INT64_MAX));
  const auto traffic_seed = static_cast<std::uint64_t>(int_in_range(a, "traffic-seed", 0, INT64_MAX));
  std::vector<std::string> vehicles;
  if (a.count("vehicles")) vehicles = parse_name_list(a["vehicles"].as<std::string>(), "vehicles", cmd);

  study::TrafficInput in = study::traffic_input(scenarios::load_scenario(input), vehicles);
  in.seed = seed;
  in.sumo.seed = traffic_seed;
  const char* abort_fault = std::getenv("SUMONAV_FAULT_ABORT_TRAFFIC_SEED");
  const char* kill_fault = std::getenv("SUMONAV_FAULT_KILL_TRAFFIC_SEED");
  const char* fault_after = std::getenv("SUMONAV_FAULT_AFTER_S");
  const bool abort_fault_here = abort_fault != nullptr && std::to_string(traffic_seed) == abort_fault;
  const bool kill_fault_here = kill_fault != nullptr && std::to_string(traffic_seed) == kill_fault;
  const double fault_at_s = fault_after != nullptr ? std::strtod(fault_after, nullptr) : -1e300;
  double reported_s = -1e300;
  study::record_traffic(in, {}, input, out, [&](double t_s) {
    if (abort_fault_here && t_s >= fault_at_s) std::abort();
    if (kill_fault_here && t_s >= fault_at_s) ::raise(SIGKILL);
    if (t_s - reported_s >= 5.0) {
      std::cout << "t " << t_s << std::endl;
      reported_s = t_s;
    }
  });
  return 0;
}

namespace {

std::string last_lines(const std::string& path, std::size_t n) {
  std::ifstream f(path);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty()) continue;
    lines.push_back(line);
    if (lines.size() > n) lines.erase(lines.begin());
  }
  std::string out;
  for (const std::string& l : lines) out += (out.empty() ? "" : " | ") + l;
  return out;
}

std::string describe_status(int status) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    return "the SUMO worker was killed by signal " + std::to_string(sig) + " (" + ::strsignal(sig) + ")";
  }
  return "the SUMO worker exited with status " + std::to_string(WEXITSTATUS(status));
}

// The logs a worker's SUMO session keeps in the temp folder (sim/src/sumo_session.hpp's
// names): a worker that aborted or was killed could not remove them itself.
void remove_sumo_logs_of(pid_t pid) {
  const std::filesystem::path log =
      std::filesystem::temp_directory_path() / ("sumonav-sumo-" + std::to_string(pid) + ".log");
  std::error_code ec;
  std::filesystem::remove(log, ec);
  std::filesystem::remove(log.string() + ".messages", ec);
}

// The signals a process raises on itself when it fails (an assertion, a fault), as opposed to
// those sent from outside.
bool crash_signal(int sig) {
  return sig == SIGABRT || sig == SIGSEGV || sig == SIGBUS || sig == SIGFPE || sig == SIGILL || sig == SIGTRAP;
}

// Closes the spawn attributes however the spawn ends.
struct SpawnSetup {
  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attr;
  SpawnSetup() {
    posix_spawn_file_actions_init(&actions);
    posix_spawnattr_init(&attr);
  }
  ~SpawnSetup() {
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
  }
};

// Passes on what the worker wrote to its temp recording since the last call (the study
// consumes the traffic as it is produced). The worker creates the file once SUMO is loaded and
// renames it when done: a follower that opened it keeps reading the same file.
class RecordingFollower {
 public:
  RecordingFollower(std::string temp, std::function<void(std::string_view)> on_recorded)
      : temp_(std::move(temp)), on_recorded_(std::move(on_recorded)) {}
  ~RecordingFollower() {
    if (fd_ >= 0) ::close(fd_);
  }
  RecordingFollower(const RecordingFollower&) = delete;
  RecordingFollower& operator=(const RecordingFollower&) = delete;

  void pass_on() {
    if (!on_recorded_) return;
    if (fd_ < 0) fd_ = ::open(temp_.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) return;
    // A bounded amount per call, so that the worker's progress lines on the pipe are read
    // between the drives this hands on (a full pipe would stall SUMO).
    for (int reads = 0; reads < kReadsPerPass; ++reads) {
      const ssize_t n = ::read(fd_, buffer_.data(), buffer_.size());
      if (n <= 0) return;
      on_recorded_(std::string_view(buffer_.data(), static_cast<std::size_t>(n)));
    }
  }
  void remove_temp() const {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }

 private:
  std::string temp_;
  std::function<void(std::string_view)> on_recorded_;
  static constexpr int kReadsPerPass = 16;
  int fd_ = -1;
  std::vector<char> buffer_ = std::vector<char>(std::size_t{1} << 16);
};

// Reaps the worker and the SUMO logs it may have left; returns its wait status.
int wait_for(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw Error(std::string("cannot wait for the SUMO worker: ") + std::strerror(errno));
  }
  remove_sumo_logs_of(pid);
  return status;
}

}  // namespace

study::RecordingOutcome record_traffic_supervised(const study::RecordingRequest& request, const std::atomic<bool>& stop,
                                                  const std::function<void(double t_s)>& on_time) {
  const std::string& recording = request.recording;
  const std::vector<std::string>& vehicles = request.vehicles;
  std::vector<std::string> words = {"sumonav",
                                    "_traffic-worker",
                                    request.scenario_path,
                                    "--seed",
                                    std::to_string(request.study_seed),
                                    "--traffic-seed",
                                    std::to_string(request.traffic_seed),
                                    "--out",
                                    recording};
  if (!vehicles.empty()) {
    std::string list;
    for (const std::string& v : vehicles) list += (list.empty() ? "" : ",") + v;
    words.push_back("--vehicles");
    words.push_back(list);
  }
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);

  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0)
    throw Error(std::string("cannot create a pipe for the SUMO worker: ") + std::strerror(errno));
  const std::string log = recording + ".log";
  SpawnSetup setup;
  posix_spawn_file_actions_adddup2(&setup.actions, pipe_fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addopen(&setup.actions, STDERR_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  // Its own process group: a Ctrl-C on the terminal reaches the study, which
  // stops the worker itself, instead of killing the worker before the study
  // knows it is interrupted.
  posix_spawnattr_setflags(&setup.attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&setup.attr, 0);
  pid_t pid = 0;
  const int rc = ::posix_spawn(&pid, "/proc/self/exe", &setup.actions, &setup.attr, argv.data(), environ);
  ::close(pipe_fds[1]);
  if (rc != 0) {
    ::close(pipe_fds[0]);
    throw Error(std::string("cannot start the SUMO worker (/proc/self/exe): ") + std::strerror(rc));
  }

  study::RecordingOutcome outcome;
  RecordingFollower follower(sim::TrafficRecorder::temp_path_of(recording, static_cast<long>(pid)),
                             request.on_recorded);
  std::string pending;
  bool killed = false;
  try {
    for (;;) {
      if (stop.load() && !killed) {
        ::kill(pid, SIGKILL);
        killed = true;
      }
      pollfd p{pipe_fds[0], POLLIN, 0};
      const int ready = ::poll(&p, 1, 100);
      if (ready > 0) {
        char buffer[512];
        const ssize_t n = ::read(pipe_fds[0], buffer, sizeof buffer);
        if (n <= 0) break;
        pending.append(buffer, static_cast<std::size_t>(n));
        std::size_t eol;
        while ((eol = pending.find('\n')) != std::string::npos) {
          const std::string line = pending.substr(0, eol);
          pending.erase(0, eol + 1);
          if (line.rfind("t ", 0) == 0 && on_time) on_time(std::strtod(line.c_str() + 2, nullptr));
        }
      } else if (ready < 0 && errno != EINTR) {
        break;
      }
      if (!killed) follower.pass_on();
    }
  } catch (...) {
    // The study cannot take the traffic (interrupted, or a failure of its own): the worker
    // must not go on.
    ::kill(pid, SIGKILL);
    ::close(pipe_fds[0]);
    follower.remove_temp();
    try {
      wait_for(pid);
    } catch (const std::exception&) {
      // The error being raised is the one to report; a failed reap of the killed worker adds
      // nothing to it.
    }
    throw;
  }
  ::close(pipe_fds[0]);
  const int status = wait_for(pid);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && std::filesystem::is_regular_file(recording)) {
    // Finished before the stop reached it: the recording is complete and worth keeping.
    return outcome;
  }
  // A worker that was killed or crashed could not remove its temp recording.
  follower.remove_temp();
  if (killed) {
    outcome.interrupted = true;
    std::error_code ec;
    std::filesystem::remove(recording, ec);
    return outcome;
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 2) {
    // The worker's main printed "sumonav: error: <message>": that is the message to show.
    outcome.bad_input = true;
    outcome.reason = last_lines(log, 3);
    const std::string prefix = "sumonav: error: ";
    if (outcome.reason.rfind(prefix, 0) == 0) outcome.reason.erase(0, prefix.size());
    return outcome;
  }
  outcome.reason = describe_status(status);
  const std::string tail = last_lines(log, 3);
  if (!tail.empty()) outcome.reason += ": " + tail;
  if (WIFSIGNALED(status) && crash_signal(WTERMSIG(status))) {
    // SUMO failed an assertion or crashed on this traffic: it would do so again.
    outcome.bad_input = true;
  } else {
    // Killed from outside (SIGKILL, SIGTERM: the OOM killer, a user), or a runtime failure such
    // as a full disk (exit 1): the next attempt may succeed.
    outcome.retryable = true;
  }
  return outcome;
}

}  // namespace sumonav::cli
