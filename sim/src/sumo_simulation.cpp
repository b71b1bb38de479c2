// The embedded SUMO adapter (libsumo). With sumo_traci_simulation.cpp, the only code of
// sumonav that includes SUMO's headers.

#include "sumonav/sim/sumo_simulation.hpp"

#include <fcntl.h>
#include <libsumo/libsumo.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "sumo_session.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/maps/net_projection.hpp"

namespace sumonav::sim {
namespace {

std::atomic<bool> g_simulation_alive{false};

// libsumo writes the reason of a failed load (a truncated network: "whitespace expected In
// file ... At line/column ...") to stderr at once but to --error-log only when the process
// ends, and throws a bare "Process Error". For the load, stderr goes through a pipe whose
// reader passes every byte on to the real stderr at once (so nothing SUMO says is hidden,
// even if it aborts) and keeps a copy, which becomes the message of a failed load.
class TeedStderr {
 public:
  TeedStderr() {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) return;  // then nothing is copied: stderr as always
    std::fflush(stderr);
    saved_ = ::fcntl(STDERR_FILENO, F_DUPFD_CLOEXEC, 3);
    if (saved_ < 0 || ::dup2(fds[1], STDERR_FILENO) < 0) {
      ::close(fds[0]);
      ::close(fds[1]);
      if (saved_ >= 0) ::close(saved_);
      saved_ = -1;
      return;
    }
    ::close(fds[1]);
    read_fd_ = fds[0];
    reader_ = std::thread([this] { copy(); });
  }
  ~TeedStderr() { take(); }
  TeedStderr(const TeedStderr&) = delete;
  TeedStderr& operator=(const TeedStderr&) = delete;

  /// Restores stderr and returns what was written meanwhile.
  std::string take() {
    if (saved_ >= 0) {
      std::fflush(stderr);
      ::dup2(saved_, STDERR_FILENO);  // the pipe's last write end closes: the reader ends
      reader_.join();
      ::close(read_fd_);
      ::close(saved_);
      saved_ = -1;
    }
    return copied_;
  }

 private:
  void copy() {
    char buffer[4096];
    for (;;) {
      const ssize_t n = ::read(read_fd_, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return;
      copied_.append(buffer, static_cast<std::size_t>(n));
      for (ssize_t done = 0; done < n;) {
        const ssize_t w = ::write(saved_, buffer + done, static_cast<std::size_t>(n - done));
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) break;
        done += w;
      }
    }
  }

  int saved_ = -1;
  int read_fd_ = -1;
  std::thread reader_;
  std::string copied_;  // written by the reader only, read after it has been joined
};

// While a thread is inside libsumo: an abort then is SUMO's (SumoSimulation::inside_sumo).
std::atomic<int> g_inside_sumo{0};

class InsideSumo {
 public:
  InsideSumo() { g_inside_sumo.fetch_add(1); }
  ~InsideSumo() { g_inside_sumo.fetch_sub(1); }
  InsideSumo(const InsideSumo&) = delete;
  InsideSumo& operator=(const InsideSumo&) = delete;
};

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : ",") + s;
  return out;
}

}  // namespace

std::string resolved_net_file(const SumoConfig& config) {
  return config.net_file.empty() ? maps::net_file_of_sumocfg(config.sumocfg) : config.net_file;
}

void adopt_sumocfg_settings(SumoConfig& config) {
  if (config.sumocfg.empty()) return;
  const std::string text = read_file(config.sumocfg);
  const auto number = [&](const char* tag, double& target) {
    const auto v = maps::xml_attribute(text, tag, "value");
    if (!v) return;
    char* end = nullptr;
    const double d = std::strtod(v->c_str(), &end);
    if (end == v->c_str() || *end != '\0' || !std::isfinite(d)) {
      throw DataError(config.sumocfg, std::string("<") + tag + " value=\"" + *v + "\"> is not a number");
    }
    target = d;
  };
  number("begin", config.begin_s);
  number("step-length", config.step_s);
  number("lanechange.duration", config.lanechange_duration_s);
  double seed = static_cast<double>(config.seed);
  number("seed", seed);
  config.seed = static_cast<std::uint64_t>(seed);
}

