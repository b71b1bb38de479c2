// The TraCI adapter (libtraci). With sumo_simulation.cpp, the only code of sumonav that
// includes SUMO's headers.

#include "sumonav/sim/sumo_traci_simulation.hpp"

#include <libsumo/libtraci.h>

#include <csignal>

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
};

SumoTraciSimulation::SumoTraciSimulation() : impl_(std::make_unique<Impl>()) {}

SumoTraciSimulation::SumoTraciSimulation(const SumoConfig& config, int port, const std::string& host,
                                         int retries)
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

std::unique_ptr<SumoTraciSimulation> SumoTraciSimulation::launch(const SumoConfig& config,
                                                                 const std::string& binary) {
  std::unique_ptr<SumoTraciSimulation> s(new SumoTraciSimulation());
  s->impl_->prepare(config, "traci");
  std::vector<std::string> cmd = {binary};
  const std::vector<std::string> args = sumo_arguments(config, s->impl_->error_log);
  cmd.insert(cmd.end(), args.begin(), args.end());
  try {
    libtraci::Simulation::start(cmd);
    s->impl_->connected = true;
  } catch (const std::exception& e) {  // TraCIException or tcpip::SocketException
    throw DataError("SUMO (" + binary + ")", s->impl_->sumo_message(e.what()));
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
  impl_->remove_logs();
}

bool SumoTraciSimulation::step(TrafficStep& out) { return impl_->step(out); }
double SumoTraciSimulation::step_length_s() const { return impl_->config.step_s; }
const NetProjection& SumoTraciSimulation::projection() const { return impl_->projection; }
void SumoTraciSimulation::select(std::function<bool(const std::string&)> selector) {
  impl_->selector = std::move(selector);
}

}  // namespace sumonav::sim
