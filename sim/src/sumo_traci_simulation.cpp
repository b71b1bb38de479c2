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

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>
#include <sstream>
#include <unordered_set>

#include "sumo_session.hpp"
#include "sumonav/core/csv.hpp"

namespace sumonav::sim {

namespace {

// libtraci 1.15 keeps its connections in one process-wide table by label and sends every call
// to the connection made active last (Simulation::switchConnection). Each session has a label
// of its own, and every libtraci call of a session runs under this lock right after switching
// to that label, so sessions stepped interleaved, in one thread or several, never reach each
// other's SUMO.
std::mutex g_traci;
int g_next_session = 0;  // the number of the next session
// The label libtraci's active connection belongs to; empty when there is none, or it is no
// session's.
std::string g_active;
// Sessions whose connection libtraci deleted: when a connection attempt fails, libtraci's
// Connection constructor calls close(), and close() deletes the *active* connection (another
// session's), leaving its table entry dangling. Such a session must not touch libtraci again.
std::unordered_set<std::string> g_lost;

// libtraci writes to its socket even when the connection was refused or the SUMO process has
// gone; the default SIGPIPE action would end our process instead of letting libtraci throw.
// SIGPIPE is ignored while any TraCI session exists and restored after the last one.
int g_sigpipe_holders = 0;
void (*g_previous_sigpipe)(int) = SIG_DFL;

class IgnoreSigpipe {
 public:
  IgnoreSigpipe() {
    const std::lock_guard<std::mutex> lock(g_traci);
    if (g_sigpipe_holders++ == 0) g_previous_sigpipe = std::signal(SIGPIPE, SIG_IGN);
  }
  ~IgnoreSigpipe() {
    const std::lock_guard<std::mutex> lock(g_traci);
    if (--g_sigpipe_holders == 0) std::signal(SIGPIPE, g_previous_sigpipe);
  }
  IgnoreSigpipe(const IgnoreSigpipe&) = delete;
  IgnoreSigpipe& operator=(const IgnoreSigpipe&) = delete;
};

// Whether `host` names this machine's loopback, where /proc/net/tcp shows SUMO's listener.
bool loopback(const std::string& host) { return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0; }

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

struct SumoTraciSimulation::Impl : detail::SumoSession<libtraci::Simulation, libtraci::Vehicle> {
  IgnoreSigpipe sigpipe;
  int number = 0;     // this session's number in the process
  std::string label;  // its libtraci connection: "sumonav-<number>"
  bool connected = false;
  pid_t child = 0;  // a SUMO started by launch()

  Impl() {
    const std::lock_guard<std::mutex> lock(g_traci);
    number = g_next_session++;
    label = "sumonav-" + std::to_string(number);
  }

  /// Makes this session's connection libtraci's active one. Call under g_traci.
  void activate() {
    if (g_lost.count(label) > 0) {
      throw Error("TraCI session " + label +
                  " has no connection: libtraci deleted it when another session's connection attempt failed");
    }
    libtraci::Simulation::switchConnection(label);
    g_active = label;
  }

  /// Connects under this session's label and takes the server's step length, which must be the
  /// configuration's. Call under g_traci. Throws DataError naming `where`, with SUMO's own
  /// message when its log has one, else `refused` and libtraci's.
  void connect(int port, int retries, const std::string& host, const std::string& where, const std::string& refused) {
    try {
      libtraci::Simulation::init(port, retries, host, label);
      connected = true;
      g_active = label;
    } catch (const std::exception& e) {  // libtraci throws TraCIException or tcpip::SocketException
      // A failed connect deletes the connection active then (see g_lost), a failure after the
      // connect does not; libtraci does not say which happened, so that session is taken as lost.
      if (!g_active.empty()) g_lost.insert(g_active);
      g_active.clear();
      throw DataError(where, sumo_message(refused + e.what()));
    }
    try {
      adopt_server_step(where);
    } catch (const DataError&) {
      throw;
    } catch (const std::exception& e) {
      throw DataError(where, sumo_message(e.what()));
    }
  }
};

SumoTraciSimulation::SumoTraciSimulation() : impl_(std::make_unique<Impl>()) {}

SumoTraciSimulation::SumoTraciSimulation(const SumoConfig& config, int port, const std::string& host, int retries)
    : SumoTraciSimulation() {
  Impl& m = *impl_;
  m.prepare(config, "traci", "-" + std::to_string(m.number));
  const std::string where = "TraCI " + host + ":" + std::to_string(port);
  // On loopback the connection is tried only once SUMO listens: a refused attempt would make
  // libtraci delete another session's connection (g_lost).
  int tries = retries;
  if (loopback(host) && std::ifstream("/proc/net/tcp").good()) {
    for (int i = 0; i < 100 * std::max(retries, 0) && !listening(port); ++i) ::usleep(10000);
    if (!listening(port)) {
      throw DataError(where, "no SUMO answers (start it with --remote-port): nothing listens on port " +
                                 std::to_string(port) + " after " + std::to_string(std::max(retries, 0)) + " s");
    }
    tries = 0;
  }
  const std::lock_guard<std::mutex> lock(g_traci);
  m.connect(port, tries, host, where, "no SUMO answers (start it with --remote-port): ");
}

std::unique_ptr<SumoTraciSimulation> SumoTraciSimulation::launch(const SumoConfig& config, const std::string& binary) {
  std::unique_ptr<SumoTraciSimulation> s(new SumoTraciSimulation());
  Impl& m = *s->impl_;
  m.prepare(config, "traci", "-" + std::to_string(m.number));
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
  const std::lock_guard<std::mutex> lock(g_traci);
  m.connect(port, 0, "localhost", "SUMO (" + binary + ")", "");
  return s;
}

SumoTraciSimulation::~SumoTraciSimulation() {
  {
    const std::lock_guard<std::mutex> lock(g_traci);
    if (impl_->connected && g_lost.count(impl_->label) == 0) {
      // Closes this session's connection only; libtraci then has no active one.
      try {
        impl_->activate();
        libtraci::Simulation::close();
      } catch (const std::exception&) {
        // The SUMO process may already be gone; there is nothing left to save.
      }
      g_active.clear();
    }
    g_lost.erase(impl_->label);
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

bool SumoTraciSimulation::step(TrafficStep& out) {
  const std::lock_guard<std::mutex> lock(g_traci);
  impl_->activate();
  return impl_->step(out);
}
double SumoTraciSimulation::step_length_s() const { return impl_->step_s; }
const maps::NetProjection& SumoTraciSimulation::projection() const { return impl_->projection; }
void SumoTraciSimulation::select(std::function<bool(const std::string&)> selector) {
  impl_->selector = std::move(selector);
}
void SumoTraciSimulation::skip_geodetic() { impl_->geodetic = false; }

}  // namespace sumonav::sim
