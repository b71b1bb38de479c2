// The TraCI adapter (libtraci). With sumo_simulation.cpp, the only code of sumonav that
// includes SUMO's headers.

#include "sumonav/sim/sumo_traci_simulation.hpp"

#include <libsumo/libtraci.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "sumo_session.hpp"

namespace sumonav::sim {

namespace {

// libtraci writes to its socket even when the connection was refused or the SUMO process has
// gone; the default SIGPIPE action would end our process instead of letting libtraci throw.
// SIGPIPE is ignored while a TraCI connection exists and restored afterwards.
class IgnoreSigpipe {
 public:
  IgnoreSigpipe() : previous_(std::signal(SIGPIPE, SIG_IGN)) {}
  ~IgnoreSigpipe() { std::signal(SIGPIPE, previous_); }
  IgnoreSigpipe(const IgnoreSigpipe&) = delete;
  IgnoreSigpipe& operator=(const IgnoreSigpipe&) = delete;

 private:
  void (*previous_)(int);
};

}  // namespace

struct SumoTraciSimulation::Impl : detail::SumoSession<libtraci::Simulation, libtraci::Vehicle> {
  IgnoreSigpipe sigpipe;
  bool connected = false;
  pid_t child = 0;  // a SUMO started by launch()
};

SumoTraciSimulation::SumoTraciSimulation() : impl_(std::make_unique<Impl>()) {}

SumoTraciSimulation::SumoTraciSimulation(const SumoConfig& config, int port, const std::string& host, int retries)
    : SumoTraciSimulation() {
  impl_->prepare(config, "traci");
  try {
    libtraci::Simulation::init(port, retries, host);
    impl_->connected = true;
  } catch (const std::exception& e) {  // libtraci throws TraCIException or tcpip::SocketException
    throw DataError("TraCI " + host + ":" + std::to_string(port),
                    std::string("no SUMO answers (start it with --remote-port): ") + e.what());
  }
}

namespace {

// A TCP port free on loopback now (the kernel's choice for port 0).
int free_loopback_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) throw Error(std::string("cannot create a socket: ") + std::strerror(errno));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  socklen_t len = sizeof addr;
  const bool ok = ::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0 &&
                  ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) == 0;
  ::close(fd);
  if (!ok) throw Error(std::string("cannot find a free port: ") + std::strerror(errno));
  return ntohs(addr.sin_port);
}

// Whether some process listens on TCP `port` (Linux /proc/net/tcp{,6}: state 0A). Waiting for
// this instead of probing the port matters: SUMO serves exactly one client, and a probe
// connection would be taken for it.
bool listening(int port) {
  char hex[8];
  std::snprintf(hex, sizeof hex, ":%04X", static_cast<unsigned>(port));
  for (const char* table : {"/proc/net/tcp", "/proc/net/tcp6"}) {
    std::ifstream in(table);
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::string slot, local, remote, state;
      fields >> slot >> local >> remote >> state;
      if (state == "0A" && local.size() >= 5 && local.compare(local.size() - 5, 5, hex) == 0) return true;
    }
  }
  return false;
}

}  // namespace

std::unique_ptr<SumoTraciSimulation> SumoTraciSimulation::launch(const SumoConfig& config, const std::string& binary) {
  std::unique_ptr<SumoTraciSimulation> s(new SumoTraciSimulation());
  Impl& m = *s->impl_;
  m.prepare(config, "traci");
  const int port = free_loopback_port();
  // SUMO is started directly with an argument vector (libtraci's own start() goes through a
  // shell and breaks on paths with spaces).
  std::vector<std::string> args = {binary};
  const std::vector<std::string> sumo_args = sumo_arguments(config, m.error_log);
  args.insert(args.end(), sumo_args.begin(), sumo_args.end());
  args.insert(args.end(), {"--remote-port", std::to_string(port)});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = ::posix_spawnp(&pid, binary.c_str(), nullptr, nullptr, argv.data(), environ);
  if (rc != 0) throw DataError("--launch " + binary, std::string("cannot start it: ") + std::strerror(rc));
  m.child = pid;
  // Wait up to 30 s for SUMO to listen; a SUMO that exits (bad input) ends the wait at once.
  for (int i = 0; i < 3000 && !listening(port); ++i) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      m.child = 0;
      throw DataError("SUMO (" + binary + ")", m.sumo_message("exited before accepting a connection"));
    }
    ::usleep(10000);
  }
  try {
    libtraci::Simulation::init(port, 0, "localhost");
    m.connected = true;
  } catch (const std::exception& e) {  // TraCIException or tcpip::SocketException
    throw DataError("SUMO (" + binary + ")", m.sumo_message(e.what()));
  }
  return s;
}

SumoTraciSimulation::~SumoTraciSimulation() {
  if (impl_->connected) {
    try {
      libtraci::Simulation::close();
    } catch (const std::exception&) {
      // The SUMO process may already be gone; there is nothing left to save.
    }
  }
  if (impl_->child > 0) {
    // A launched SUMO ends when its client closes; give it 5 s, then stop it.
    int status = 0;
    bool done = false;
    for (int i = 0; i < 500 && !done; ++i) {
      done = ::waitpid(impl_->child, &status, WNOHANG) == impl_->child;
      if (!done) ::usleep(10000);
    }
    if (!done) {
      ::kill(impl_->child, SIGKILL);
      ::waitpid(impl_->child, &status, 0);
    }
  }
  impl_->remove_logs();
}

bool SumoTraciSimulation::step(TrafficStep& out) { return impl_->step(out); }
double SumoTraciSimulation::step_length_s() const { return impl_->config.step_s; }
const maps::NetProjection& SumoTraciSimulation::projection() const { return impl_->projection; }
void SumoTraciSimulation::select(std::function<bool(const std::string&)> selector) {
  impl_->selector = std::move(selector);
}

}  // namespace sumonav::sim