std::vector<std::string> sumo_arguments(const SumoConfig& c, const std::string& error_log) {
  using detail::format_seconds;
  std::vector<std::string> a;
  if (!c.sumocfg.empty()) a.insert(a.end(), {"-c", c.sumocfg});
  if (!c.net_file.empty()) a.insert(a.end(), {"--net-file", c.net_file});
  if (!c.route_files.empty()) a.insert(a.end(), {"--route-files", join(c.route_files)});
  if (!c.additional_files.empty()) a.insert(a.end(), {"--additional-files", join(c.additional_files)});
  a.insert(a.end(), {"--step-length", format_seconds(c.step_s), "--begin", format_seconds(c.begin_s),
                     "--lanechange.duration", format_seconds(c.lanechange_duration_s), "--seed", std::to_string(c.seed),
                     "--no-step-log", "true", "--duration-log.disable", "true"});
  if (c.end_s >= 0.0) a.insert(a.end(), {"--end", format_seconds(c.end_s)});
  if (!error_log.empty()) {
    // SUMO's informational messages go to a file beside the error log: only apps/ prints.
    a.insert(a.end(), {"--error-log", error_log, "--message-log", error_log + ".messages"});
  }
  a.insert(a.end(), c.extra_args.begin(), c.extra_args.end());
  return a;
}

struct SumoSimulation::Impl : detail::SumoSession<libsumo::Simulation, libsumo::Vehicle> {};

SumoSimulation::SumoSimulation(const SumoConfig& config) : impl_(std::make_unique<Impl>()) {
  if (g_simulation_alive.exchange(true)) {
    throw ConfigError("traffic",
                      "a SUMO simulation is already running in this process; libsumo "
                      "allows one at a time (replay a recording, or use another process)");
  }
  try {
    impl_->prepare(config, "sumo");
    TeedStderr teed;
    try {
      const InsideSumo inside;
      libsumo::Simulation::load(sumo_arguments(config, impl_->error_log));
      impl_->adopt_server_step("SUMO (libsumo)");
    } catch (const libsumo::TraCIException& e) {
      std::string said = teed.take();
      while (!said.empty() && (said.back() == '\n' || said.back() == '\r')) said.pop_back();
      throw DataError("SUMO", said.empty() ? impl_->sumo_message(e.what()) : said);
    }
  } catch (...) {
    try {
      if (libsumo::Simulation::isLoaded()) libsumo::Simulation::close();
    } catch (const std::exception&) {
      // The error being raised says what went wrong; a failing close adds nothing.
    }
    impl_->remove_logs();
    g_simulation_alive = false;
    throw;
  }
}

SumoSimulation::~SumoSimulation() {
  try {
    if (libsumo::Simulation::isLoaded()) libsumo::Simulation::close();
  } catch (const std::exception&) {
    // Closing a simulation that failed mid-run can throw again; nothing is left to save.
  }
  impl_->remove_logs();
  g_simulation_alive = false;
}

bool SumoSimulation::inside_sumo() noexcept { return g_inside_sumo.load() > 0; }

bool SumoSimulation::step(TrafficStep& out) {
  const InsideSumo inside;
  return impl_->step(out);
}
int SumoSimulation::bare_step() {
  const InsideSumo inside;
  return impl_->bare_step();
}
void SumoSimulation::select(std::function<bool(const std::string&)> selector) { impl_->selector = std::move(selector); }
void SumoSimulation::skip_geodetic() { impl_->geodetic = false; }
int SumoSimulation::vehicles_in_network() const { return libsumo::Vehicle::getIDCount(); }
double SumoSimulation::time_s() const { return libsumo::Simulation::getTime(); }
Geodetic SumoSimulation::sumo_geo(double x_m, double y_m) const { return impl_->sumo_geo(x_m, y_m); }
double SumoSimulation::step_length_s() const { return impl_->step_s; }
const maps::NetProjection& SumoSimulation::projection() const { return impl_->projection; }

}  // namespace sumonav::sim
